import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { createProblem } from '../../src/solvers/problem';
import { lm, type LmOptions, type LmState } from '../../src/solvers/lm';
import { record, solve } from '../../src/solvers/run';
import { createFkState, forwardKinematics, restPose, createSkeleton, hingeJoint } from '../../src/kinematics';
import {
  ballChain,
  chainProblem,
  generalPathChainProblem,
  planarArm,
  randomPointInBall,
  seededRandom,
  targetsInReach,
} from './test-problems';
import type { Problem } from '../../src/solvers/problem';

/** The twin problems of the fast/general comparisons really take the two paths. */
function expectPaths(fast: Problem, general: Problem): void {
  expect((lm.init(fast, restPose(fast.skeleton)) as LmState).fused).toBe(true);
  expect((lm.init(general, restPose(general.skeleton)) as LmState).fused).toBe(false);
}

describe('lm', () => {
  for (let bones = 5; bones <= 20; bones++) {
    it(`converges 100 % to 1e-6 from rest on 200 targets inside 0.7 of the reach (${bones} unit bones, 3-DOF balls)`, () => {
      const targets = targetsInReach(1000 + bones, 200, bones, 0.7);
      const problem = chainProblem(bones, [0, 0, 0]);
      const theta0 = restPose(problem.skeleton);
      const fk = createFkState(problem.skeleton);
      let worst = 0,
        iterations = 0;
      for (const t of targets) {
        problem.effectors[0].target = [t[0], t[1], t[2]];
        const res = solve(lm, problem, theta0, { tolerance: 1e-6, maxIterations: 100 });
        expect(res.status, `target ${t}`).toBe('converged');
        // Independent check: plain FK of the returned θ.
        forwardKinematics(problem.skeleton, res.theta, fk);
        const e = Math.hypot(fk.p[3 * bones] - t[0], fk.p[3 * bones + 1] - t[1], fk.p[3 * bones + 2] - t[2]);
        worst = Math.max(worst, e);
        iterations += res.iterations;
      }
      expect(worst).toBeLessThanOrEqual(1e-6);
      expect(iterations / targets.length).toBeLessThan(30);
    });
  }

  for (const options of [
    { scaling: 'marquardt' },
    { form: 'trust-region' },
    { form: 'trust-region', scaling: 'marquardt' },
    { update: 'classic' },
    { jacobian: 'ad' },
    { jacobian: 'fd' },
  ] as LmOptions[]) {
    it(`converges with ${JSON.stringify(options)} on 10 bones`, () => {
      const problem = chainProblem(10, [0, 0, 0]);
      const theta0 = restPose(problem.skeleton);
      for (const t of targetsInReach(77, 50, 10, 0.7)) {
        problem.effectors[0].target = [t[0], t[1], t[2]];
        const res = solve(lm, problem, theta0, { ...options, tolerance: 1e-6 });
        expect(res.status, `target ${t}`).toBe('converged');
      }
    });
  }

  it('never raises the error with an accepted step (property, all forms and scalings)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 8 }),
        fc.integer({ min: 1, max: 1e9 }),
        fc.constantFrom<LmOptions>(
          {},
          { scaling: 'marquardt' },
          { form: 'trust-region' },
          { update: 'classic', lambda0: 1e-6 },
        ),
        (bones, seed, options) => {
          const rand = seededRandom(seed);
          // Reachable or not: radius up to 1.3 × reach.
          const t = randomPointInBall(rand, 1.3 * bones);
          const trace = record(lm, chainProblem(bones, t), restPose(ballChain(bones)), {
            ...options,
            maxIterations: 40,
          });
          let error = trace.events[0].error;
          for (const e of trace.events.slice(1)) {
            if (e.type !== 'lm-trial') continue;
            if (e.accepted) {
              expect(e.error).toBeLessThanOrEqual(error);
              expect(e.rho as number).toBeGreaterThan(0);
            } else expect(e.error).toBe(error);
            error = e.error;
          }
        },
      ),
      { seed: 42, numRuns: 150 },
    );
  });

  it('reports one event per trial with J, r, λ, D, Δθ, predicted and actual reduction, ρ, accepted and μ', () => {
    const trace = record(lm, chainProblem(4, [1.5, 2, 0.5]), restPose(ballChain(4)), { lambda0: 100 });
    const trials = trace.events.filter((e) => e.type === 'lm-trial');
    expect(trials.length).toBeGreaterThan(2);
    for (const e of trials) {
      expect((e.J as number[][]).length).toBe(3);
      expect((e.J as number[][])[0].length).toBe(12);
      expect((e.r as number[]).length).toBe(3);
      expect((e.D as number[]).length).toBe(12);
      expect((e.dTheta as number[]).length).toBe(12);
      for (const k of ['lambda', 'predicted', 'actual', 'rho', 'mu'] as const)
        expect(Number.isFinite(e[k]), k).toBe(true);
      // ρ = actual / predicted, μ = ‖DΔθ‖
      expect(e.rho as number).toBeCloseTo((e.actual as number) / (e.predicted as number), 12);
      const D = e.D as number[],
        d = e.dTheta as number[];
      expect(e.mu as number).toBeCloseTo(Math.hypot(...d.map((v, i) => v * D[i])), 12);
    }
    expect(trace.status).toBe('converged');
  });

  it('keeps ‖DΔθ‖ within the trust radius in the trust-region form, even when the secular iterations run out', () => {
    for (const maxSecularIterations of [10, 1]) {
      // The fast path (one effector, D = I) and the general one (far limits).
      const fast = chainProblem(6, [2, 3, -1]),
        general = generalPathChainProblem(6, [2, 3, -1]);
      expectPaths(fast, general);
      for (const problem of [fast, general]) {
        const trace = record(lm, problem, restPose(problem.skeleton), {
          form: 'trust-region',
          mu0: 0.05,
          maxSecularIterations,
        });
        const trials = trace.events.filter((e) => e.type === 'lm-trial');
        expect(trials.some((e) => (e.secularIterations as number) > 0)).toBe(true);
        for (const e of trials) expect(e.mu as number).toBeLessThanOrEqual(1.1 * (e.radius as number) + 1e-15);
        expect(trace.status).toBe('converged');
      }
    }
  });

  it('takes the same trust-region steps on the one-effector fast path as on the general path', () => {
    // Far limits (never reached) send the same problem down the general path: n × 1 steps
    // and ‖DΔθ‖ summed over the columns, where the fast path solves the secular equation
    // with 3 × 3 algebra only (‖y‖² = uᵀ(JJᵀ)u). They may differ only by rounding.
    for (const [t, mu0] of [
      [[2, 3, -1], 0.05],
      [[0.5, -1, 0.2], 1],
      [[4, 1, 1], 'auto'],
    ] as const) {
      const fast = chainProblem(6, t),
        general = generalPathChainProblem(6, t);
      expectPaths(fast, general);
      const options: LmOptions = { form: 'trust-region', mu0 };
      const a = record(lm, fast, restPose(fast.skeleton), options),
        b = record(lm, general, restPose(general.skeleton), options);
      expect(a.status).toBe('converged');
      expect(b.status).toBe(a.status);
      const ta = a.events.filter((e) => e.type === 'lm-trial'),
        tb = b.events.filter((e) => e.type === 'lm-trial');
      expect(tb.length).toBe(ta.length);
      for (let i = 0; i < ta.length; i++) {
        const ea = ta[i],
          eb = tb[i];
        expect(eb.accepted).toBe(ea.accepted);
        expect(eb.secularIterations).toBe(ea.secularIterations);
        expect(eb.lambda as number).toBeCloseTo(ea.lambda as number, 9);
        expect(eb.error as number).toBeCloseTo(ea.error as number, 9);
      }
    }
  });

  it('converges quadratically on a planar arm (a zero z row of J does not make it singular)', () => {
    const arm = planarArm([1, 1, 1]);
    const problem = createProblem({ skeleton: arm, effectors: [{ joint: 'end', target: [1.2, 1.5, 0] }] });
    const res = solve(lm, problem, Float64Array.from([0.2, 0.3, 0.4]), { tolerance: 1e-12 });
    expect(res.status).toBe('converged');
    expect(res.error).toBeLessThan(1e-12);
  });

  it('says unreachable for a target beyond the reach, with the chain stretched toward it', () => {
    const problem = chainProblem(5, [4, 5, 2]);
    const res = solve(lm, problem, restPose(problem.skeleton), { maxIterations: 200 });
    expect(res.status).toBe('unreachable');
    const fk = forwardKinematics(problem.skeleton, res.theta, createFkState(problem.skeleton));
    const dir = Math.hypot(4, 5, 2);
    expect(Array.from(fk.p.subarray(15, 18))).toBeCloseToArray([(5 * 4) / dir, (5 * 5) / dir, (5 * 2) / dir], 1e-4);
  });

  it('gives a status, never NaN, for degenerate problems', () => {
    // Zero-length bones, a target on the base, a target exactly on the axis of the straight chain.
    const zero = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint('Z') },
      { name: 'b', parent: 'a', offset: [0, 0, 0], dofs: hingeJoint('Y') },
      { name: 'end', parent: 'b', offset: [0, 0, 0] },
    ]);
    const cases = [
      createProblem({ skeleton: zero, effectors: [{ joint: 'end', target: [1, 0, 0] }] }),
      chainProblem(3, [0, 0, 0]),
      chainProblem(3, [2, 0, 0]),
      chainProblem(3, [7, 0, 0]),
    ];
    for (const problem of cases) {
      for (const options of [{}, { form: 'trust-region' }, { scaling: 'marquardt' }] as LmOptions[]) {
        const trace = record(lm, problem, restPose(problem.skeleton), options);
        expect(['converged', 'stalled', 'unreachable', 'max-iterations']).toContain(trace.status);
        const text = JSON.stringify(trace);
        expect(text).not.toMatch(/NaN|Infinity|null,"rho"/);
        for (const e of trace.events) expect(e.theta.every(Number.isFinite)).toBe(true);
      }
    }
  });

  it('is deterministic: the same inputs give the same trace, bit for bit', () => {
    const a = record(lm, chainProblem(8, [2, 3, 1]), restPose(ballChain(8)));
    const b = record(lm, chainProblem(8, [2, 3, 1]), restPose(ballChain(8)));
    expect(JSON.stringify(a)).toBe(JSON.stringify(b));
  });

  it('honours joint limits and still converges on a target the limits allow', () => {
    const arm = planarArm([1, 1, 1], { min: -1, max: 1 });
    const problem = createProblem({ skeleton: arm, effectors: [{ joint: 'end', target: [0.5, 2.2, 0] }] });
    const trace = record(lm, problem, new Float64Array(3), {});
    for (const e of trace.events)
      for (const v of e.theta) {
        expect(v).toBeGreaterThanOrEqual(-1);
        expect(v).toBeLessThanOrEqual(1);
      }
    expect(trace.status).toBe('converged');
  });
});
