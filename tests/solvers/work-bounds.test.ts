import { describe, expect, it } from 'vitest';
import { restPose } from '../../src/kinematics';
import { gd } from '../../src/solvers/gd';
import { lm } from '../../src/solvers/lm';
import { record } from '../../src/solvers/run';
import {
  MAX_EVALUATIONS_CEILING,
  MAX_SECULAR_ITERATIONS_CEILING,
  MAX_TRIALS_CEILING,
} from '../../src/solvers/work-bounds';
import { chainProblem } from './test-problems';

/** The sweep's case: a 2-bone chain and a target beyond its reach of 2. */
const problem = () => chainProblem(2, [5, 5, 0]);

describe('MAX_EVALUATIONS_CEILING', () => {
  it('refuses a gd line search with more evaluations per iteration, naming the ceiling', () => {
    const p = problem();
    for (const options of [
      { backtrack: 0.999999, maxEvaluations: 1_000_000_000 },
      { alpha: 1e300, backtrack: 0.9999999999, maxEvaluations: MAX_EVALUATIONS_CEILING + 1 },
    ]) {
      expect(() => gd.init(p, restPose(p.skeleton), options)).toThrow(
        new RangeError(
          `gd: option maxEvaluations must be at most MAX_EVALUATIONS_CEILING = ${MAX_EVALUATIONS_CEILING}, got ${options.maxEvaluations}`,
        ),
      );
    }
  });

  it('lets a recorded solve at the ceiling with β close to 1 end, one event per evaluation', () => {
    const p = problem();
    const trace = record(gd, p, restPose(p.skeleton), {
      alpha: 1e300,
      backtrack: 0.9999999999,
      maxEvaluations: MAX_EVALUATIONS_CEILING,
    });
    expect(trace.status).toBe('unreachable');
    const searches = trace.events.filter((e) => e.type === 'line-search');
    expect(searches.length).toBeLessThanOrEqual(MAX_EVALUATIONS_CEILING * trace.iterations);
    expect(searches.every((e) => Number.isFinite(e.error))).toBe(true);
  });
});

describe('MAX_TRIALS_CEILING', () => {
  it('refuses an lm iteration with more trials, naming the ceiling', () => {
    const p = problem();
    expect(() => lm.init(p, restPose(p.skeleton), { maxTrials: 1_000_000_000 })).toThrow(
      new RangeError(`lm: option maxTrials must be at most MAX_TRIALS_CEILING = ${MAX_TRIALS_CEILING}, got 1000000000`),
    );
    expect(() => lm.init(p, restPose(p.skeleton), { maxTrials: MAX_TRIALS_CEILING })).not.toThrow();
  });
});

describe('MAX_SECULAR_ITERATIONS_CEILING', () => {
  it('refuses a trust-region trial with more secular iterations, naming the ceiling', () => {
    const p = problem();
    const options = { form: 'trust-region', maxSecularIterations: MAX_SECULAR_ITERATIONS_CEILING + 1 } as const;
    expect(() => lm.init(p, restPose(p.skeleton), options)).toThrow(
      `MAX_SECULAR_ITERATIONS_CEILING = ${MAX_SECULAR_ITERATIONS_CEILING}, got ${MAX_SECULAR_ITERATIONS_CEILING + 1}`,
    );
  });
});
