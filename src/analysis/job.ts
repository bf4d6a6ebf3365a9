/**
 * An analysis computation that can be advanced a few units at a time, so a worker
 * can report progress and honour a cancel between chunks, and a test can run it to
 * the end in one call. A unit is one grid row, one start pose or one solve.
 */
import { AnalysisError } from './objective';

export interface Job<R> {
  /** Units in the whole job. */
  readonly total: number;
  /** Units finished so far. */
  readonly done: number;
  /** Does at most `units` more units; returns true when the job is finished. */
  advance(units: number): boolean;
  /** The result; throws if the job is not finished. */
  result(): R;
}

/**
 * A job of `total` units done one at a time in order: `unit(k)` does unit k, and
 * `result()` is asked for only once every unit is done (`name` says whose job it was).
 */
export function unitJob<R>(name: string, total: number, unit: (k: number) => void, result: () => R): Job<R> {
  let done = 0;
  return {
    total,
    get done() {
      return done;
    },
    advance(units: number): boolean {
      const end = Math.min(total, done + Math.max(1, units));
      for (; done < end; done++) unit(done);
      return done >= total;
    },
    result(): R {
      if (done < total) throw new Error(`${name}: result() before the job finished`);
      return result();
    },
  };
}

/** Runs a job to the end in one call (tests, benchmarks, the CLI). */
export function runJob<R>(job: Job<R>): R {
  while (!job.advance(job.total - job.done || 1)) {
    /* each call does all that is left */
  }
  return job.result();
}

/**
 * The most solver iterations one analysis job may ask for: starts (a basin map's grid
 * cells, a batch's targets × solvers) times each solve's maxIterations. The defaults ask
 * for about 10⁶ (100 × 100 starts of 100 iterations), a lesson's largest batch about 10⁷;
 * 10⁹ is minutes of work at most, every solve cancellable, where a grid of 2000 × 2000
 * starts at MAX_ITERATIONS_CEILING would be 4 · 10¹³.
 */
export const MAX_JOB_ITERATIONS = 1_000_000_000;

/** Refuses a job of `starts` solves of up to `maxIterations` each above MAX_JOB_ITERATIONS, saying which. */
export function checkJobWork(starts: number, maxIterations: number, what: string): void {
  const work = starts * maxIterations;
  if (work > MAX_JOB_ITERATIONS) {
    throw new AnalysisError(
      `${what}: ${starts} solves × maxIterations ${maxIterations} = ${work} iterations, ` +
        `more than MAX_JOB_ITERATIONS = ${MAX_JOB_ITERATIONS}; ask for fewer starts or iterations`,
    );
  }
}
