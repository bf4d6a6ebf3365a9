/**
 * The analysis worker's host run in this process (the real landscape jobs, cancels
 * and progress), behind the WorkerLike shape the client expects, recording every
 * message the page posts so a test can count the jobs it started.
 */
import { createAnalysisHost } from '../../src/analysis/worker-host';
import type { AnalysisRequest, AnalysisResponse, LandscapeRequest } from '../../src/analysis/worker-protocol';
import type { WorkerLike } from '../../src/ui/analysis-client';

/** The analysis worker's host in this process (the real jobs), recording what the page posts. */
export class RecordingWorker implements WorkerLike {
  readonly posted: AnalysisRequest[] = [];
  private readonly listeners: ((e: MessageEvent<AnalysisResponse>) => void)[] = [];
  private alive = true;
  private readonly host = createAnalysisHost(
    (m) => {
      if (this.alive) for (const l of this.listeners) l({ data: structuredClone(m) } as MessageEvent<AnalysisResponse>);
    },
    () => {
      throw new Error('no solvers here');
    },
  );
  postMessage(m: AnalysisRequest): void {
    this.posted.push(m);
    this.host(structuredClone(m));
  }
  addEventListener(type: 'message' | 'error', l: (e: never) => void): void {
    if (type === 'message') this.listeners.push(l as (e: MessageEvent<AnalysisResponse>) => void);
  }
  terminate(): void {
    this.alive = false;
  }
  /** The landscape jobs started so far. */
  get jobs(): LandscapeRequest[] {
    return this.posted.filter((m): m is LandscapeRequest => m.type === 'landscape');
  }
}

/** Lets the task end: the θ-space panel posts what a task asked for in a microtask. */
export const endOfTask = () => new Promise((r) => setTimeout(r, 0));
