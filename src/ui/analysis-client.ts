/**
 * The page's handle on the analysis worker: typed promises with progress and
 * cancellation, so a view asks for a landscape and keeps drawing while it computes.
 *
 *   const client = createAnalysisClient();
 *   const ctrl = new AbortController();
 *   const land = await client.landscape(problem, { resolution: 200 }, { onProgress: (d, t) => …, signal: ctrl.signal });
 *   ctrl.abort();        // rejects with AnalysisCancelled once the worker has stopped
 *   client.dispose();    // terminates the worker, rejects whatever is still pending
 *
 * Messages are described in src/analysis/worker-protocol.ts. The worker is created
 * lazily on the first request and shared by every job of this client.
 */
import type { BasinMap } from '../analysis/basin';
import type { BatchResult, BatchSpec } from '../analysis/batch';
import type { GridSpec } from '../analysis/grid';
import type { Landscape, LandscapeSpec } from '../analysis/landscape';
import type {
  AnalysisRequest,
  AnalysisResponse,
  ContestantSpec,
  JobRequest,
  ResultTypes,
} from '../analysis/worker-protocol';
import type { Problem } from '../solvers/problem';
import { t } from '../i18n';

/** What the client needs of a Worker; tests pass an in-process stand-in. */
export interface WorkerLike {
  postMessage(message: AnalysisRequest): void;
  addEventListener(type: 'message', listener: (e: MessageEvent<AnalysisResponse>) => void): void;
  addEventListener(type: 'error', listener: (e: ErrorEvent) => void): void;
  terminate(): void;
}

export interface JobOptions {
  onProgress?(done: number, total: number): void;
  signal?: AbortSignal;
}

export interface JobOutcome<R> {
  readonly result: R;
  /** Time the worker spent from start to result, ms. */
  readonly ms: number;
}

export class AnalysisCancelled extends Error {
  override name = 'AnalysisCancelled';
}

export interface AnalysisClient {
  /** The landscape F(θ) over a grid; `grid.isoLevels` asks the worker to trace that many iso-lines too. */
  landscape(problem: Problem, grid: LandscapeSpec, options?: JobOptions): Promise<JobOutcome<Landscape>>;
  basin(problem: Problem, grid: GridSpec, solver: ContestantSpec, options?: JobOptions): Promise<JobOutcome<BasinMap>>;
  batch(
    problem: Problem,
    solvers: readonly ContestantSpec[],
    batch: BatchSpec,
    options?: JobOptions,
  ): Promise<JobOutcome<BatchResult>>;
  dispose(): void;
}

interface Pending {
  resolve(v: JobOutcome<unknown>): void;
  reject(e: Error): void;
  onProgress?(done: number, total: number): void;
  cleanup(): void;
}

export function defaultAnalysisWorker(): WorkerLike {
  return new Worker(new URL('../workers/analysis.worker.ts', import.meta.url), {
    type: 'module',
    name: 'kinelab-analysis',
  }) as unknown as WorkerLike;
}

export function createAnalysisClient(factory: () => WorkerLike = defaultAnalysisWorker): AnalysisClient {
  let worker: WorkerLike | null = null;
  let nextId = 1;
  const pending = new Map<number, Pending>();

  const settle = (id: number) => {
    const p = pending.get(id);
    pending.delete(id);
    p?.cleanup();
    return p;
  };

  const onMessage = (e: MessageEvent<AnalysisResponse>) => {
    const m = e.data;
    switch (m.type) {
      case 'progress':
        pending.get(m.id)?.onProgress?.(m.done, m.total);
        break;
      case 'result':
        settle(m.id)?.resolve({ result: m.result, ms: m.ms });
        break;
      case 'error':
        settle(m.id)?.reject(new Error(t().analysis.workerError(m.message)));
        break;
      case 'cancelled':
        settle(m.id)?.reject(new AnalysisCancelled('analysis cancelled'));
        break;
    }
  };

  const ensure = (): WorkerLike => {
    if (worker) return worker;
    const w = factory();
    w.addEventListener('message', onMessage);
    // A worker that fails to load or throws outside a job fails everything pending, with its message.
    w.addEventListener('error', (e: ErrorEvent) => {
      for (const id of [...pending.keys()])
        settle(id)?.reject(new Error(t().analysis.workerFailed(e.message || t().analysis.workerNoStart)));
    });
    worker = w;
    return w;
  };

  function run<K extends JobRequest['type']>(
    request: Omit<Extract<JobRequest, { type: K }>, 'id'>,
    options: JobOptions = {},
  ): Promise<JobOutcome<ResultTypes[K]>> {
    const { signal, onProgress } = options;
    if (signal?.aborted) return Promise.reject(new AnalysisCancelled('analysis cancelled'));
    const w = ensure();
    const id = nextId++;
    return new Promise((resolve, reject) => {
      const onAbort = () => w.postMessage({ type: 'cancel', id });
      signal?.addEventListener('abort', onAbort, { once: true });
      pending.set(id, {
        resolve: resolve as (v: JobOutcome<unknown>) => void,
        reject,
        onProgress,
        cleanup: () => signal?.removeEventListener('abort', onAbort),
      });
      w.postMessage({ ...request, id } as unknown as AnalysisRequest);
    });
  }

  return {
    landscape: (problem, grid, options) => run<'landscape'>({ type: 'landscape', problem, grid }, options),
    basin: (problem, grid, solver, options) => run<'basin'>({ type: 'basin', problem, grid, solver }, options),
    batch: (problem, solvers, batch, options) => run<'batch'>({ type: 'batch', problem, solvers, batch }, options),
    dispose() {
      worker?.terminate();
      worker = null;
      for (const id of [...pending.keys()]) settle(id)?.reject(new AnalysisCancelled('analysis client disposed'));
    },
  };
}
