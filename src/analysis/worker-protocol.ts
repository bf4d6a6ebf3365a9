/**
 * Messages between the page and the analysis worker (src/workers/analysis.worker.ts).
 * Everything is structured-cloneable: the Problem itself is sent (its skeleton is plain
 * objects and typed arrays), solvers go by kind and are looked up in the worker.
 *
 *   page → worker: { type: 'landscape' | 'basin' | 'batch', id, … }   start a job
 *                  { type: 'cancel', id }                              stop it
 *   worker → page: { type: 'progress', id, done, total }              after each slice
 *                  { type: 'result', id, result, ms }                 once, at the end
 *                  { type: 'error', id, message }                     bad input or a throw
 *                  { type: 'cancelled', id }                          after a cancel
 *
 * A job runs in slices of about SLICE_MS and yields between them, so a cancel is seen
 * within one slice and progress arrives several times a second.
 */
import type { Problem } from '../solvers/problem';
import type { CommonOptions } from '../solvers/solver';
import type { SolverKind } from '../trace/trace';
import type { BasinMap } from './basin';
import type { BatchResult, BatchSpec } from './batch';
import type { GridSpec } from './grid';
import type { Landscape, LandscapeSpec } from './landscape';

export const SLICE_MS = 12;

export interface ContestantSpec {
  readonly kind: SolverKind;
  readonly options?: CommonOptions & Record<string, unknown>;
}

export interface LandscapeRequest {
  readonly type: 'landscape';
  readonly id: number;
  readonly problem: Problem;
  readonly grid: LandscapeSpec;
}
export interface BasinRequest {
  readonly type: 'basin';
  readonly id: number;
  readonly problem: Problem;
  readonly grid: GridSpec;
  readonly solver: ContestantSpec;
}
export interface BatchRequest {
  readonly type: 'batch';
  readonly id: number;
  readonly problem: Problem;
  readonly solvers: readonly ContestantSpec[];
  readonly batch: BatchSpec;
}
export interface CancelRequest {
  readonly type: 'cancel';
  readonly id: number;
}

export type JobRequest = LandscapeRequest | BasinRequest | BatchRequest;
export type AnalysisRequest = JobRequest | CancelRequest;

export interface ResultTypes {
  landscape: Landscape;
  basin: BasinMap;
  batch: BatchResult;
}

export interface ProgressMessage {
  readonly type: 'progress';
  readonly id: number;
  readonly done: number;
  readonly total: number;
}
export interface ResultMessage {
  readonly type: 'result';
  readonly id: number;
  readonly result: ResultTypes[JobRequest['type']];
  readonly ms: number;
}
export interface ErrorMessage {
  readonly type: 'error';
  readonly id: number;
  readonly message: string;
}
export interface CancelledMessage {
  readonly type: 'cancelled';
  readonly id: number;
}

export type AnalysisResponse = ProgressMessage | ResultMessage | ErrorMessage | CancelledMessage;

/** The typed arrays of a result, for the transfer list (moved, not copied). */
export function transferables(result: ResultTypes[JobRequest['type']]): ArrayBuffer[] {
  const out: ArrayBuffer[] = [];
  const add = (a: { buffer: ArrayBufferLike }) => {
    if (a.buffer instanceof ArrayBuffer && !out.includes(a.buffer)) out.push(a.buffer);
  };
  if ('values' in result) {
    add(result.values);
    for (const line of result.iso) add(line.segments);
    if (result.rgba) add(result.rgba);
  }
  if ('iterations' in result && 'status' in result && 'error' in result) {
    add(result.iterations);
    add(result.status);
    add(result.error);
  }
  if ('targets' in result && 'solvers' in result) {
    add(result.targets);
    for (const s of result.solvers) {
      add(s.iterations);
      add(s.errors);
    }
  }
  return out;
}
