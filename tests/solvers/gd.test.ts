import { describe, expect, it } from 'vitest';
import '../test-utils';
import { createProblem } from '../../src/solvers/problem';
import { gd } from '../../src/solvers/gd';
import { record, solve } from '../../src/solvers/run';
import { restPose } from '../../src/kinematics';
import { ballChain, planarArm } from './test-problems';

const armProblem = (target: [number, number, number]) =>
  createProblem({ skeleton: planarArm([1, 0.8]), effectors: [{ joint: 'end', target }] });

describe('gd', () => {
  it('converges linearly with a line search: the error ratios e_{k+1}/e_k settle to a constant below 1', () => {
    const trace = record(gd, armProblem([1.1, 0.9, 0]), Float64Array.from([0.5, 0.9]), {
      tolerance: 1e-8,
      maxIterations: 5000,
    });
    expect(trace.status).toBe('converged');
    const errors = trace.events.filter((e) => e.type === 'gd-iteration').map((e) => e.error);
    const ratios = errors.slice(1).map((e, k) => e / errors[k]);
    const tail = ratios.slice(-20);
    for (const q of tail) expect(q).toBeLessThan(1);
    // Linear, not quadratic: the ratio does not go to 0.
    expect(Math.min(...tail)).toBeGreaterThan(0.01);
  });

  it('converges with a fixed α small enough for the curvature', () => {
    const res = solve(gd, armProblem([1.1, 0.9, 0]), Float64Array.from([0.5, 0.9]), {
      lineSearch: 'none',
      alpha: 0.3,
      tolerance: 1e-6,
      maxIterations: 5000,
    });
    expect(res.status).toBe('converged');
  });

  it('reports each line-search evaluation with α, F and the Armijo bound, accepting exactly when F ≤ bound', () => {
    const trace = record(
      gd,
      createProblem({ skeleton: ballChain(5), effectors: [{ joint: 'end', target: [2, 2, 1] }] }),
      restPose(ballChain(5)),
      { maxIterations: 30, alpha: 4 },
    );
    const ls = trace.events.filter((e) => e.type === 'line-search');
    expect(ls.some((e) => !e.accepted)).toBe(true);
    let lastAlpha = Infinity,
      iteration = -1;
    for (const e of ls) {
      expect(e.accepted).toBe((e.F as number) <= (e.bound as number));
      if (e.iteration === iteration) expect(e.alpha as number).toBeCloseTo(lastAlpha * 0.5, 14);
      iteration = e.iteration;
      lastAlpha = e.alpha as number;
      // the bound is F0 + c gᵀΔθ with gᵀΔθ < 0
      expect(e.slope as number).toBeLessThan(0);
      expect(e.bound as number).toBeCloseTo((e.F0 as number) + 1e-4 * (e.slope as number), 12);
    }
    // Every iteration ends with one gd-iteration event after its evaluations, and the error never rises.
    const iters = trace.events.filter((e) => e.type === 'gd-iteration');
    for (const e of iters) expect(e.error).toBeLessThanOrEqual(e.errorBefore as number);
  });

  it('with α far too large a fixed step ends with a status and finite numbers', () => {
    const trace = record(
      gd,
      createProblem({ skeleton: ballChain(6), effectors: [{ joint: 'end', target: [2, 3, 1] }] }),
      restPose(ballChain(6)),
      { lineSearch: 'none', alpha: 5, maxIterations: 300 },
    );
    expect(['diverged', 'stalled', 'max-iterations']).toContain(trace.status);
    expect(trace.status).not.toBe('converged');
    expect(JSON.stringify(trace)).not.toMatch(/NaN|Infinity|null/);
  });

  it('says unreachable for a target beyond the reach', () => {
    const res = solve(gd, armProblem([3, 1, 0]), Float64Array.from([0.3, 0.3]), { maxIterations: 20000 });
    expect(res.status).toBe('unreachable');
  });

  it('honours joint limits', () => {
    const arm = planarArm([1, 1], { min: -0.5, max: 0.5 });
    const trace = record(
      gd,
      createProblem({ skeleton: arm, effectors: [{ joint: 'end', target: [0, 2, 0] }] }),
      new Float64Array(2),
      { maxIterations: 500 },
    );
    for (const e of trace.events) for (const v of e.theta) expect(Math.abs(v)).toBeLessThanOrEqual(0.5);
    // Pressed against the limit: both joints end at +0.5, where the projected gradient vanishes.
    expect(trace.events.at(-1)!.theta).toBeCloseToArray([0.5, 0.5], 1e-12);
    expect(['stalled', 'unreachable']).toContain(trace.status);
  });
});
