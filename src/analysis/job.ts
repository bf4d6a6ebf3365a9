/**
 * An analysis computation that can be advanced a few units at a time, so a worker
 * can report progress and honour a cancel between chunks, and a test can run it to
 * the end in one call. A unit is one grid row, one start pose or one solve.
 */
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
    get done() { return done; },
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
  while (!job.advance(job.total - job.done || 1)) { /* each call does all that is left */ }
  return job.result();
}
