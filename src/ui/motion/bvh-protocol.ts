/** Messages between the page and src/workers/bvh.worker.ts. */
import type { LoadFailure, MotionPayload } from '../../motion/bvh-load';

export type BvhWorkerRequest =
  | { readonly type: 'parse'; readonly id: number; readonly name: string; readonly file?: File; readonly chunks?: ArrayBuffer[]; readonly text?: string };

export type LoadPhase = 'reading' | 'parsing';

export type BvhWorkerResponse =
  | { readonly type: 'progress'; readonly id: number; readonly phase: LoadPhase; readonly loaded: number; readonly total: number }
  | { readonly type: 'done'; readonly id: number; readonly payload: MotionPayload }
  | { readonly type: 'error'; readonly id: number; readonly failure: LoadFailure };
