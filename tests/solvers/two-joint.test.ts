import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import {
  ballJoint,
  createFkState,
  createSkeleton,
  forwardKinematics,
  planarArm,
  pointToWorld,
  serialChain,
  type EulerOrder,
} from '../../src/kinematics';
import { createProblem, ProblemError } from '../../src/solvers/problem';
import { record, solve } from '../../src/solvers/run';
import { twoJoint } from '../../src/solvers/two-joint';

type V = [number, number, number];
const sub = (a: ArrayLike<number>, b: ArrayLike<number>): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: ArrayLike<number>) => Math.hypot(a[0], a[1], a[2]);

/** The elbow's offset from the line base → target, projected on the pole's part across that line. */
function elbowSide(p0: ArrayLike<number>, p1: ArrayLike<number>, target: ArrayLike<number>, pole: V): number {
  const x = sub(target, p0);
  const n = norm(x);
  const u: V = [x[0] / n, x[1] / n, x[2] / n];
  const e = sub(p1, p0);
  const eu = dot(e, u),
    hu = dot(pole, u);
  return dot(
    [e[0] - eu * u[0], e[1] - eu * u[1], e[2] - eu * u[2]],
    [pole[0] - hu * u[0], pole[1] - hu * u[1], pole[2] - hu * u[2]],
  );
}

function bvhArm(order: EulerOrder) {
  return createSkeleton([
    {
      name: 'Hips',
      parent: null,
      offset: [0, 0, 0],
      dofs: [
        { kind: 'translation', axis: 'X' },
        { kind: 'translation', axis: 'Y' },
        { kind: 'translation', axis: 'Z' },
        ...ballJoint(order),
      ],
    },
    { name: 'Shoulder', parent: 0, offset: [0.2, 1.4, 0], dofs: ballJoint(order) },
    { name: 'Elbow', parent: 1, offset: [0.3, -0.05, 0.02], dofs: ballJoint(order) },
    { name: 'Wrist', parent: 2, offset: [0.25, 0.01, -0.03], dofs: ballJoint(order) },
    { name: 'Hand', parent: 3, offset: [0.08, 0, 0] },
  ]);
}

