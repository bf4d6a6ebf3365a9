import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { seededRandom } from '../test-utils';
import {
  ballJoint,
  createFkState,
  createSkeleton,
  forwardKinematics,
  hingeJoint,
  planarArm,
  pointToWorld,
  serialChain,
  type Limits,
} from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { record, solve } from '../../src/solvers/run';
import { ccd, type CcdOrder } from '../../src/solvers/ccd';

type V = [number, number, number];

/** A target inside `frac` of the reach, in a random direction (3D, or the xy-plane). */
function randomTarget(rand: () => number, reach: number, frac: number, planar: boolean): V {
  for (;;) {
    const v: V = [2 * rand() - 1, 2 * rand() - 1, planar ? 0 : 2 * rand() - 1];
    const n = Math.hypot(...v);
    if (n > 0.1 && n <= 1)
      return [
        (v[0] / n) * reach * frac * rand(),
        (v[1] / n) * reach * frac * rand(),
        (v[2] / n) * reach * frac * rand(),
      ].map((x, i) => (i === 2 && planar ? 0 : x)) as V;
  }
}

describe('ccd', () => {
  const orders: CcdOrder[] = ['leaf-to-root', 'root-to-leaf'];

  it('converges on reachable targets for ball and hinge chains, in both orders', () => {
    const rand = seededRandom(7);
    for (const joint of ['ball', 'hinge'] as const) {
      for (const order of orders) {
        const sk = serialChain({ lengths: [1, 1, 1, 1, 1], joint });
        let converged = 0;
        for (let trial = 0; trial < 40; trial++) {
          const target = randomTarget(rand, 5, 0.9, joint === 'hinge');
          const theta0 = Float64Array.from({ length: sk.dofCount }, () => 0.4 * (rand() - 0.5));
          const res = solve(ccd, createProblem({ skeleton: sk, effectors: [{ joint: 'end', target }] }), theta0, {
            order,
            maxIterations: 500,
            tolerance: 1e-6,
          });
          if (res.status === 'converged') converged++;
          // Whatever happens, the result is a real pose whose error is what it says.
          const fk = forwardKinematics(sk, res.theta, createFkState(sk));
          expect(Math.hypot(fk.p[15] - target[0], fk.p[16] - target[1], fk.p[17] - target[2])).toBeCloseTo(
            res.error,
            12,
          );
        }
        expect(converged, `${joint} ${order}`).toBeGreaterThanOrEqual(38);
      }
    }
  });

  it('never raises the error at a joint step (property), with and without limits', () => {
    const coord = fc.double({ min: -4, max: 4, noNaN: true });
    fc.assert(
      fc.property(
        fc.tuple(coord, coord, coord),
        fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: 12, maxLength: 12 }),
        fc.constantFrom(...orders),
        fc.constantFrom<'axis-angle' | 'per-dof'>('axis-angle', 'per-dof'),
        fc.boolean(),
        (target, start, order, ball, limited) => {
          const limits: [Limits, Limits, Limits] | [] = limited
            ? [
                { min: -0.5, max: 0.5 },
                { min: -1, max: 0.2 },
                { min: -0.3, max: 1 },
              ]
            : [];
          const sk = createSkeleton([
            { name: 'a', parent: null, offset: [0, 0, 0], dofs: ballJoint('ZXY', limits) },
            { name: 'b', parent: 0, offset: [1, 0, 0], dofs: ballJoint('XYZ', limits) },
            { name: 'c', parent: 1, offset: [0.8, 0.1, 0], dofs: hingeJoint('Y', limited ? { min: -1, max: 1 } : {}) },
            { name: 'd', parent: 2, offset: [0.7, 0, 0.1], dofs: ballJoint('YZX', limits) },
            { name: 'e', parent: 3, offset: [0.5, 0, 0] },
          ]);
          const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'e', target }] });
          const trace = record(ccd, problem, start.slice(0, sk.dofCount), { order, ball, maxIterations: 8 });
          let last = trace.events[0].error;
          for (const e of trace.events) {
            if (e.type !== 'ccd-joint') continue;
            expect(e.errorBefore as number).toBeCloseTo(last, 12);
            expect(e.errorAfter as number).toBeLessThanOrEqual((e.errorBefore as number) + 1e-12);
            expect(e.error).toBe(e.errorAfter);
            last = e.error;
            if (limited)
              for (let k = 0; k < sk.dofCount; k++) {
                expect(e.theta[k]).toBeGreaterThanOrEqual(sk.dofMin[k]);
                expect(e.theta[k]).toBeLessThanOrEqual(sk.dofMax[k]);
              }
          }
        },
      ),
      { seed: 42, numRuns: 120 },
    );
  });

  it("reports one event per joint with the lecture's vectors, axis and angle", () => {
    const sk = serialChain({ lengths: [1, 1, 1], joint: 'ball' });
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [1, 1.5, 0.5] }] });
    const trace = record(ccd, problem, new Float64Array(sk.dofCount), { maxIterations: 3, tolerance: 0 });
    const joints = trace.events.filter((e) => e.type === 'ccd-joint');
    expect(joints.length).toBe(9);
    expect(joints.slice(0, 3).map((e) => e.joint)).toEqual(['joint2', 'joint1', 'joint0']);
    expect(joints.map((e) => e.endsIteration)).toEqual([false, false, true, false, false, true, false, false, true]);
    const first = joints[0];
    // At rest the effector is at (3, 0, 0) and joint 2 at (2, 0, 0): e = (1, 0, 0), t = x̃ − p₂.
    expect(first.pivot).toEqual([2, 0, 0]);
    expect(first.effectorVector).toEqual([1, 0, 0]);
    expect(first.targetVector).toEqual([-1, 1.5, 0.5]);
    // a = e × t / |e × t|, φ = angle between e and t.
    const t = [-1, 1.5, 0.5];
    const cross = [0, -0.5, 1.5];
    const n = Math.hypot(...cross);
    expect(first.axis).toBeCloseToArray(
      cross.map((c) => c / n),
      1e-15,
    );
    expect(first.angle).toBeCloseTo(Math.acos(-1 / Math.hypot(...t)), 12);
    // After the step the effector vector points along the target vector.
    const x = first.effectors[0];
    const e = [x[0] - 2, x[1], x[2]];
    const cos = (e[0] * t[0] + e[1] * t[1] + e[2] * t[2]) / (Math.hypot(...e) * Math.hypot(...t));
    expect(cos).toBeCloseTo(1, 12);
    expect(trace.events.at(-1)!.type).toBe('end');
  });

  it('turns root to leaf in that order and reaches the same kind of answer', () => {
    const sk = planarArm([1, 1, 1]);
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [1, 1.5, 0] }] });
    const trace = record(ccd, problem, [0.1, 0.2, 0.3], { order: 'root-to-leaf', maxIterations: 200 });
    expect(
      trace.events
        .filter((e) => e.type === 'ccd-joint')
        .slice(0, 3)
        .map((e) => e.joint),
    ).toEqual(['joint0', 'joint1', 'joint2']);
    expect(trace.status).toBe('converged');
  });

  it('keeps the incremental effector equal to FK of the recorded θ at every event', () => {
    const sk = serialChain({ lengths: [0.5, 1, 0.7, 0.3], joint: 'ball', order: 'YXZ' });
    for (const order of orders) {
      const problem = createProblem({
        skeleton: sk,
        effectors: [{ joint: 'end', point: [0.1, 0.2, 0], target: [0.3, 1.1, -0.8] }],
      });
      const trace = record(
        ccd,
        problem,
        Float64Array.from({ length: sk.dofCount }, (_, i) => Math.sin(i)),
        { order, maxIterations: 20 },
      );
      const fk = createFkState(sk);
      for (const e of trace.events) {
        forwardKinematics(sk, e.theta, fk);
        expect(pointToWorld(fk, 4, [0.1, 0.2, 0], [0, 0, 0])).toBeCloseToArray(e.effectors[0], 1e-12);
      }
    }
  });

  it('stretches toward an unreachable target and says so, with the nearest point', () => {
    const sk = serialChain({ lengths: [1, 1], joint: 'ball' });
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0, 3, 4] }] });
    const s = ccd.init(problem, [0.1, 0.1, 0.1, 0.2, 0.2, 0.2]);
    solve(ccd, problem, s.theta, undefined, s);
    expect(s.status).toBe('unreachable');
    expect(s.nearest![0]).toBeCloseToArray([0, 1.2, 1.6], 1e-12);
    expect(s.f).toBeCloseToArray([0, 1.2, 1.6], 1e-6);
  });

  it('gives a status and no NaN for degenerate problems', () => {
    const cases: { lengths: number[]; target: V }[] = [
      { lengths: [0, 1, 0], target: [0.3, 0.4, 0.5] },
      { lengths: [1, 1], target: [0, 0, 0] },
      { lengths: [1, 1], target: [2, 0, 0] },
      { lengths: [1, 1], target: [-2, 0, 0] },
      { lengths: [0, 0], target: [1, 0, 0] },
    ];
    for (const { lengths, target } of cases) {
      for (const order of orders) {
        const sk = serialChain({ lengths, joint: 'ball' });
        const res = solve(
          ccd,
          createProblem({ skeleton: sk, effectors: [{ joint: 'end', target }] }),
          new Float64Array(sk.dofCount),
          { order },
        );
        expect(Array.from(res.theta).every(Number.isFinite)).toBe(true);
        expect(Number.isFinite(res.error)).toBe(true);
        expect(['converged', 'stalled', 'unreachable', 'max-iterations']).toContain(res.status);
      }
    }
    // The exact straight reach from rest: already there.
    const sk = serialChain({ lengths: [1, 1], joint: 'ball' });
    expect(
      solve(ccd, createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [2, 0, 0] }] }), new Float64Array(6))
        .status,
    ).toBe('converged');
    // Straight the other way: e and t antiparallel at the last joint, whose π turn folds the
    // effector onto the root, where e = 0 for the root: CCD is stuck there and says so.
    const back = solve(
      ccd,
      createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [-2, 0, 0] }] }),
      new Float64Array(6),
    );
    expect(back.status).toBe('stalled');
    expect(back.error).toBeCloseTo(2, 12);
  });

  it('moves several effectors of a tree jointly, each joint for the effectors below it', () => {
    const sk = createSkeleton([
      { name: 'root', parent: null, offset: [0, 0, 0], dofs: ballJoint() },
      { name: 'spine', parent: 0, offset: [0, 1, 0], dofs: ballJoint() },
      { name: 'l', parent: 1, offset: [-0.5, 0, 0], dofs: ballJoint() },
      { name: 'lTip', parent: 2, offset: [-1, 0, 0] },
      { name: 'r', parent: 1, offset: [0.5, 0, 0], dofs: ballJoint() },
      { name: 'rTip', parent: 4, offset: [1, 0, 0] },
    ]);
    const problem = createProblem({
      skeleton: sk,
      effectors: [
        { joint: 'lTip', target: [-1, 1.8, 0.3] },
        { joint: 'rTip', target: [1.2, 1.5, -0.2] },
      ],
    });
    const trace = record(ccd, problem, new Float64Array(sk.dofCount), { maxIterations: 300, tolerance: 1e-6 });
    expect(trace.status).toBe('converged');
    let last = Infinity;
    for (const e of trace.events) {
      expect(e.error).toBeLessThanOrEqual(last + 1e-12);
      last = e.error;
    }
  });

  it('allocates nothing per iteration in solve(): the same state keeps its arrays', () => {
    const sk = serialChain({ lengths: [1, 1, 1, 1], joint: 'ball' });
    // Out of reach (|x̃| ≈ 5.2 > 4), so that all 50 sweeps run.
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [3, 3, 3] }] });
    const s = ccd.init(problem, new Float64Array(sk.dofCount), { tolerance: 0, minImprovement: -1, maxIterations: 50 });
    const { theta, f, fk } = s;
    solve(ccd, problem, theta, undefined, s);
    expect(s.theta).toBe(theta);
    expect(s.f).toBe(f);
    expect(s.fk).toBe(fk);
    expect(s.iteration).toBe(50);
  });
});
