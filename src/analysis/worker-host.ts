/**
 * The analysis worker's logic, apart from the Worker global so Vitest can drive it:
 * createAnalysisHost(post, resolveSolver) returns a message handler that starts jobs,
 * runs them in time slices with progress, and honours cancels between slices.
 * Jobs run one at a time in the order they arrive; a cancel removes a queued job too.
 */
import type { Solver, SolverState } from '../solvers/solver';
import type { SolverKind } from '../trace/trace';
import { basinJob, type ResetFn } from './basin';
import { batchJob } from './batch';
import type { Job } from './job';
import { landscapeJob } from './landscape';
import type { RaceContestant } from './race';
import {
  SLICE_MS,
  transferables,
  type AnalysisRequest,
  type AnalysisResponse,
  type JobRequest,
} from './worker-protocol';

/** A solver by kind, with its reset when it has one (the registry's SolverEntry has this shape). */
export type SolverResolver = (kind: SolverKind) => {
  // The registry holds solvers of different option types; each job passes its own options.
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  readonly solver: Solver<any, SolverState>;
  readonly reset?: ResetFn;
};
export type Post = (message: AnalysisResponse, transfer?: ArrayBuffer[]) => void;

interface Running {
  readonly id: number;
  readonly job: Job<unknown>;
  readonly started: number;
}

/**
 * Runs `cb` after pending messages: mostly on a MessageChannel tick (no 4 ms timer
 * clamp), but every fourth time on a timer, because some hosts (Node) drain a port's
 * messages in one go and would otherwise starve timers and incoming messages.
 */
function defaultYield(): (cb: () => void) => void {
  if (typeof MessageChannel !== 'function') return (cb) => setTimeout(cb, 0);
  const ch = new MessageChannel();
  const queue: (() => void)[] = [];
  ch.port1.onmessage = () => queue.shift()?.();
  // Node keeps a process alive on an open port; unref lets tests and the CLI exit.
  (ch.port1 as unknown as { unref?: () => void }).unref?.();
  let n = 0;
  return (cb) => {
    if (++n % 4 === 0) {
      setTimeout(cb, 0);
      return;
    }
    queue.push(cb);
    ch.port2.postMessage(0);
  };
}

export function createAnalysisHost(
  post: Post,
  resolveSolver: SolverResolver,
  later = defaultYield(),
): (request: AnalysisRequest) => void {
  const queue: JobRequest[] = [];
  let running: Running | null = null;
  const cancelled = new Set<number>();
  let scheduled = false;

  const makeJob = (r: JobRequest): Job<unknown> => {
    switch (r.type) {
      case 'landscape':
        return landscapeJob(r.problem, r.grid);
      case 'basin': {
        const e = resolveSolver(r.solver.kind);
        return basinJob(r.problem, e.solver, r.grid, r.solver.options, e.reset);
      }
      case 'batch': {
        const contestants: RaceContestant[] = r.solvers.map((s) => {
          const e = resolveSolver(s.kind);
          return { kind: s.kind, solver: e.solver, reset: e.reset, options: s.options };
        });
        return batchJob(r.problem, contestants, r.batch);
      }
    }
  };

  const fail = (id: number, e: unknown) =>
    post({ type: 'error', id, message: e instanceof Error ? e.message : String(e) });

  const tick = () => {
    scheduled = false;
    if (!running) {
      const next = queue.shift();
      if (!next) return;
      try {
        running = { id: next.id, job: makeJob(next), started: performance.now() };
      } catch (e) {
        fail(next.id, e);
        schedule();
        return;
      }
    }
    const r = running;
    if (cancelled.has(r.id)) {
      cancelled.delete(r.id);
      running = null;
      post({ type: 'cancelled', id: r.id });
      schedule();
      return;
    }
    try {
      // Advance in small steps until the slice's time is used, so one slice stays near SLICE_MS
      // whatever a unit costs (a landscape row or one LM solve).
      const t0 = performance.now();
      let step = 1,
        finished = false;
      while (!finished && performance.now() - t0 < SLICE_MS) {
        const before = performance.now();
        finished = r.job.advance(step);
        // Grow the step while units are cheap, to keep the clock reads rare.
        if (performance.now() - before < SLICE_MS / 8) step *= 2;
      }
      if (finished) {
        const result = r.job.result() as never;
        running = null;
        post({ type: 'progress', id: r.id, done: r.job.total, total: r.job.total });
        post({ type: 'result', id: r.id, result, ms: performance.now() - r.started }, transferables(result));
      } else {
        post({ type: 'progress', id: r.id, done: r.job.done, total: r.job.total });
      }
    } catch (e) {
      running = null;
      fail(r.id, e);
    }
    schedule();
  };

  const schedule = () => {
    if (scheduled || (!running && queue.length === 0)) return;
    scheduled = true;
    later(tick);
  };

  return (request: AnalysisRequest) => {
    if (request.type === 'cancel') {
      const k = queue.findIndex((q) => q.id === request.id);
      if (k >= 0) {
        queue.splice(k, 1);
        post({ type: 'cancelled', id: request.id });
      } else if (running?.id === request.id) {
        cancelled.add(request.id);
        schedule();
      }
      return;
    }
    queue.push(request);
    schedule();
  };
}