describe('twoJoint', () => {
  const coord = fc.double({ min: -1, max: 1, noNaN: true });
  const dir = fc.tuple(coord, coord, coord).filter((v) => norm(v) > 0.1);

  it('hits reachable targets to 1e-9 with both elbow solutions and puts the elbow on the pole side (ball joints)', () => {
    fc.assert(
      fc.property(
        dir,
        fc.double({ min: 0.05, max: 0.98, noNaN: true }),
        dir,
        fc.constantFrom<EulerOrder>('ZXY', 'XYZ', 'YZX', 'ZYX'),
        fc.array(fc.double({ min: -1.5, max: 1.5, noNaN: true }), { minLength: 12, maxLength: 12 }),
        (d, frac, pole, order, start) => {
          const sk = bvhArm(order);
          const theta0 = new Float64Array(sk.dofCount);
          for (let k = 3; k < sk.dofCount; k++) theta0[k] = start[k - 3] * (k < 6 ? 0.3 : 1);
          const fk = forwardKinematics(sk, theta0, createFkState(sk));
          const p0 = fk.p.subarray(3, 6);
          const hand = pointToWorld(fk, 3, [0.08, 0, 0], [0, 0, 0]);
          const l01 = norm(sub(fk.p.subarray(6, 9), p0)),
            l12 = norm(sub(hand, fk.p.subarray(6, 9)));
          // A target strictly inside the band: |l01 − l12| < r < l01 + l12.
          const lo = Math.abs(l01 - l12),
            hi = l01 + l12;
          const r = lo + (hi - lo) * frac;
          const n = norm(d);
          const target: V = [p0[0] + (r * d[0]) / n, p0[1] + (r * d[1]) / n, p0[2] + (r * d[2]) / n];
          // The effector is a point in the wrist's frame (the wrist itself keeps its rotation).
          const problem = createProblem({
            skeleton: sk,
            base: 'Shoulder',
            effectors: [{ joint: 'Wrist', point: [0.08, 0, 0], target }],
          });
          const sides: number[] = [];
          for (const elbow of ['toward-pole', 'away-from-pole'] as const) {
            const res = solve(twoJoint, problem, theta0, { pole, elbow });
            expect(res.status).toBe('converged');
            expect(res.error).toBeLessThan(1e-9);
            const after = forwardKinematics(sk, res.theta, createFkState(sk));
            expect(pointToWorld(after, 3, [0.08, 0, 0], [0, 0, 0])).toBeCloseToArray(target, 1e-9);
            // Only the shoulder's and elbow's rotations moved.
            for (const k of [0, 1, 2, 3, 4, 5, 12, 13, 14]) expect(res.theta[k]).toBe(theta0[k]);
            sides.push(elbowSide(after.p.subarray(3, 6), after.p.subarray(6, 9), target, pole));
          }
          const across = norm(pole) ** 2 - dot(pole, sub(target, p0)) ** 2 / r ** 2;
          if (across > 1e-3 && frac > 0.02 && frac < 0.97) {
            expect(sides[0]).toBeGreaterThan(0);
            expect(sides[1]).toBeLessThan(0);
          }
        },
      ),
      { seed: 42, numRuns: 150 },
    );
  });

  it('solves a planar hinge arm in its plane with both elbows, chosen by the pole', () => {
    const arm = planarArm([1, 0.7]);
    fc.assert(
      fc.property(
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: 0.32, max: 1.68, noNaN: true }),
        (phi, r) => {
          const target: V = [r * Math.cos(phi), r * Math.sin(phi), 0];
          const problem = createProblem({ skeleton: arm, effectors: [{ joint: 'end', target }] });
          const pole: V = [-Math.sin(phi), Math.cos(phi), 0];
          const elbows: number[] = [];
          for (const elbow of ['toward-pole', 'away-from-pole'] as const) {
            const res = solve(twoJoint, problem, [0.1, 0.2], { pole, elbow });
            expect(res.status).toBe('converged');
            expect(res.error).toBeLessThan(1e-9);
            const fk = forwardKinematics(arm, res.theta, createFkState(arm));
            elbows.push(elbowSide([0, 0, 0], fk.p.subarray(3, 6), target, pole));
          }
          expect(elbows[0]).toBeGreaterThan(0);
          expect(elbows[1]).toBeLessThan(0);
        },
      ),
      { seed: 42, numRuns: 200 },
    );
  });

  it("records one event per phase with the lecture's quantities", () => {
    const sk = serialChain({ lengths: [1, 0.8], joint: 'ball' });
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0.5, 1, 0.3] }] });
    const trace = record(twoJoint, problem, new Float64Array(sk.dofCount), { pole: [0, 0, 1] });
    expect(trace.events.map((e) => (e.type === 'two-joint-phase' ? e.phase : e.type))).toEqual([
      'start',
      'bend',
      'align',
      'twist',
      'end',
    ]);
    expect(trace.events.map((e) => e.endsIteration)).toEqual([true, false, false, true, true]);
    const [, bend, align, twist] = trace.events;
    if (bend.type !== 'two-joint-phase' || bend.phase !== 'bend') throw new Error('event 1 is not the bend');
    if (align.type !== 'two-joint-phase' || align.phase !== 'align') throw new Error('event 2 is not the alignment');
    if (twist.type !== 'two-joint-phase' || twist.phase !== 'twist') throw new Error('event 3 is not the twist');
    const d = Math.hypot(0.5, 1, 0.3);
    expect(bend.l01).toBeCloseTo(1, 14);
    expect(bend.l12).toBeCloseTo(0.8, 14);
    expect(bend.l0x).toBeCloseTo(d, 14);
    // Law of cosines: cos β = (l01² + l12² − d²) / (2 l01 l12), and the arm now has that interior angle.
    expect(bend.cosBeta).toBeCloseTo((1 + 0.64 - d * d) / 1.6, 14);
    expect(Math.cos(bend.interiorAfter)).toBeCloseTo(bend.cosBeta, 12);
    // After the bend |l02| = |l0x|; after the alignment the effector is on the target.
    expect(norm(bend.effectors[0])).toBeCloseTo(d, 12);
    expect(align.error).toBeLessThan(1e-12);
    expect(norm(align.axis)).toBeCloseTo(1, 12);
    expect(twist.error).toBeLessThan(1e-12);
    expect(twist.applied).toBe(true);
    expect(trace.status).toBe('converged');
    expect(trace.iterations).toBe(1);
    expect(JSON.stringify(JSON.parse(JSON.stringify(trace)))).toBe(JSON.stringify(trace));
  });

  it('stretches toward an unreachable target and reports the nearest point', () => {
    const sk = serialChain({ lengths: [1, 0.8], joint: 'ball' });
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0, 3, 4] }] });
    const s = twoJoint.init(problem, new Float64Array(sk.dofCount));
    solve(twoJoint, problem, s.theta, undefined, s);
    expect(s.status).toBe('unreachable');
    expect(s.nearest).toBeCloseToArray([0, 1.8 * 0.6, 1.8 * 0.8], 1e-12);
    expect(s.f).toBeCloseToArray(s.nearest!, 1e-12);
    expect(s.error).toBeCloseTo(5 - 1.8, 12);
  });

  it('folds toward a target inside the inner radius, and handles a target on the base', () => {
    const sk = serialChain({ lengths: [1, 0.6], joint: 'ball' });
    for (const target of [
      [0, 0.1, 0],
      [0, 0, 0],
    ] as V[]) {
      const s = twoJoint.init(
        createProblem({ skeleton: sk, effectors: [{ joint: 'end', target }] }),
        new Float64Array(sk.dofCount),
      );
      twoJoint.step(s);
      expect(s.status).toBe('unreachable');
      expect(norm(s.f)).toBeCloseTo(0.4, 12);
      expect(Array.from(s.theta).every(Number.isFinite)).toBe(true);
      expect(s.nearest!.every(Number.isFinite)).toBe(true);
    }
    const s = twoJoint.init(
      createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0, 0.1, 0] }] }),
      new Float64Array(sk.dofCount),
    );
    twoJoint.step(s);
    expect(s.nearest).toBeCloseToArray([0, 0.4, 0], 1e-12);
  });

  it('converges at the exact straight reach and on the folded boundary', () => {
    const sk = serialChain({ lengths: [1, 0.6], joint: 'ball' });
    for (const target of [
      [0, 1.6, 0],
      [0, 0, -1.6],
      [0.4, 0, 0],
    ] as V[]) {
      const res = solve(
        twoJoint,
        createProblem({ skeleton: sk, effectors: [{ joint: 'end', target }] }),
        [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
      );
      expect(res.status).toBe('converged');
      expect(res.error).toBeLessThan(1e-9);
    }
  });

  it('gives a status and no NaN with zero-length bones', () => {
    for (const lengths of [
      [0, 1],
      [1, 0],
      [0, 0],
    ]) {
      const sk = serialChain({ lengths, joint: 'ball' });
      const s = twoJoint.init(
        createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0.3, 0.4, 0] }] }),
        new Float64Array(sk.dofCount),
      );
      twoJoint.step(s);
      expect(Array.from(s.theta).every(Number.isFinite)).toBe(true);
      expect(Number.isFinite(s.error)).toBe(true);
      expect(['converged', 'unreachable']).toContain(s.status);
    }
    // One bone of length 0.5 pointing anywhere reaches any target at distance 0.5.
    const sk = serialChain({ lengths: [0.5, 0], joint: 'ball' });
    const res = solve(
      twoJoint,
      createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0.3, 0.4, 0] }] }),
      new Float64Array(sk.dofCount),
    );
    expect(res.status).toBe('converged');
  });

  it("does its best about the hinge axes for a target out of a planar arm's plane", () => {
    const arm = planarArm([1, 0.7]);
    const s = twoJoint.init(
      createProblem({ skeleton: arm, effectors: [{ joint: 'end', target: [0.8, 0.6, 0.5] }] }),
      [0.2, 0.3],
    );
    twoJoint.step(s);
    expect(s.status).toBe('unreachable');
    // The best the plane allows is the target's projection (|(0.8, 0.6)| = 1 is inside the band).
    expect(s.f).toBeCloseToArray([0.8, 0.6, 0], 1e-9);
    expect(s.error).toBeCloseTo(0.5, 9);
  });

  it('honours joint limits by clamping, and says the target was not reached', () => {
    const arm = planarArm([1, 1], { min: -0.1, max: 0.1 });
    const res = solve(
      twoJoint,
      createProblem({ skeleton: arm, effectors: [{ joint: 'end', target: [0, 1, 0] }] }),
      [0, 0],
    );
    expect(res.status).toBe('unreachable');
    for (const v of res.theta) expect(Math.abs(v)).toBeLessThanOrEqual(0.1);
  });

  it('refuses problems it cannot solve, saying why', () => {
    const sk = serialChain({ lengths: [1, 1, 1], joint: 'ball' });
    expect(() =>
      twoJoint.init(
        createProblem({ skeleton: sk, base: 'joint2', effectors: [{ joint: 'end', target: [1, 0, 0] }] }),
        new Float64Array(sk.dofCount),
      ),
    ).toThrow(/ancestor of "end"'s parent/);
    expect(() =>
      twoJoint.init(
        createProblem({
          skeleton: sk,
          effectors: [
            { joint: 'end', target: [1, 0, 0] },
            { joint: 'joint2', target: [1, 0, 0] },
          ],
        }),
        new Float64Array(sk.dofCount),
      ),
    ).toThrow(ProblemError);
    expect(() =>
      twoJoint.init(
        createProblem({ skeleton: sk, base: 'joint1', effectors: [{ joint: 'end', target: [1, 0, 0] }] }),
        [0, 0],
      ),
    ).toThrow(/θ₀ has 2 values/);
  });

  it('is deterministic: the same inputs give the same trace', () => {
    const sk = bvhArm('ZXY');
    const problem = createProblem({
      skeleton: sk,
      base: 'Shoulder',
      effectors: [{ joint: 'Wrist', target: [0.5, 1.2, 0.2] }],
    });
    const a = record(twoJoint, problem, new Float64Array(sk.dofCount), { pole: [0, -1, -1] });
    const b = record(twoJoint, problem, new Float64Array(sk.dofCount), { pole: [0, -1, -1] });
    expect(JSON.stringify(a)).toBe(JSON.stringify(b));
  });
});
