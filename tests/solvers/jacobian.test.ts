import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { createProblem, type Problem } from '../../src/solvers/problem';
import { createEvaluator, evaluate, evaluateFk } from '../../src/solvers/kinematics';
import { createGeometricJacobian, geometricJacobian } from '../../src/solvers/jacobian';
import { createFdJacobian, fdErrorCurve, fdJacobian } from '../../src/solvers/jacobian-fd';
import { adJacobian, createAdJacobian } from '../../src/solvers/jacobian-ad';
import {
  createFkState,
  createSkeleton,
  forwardKinematics,
  freeJoint,
  hingeJoint,
  quatFromEuler,
  quatRotateVec3,
} from '../../src/kinematics';
import { ballChain, planarArm, randomSkeleton, randomTheta, seededRandom } from './test-problems';

/** The three Jacobians of a problem at θ. */
function threeJacobians(problem: Problem, theta: Float64Array, h = 1e-6) {
  const size = problem.m * problem.n;
  const ev = createEvaluator(problem, theta);
  const f = new Float64Array(problem.m),
    r = new Float64Array(problem.m);
  evaluate(ev, theta, f, r);
  const Jg = geometricJacobian(createGeometricJacobian(problem), ev, theta, f, new Float64Array(size));
  const Jfd = fdJacobian(createFdJacobian(problem, theta, ev.pin), theta, new Float64Array(size), h, 'central');
  const Jad = adJacobian(createAdJacobian(problem, ev.pin), theta, new Float64Array(size));
  return { Jg, Jfd, Jad };
}

/** A random problem on a random tree: 1–3 effectors with points, a random base (pinned or not). */
function randomProblem(seed: number): { problem: Problem; theta: Float64Array } | null {
  const rand = seededRandom(seed);
  const skeleton = randomSkeleton(rand, { joints: 3 + Math.floor(rand() * 8) });
  const count = 1 + Math.floor(rand() * 3);
  const effJoints = new Set<number>();
  while (effJoints.size < Math.min(count, skeleton.jointCount - 1))
    effJoints.add(1 + Math.floor(rand() * (skeleton.jointCount - 1)));
  const candidates = [...Array(skeleton.jointCount).keys()].filter((j) => !effJoints.has(j));
  const base = rand() < 0.3 ? undefined : candidates[Math.floor(rand() * candidates.length)];
  const theta = randomTheta(rand, skeleton);
  const problem = createProblem({
    skeleton,
    base,
    includeTranslations: true,
    effectors: [...effJoints].map((joint) => ({
      joint,
      point: [rand() - 0.5, rand() - 0.5, rand() - 0.5] as [number, number, number],
      target: [0, 0, 0] as [number, number, number],
      weight: 0.5 + rand(),
    })),
  });
  return { problem, theta };
}

describe('geometricJacobian', () => {
  it('agrees with finite differences and dual-number autodiff to 1e-6 on random trees, poses, bases and effectors', () => {
    let pinned = 0;
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 2 ** 31 - 1 }), (seed) => {
        const made = randomProblem(seed);
        if (!made) return;
        const { problem, theta } = made;
        if (problem.pinnedBase) pinned++;
        const { Jg, Jfd, Jad } = threeJacobians(problem, theta);
        expect(Jg).toBeCloseToArray(Jad, 1e-9);
        expect(Jg).toBeCloseToArray(Jfd, 1e-6);
      }),
      { seed: 42, numRuns: 300 },
    );
    // The property must have exercised the pinned base (the −a × (x − p) columns) too.
    expect(pinned).toBeGreaterThan(50);
  });

  it("gives the lecture's ball-joint columns a_z = Q₀ e_z, a_x = Q₀ R_z e_x, a_y = Q₀ R_z R_x e_y (order ZXY)", () => {
    const chain = ballChain(2, 'ZXY');
    const theta = Float64Array.from([0.3, -0.4, 0.5, 0.7, 0.2, -0.6]);
    const problem = createProblem({ skeleton: chain, effectors: [{ joint: 'end', target: [0, 0, 0] }] });
    const ev = createEvaluator(problem, theta);
    const f = new Float64Array(3),
      r = new Float64Array(3);
    evaluate(ev, theta, f, r);
    const J = geometricJacobian(createGeometricJacobian(problem), ev, theta, f, new Float64Array(3 * 6));
    // Joint 1 sits at p₁ = Q₀ l₀ with Q₀ = R_Z(θ0) R_X(θ1) R_Y(θ2).
    const Q0 = quatFromEuler([0, 0, 0, 1], 0.3, -0.4, 0.5, 'ZXY');
    const p1 = quatRotateVec3([0, 0, 0], Q0, [1, 0, 0]);
    const d = [f[0] - p1[0], f[1] - p1[1], f[2] - p1[2]];
    const rot = (q: ArrayLike<number>, v: number[]) => quatRotateVec3([0, 0, 0], q, v) as number[];
    const axes = [
      // a_z = Q₀ e_z,  a_x = Q₀ R_z(θ₃) e_x,  a_y = Q₀ R_z(θ₃) R_x(θ₄) e_y
      rot(Q0, [0, 0, 1]),
      rot(Q0, rot(quatFromEuler([0, 0, 0, 1], 0.7, 0, 0, 'ZXY'), [1, 0, 0])),
      rot(Q0, rot(quatFromEuler([0, 0, 0, 1], 0.7, 0.2, 0, 'ZXY'), [0, 1, 0])),
    ];
    axes.forEach((a, i) => {
      const col = [J[3 + i], J[6 + 3 + i], J[12 + 3 + i]];
      // column = a × (x − p₁)
      expect(col).toBeCloseToArray(
        [a[1] * d[2] - a[2] * d[1], a[2] * d[0] - a[0] * d[2], a[0] * d[1] - a[1] * d[0]],
        1e-14,
      );
    });
  });

  it('moves the effector by −a × (x − p) for a DOF between a pinned base and the common ancestor', () => {
    // Root (free) with two legs: joint 1 (base, a hinge about z at (1, 0, 0)) and joint 2 (the effector branch).
    const problem = createProblem({
      skeleton: twoBranches(),
      base: 'foot',
      effectors: [{ joint: 'hand', target: [0, 0, 0] }],
    });
    expect(problem.pinnedBase).toBe(true);
    const theta = new Float64Array(problem.skeleton.dofCount);
    const { Jg, Jad } = threeJacobians(problem, theta);
    const c = Array.from(problem.dofs).indexOf(problem.skeleton.dofs.findIndex((d) => d.name === 'foot.Zrotation'));
    // hand at (−1, 1, 0) at rest, foot pivot at (1, 0, 0): a × (x − p) = e_z × (−2, 1, 0) = (−1, −2, 0)
    expect([Jg[c], Jg[problem.n + c], Jg[2 * problem.n + c]]).toBeCloseToArray([1, 2, 0], 1e-15);
    expect(Jg).toBeCloseToArray(Jad, 1e-12);
    expect(problem.dofSide[c]).toBe(-1);
  });
});

/** A free root with a foot branch (a hinge at (1, 0, 0)) and an arm branch ending in a hand at (−1, 1, 0). */
function twoBranches() {
  return createSkeleton([
    { name: 'hips', parent: null, offset: [0, 0, 0], dofs: freeJoint('ZXY') },
    { name: 'foot', parent: 'hips', offset: [1, 0, 0], dofs: hingeJoint('Z') },
    { name: 'arm', parent: 'hips', offset: [-1, 0, 0], dofs: hingeJoint('Z') },
    { name: 'hand', parent: 'arm', offset: [0, 1, 0] },
  ]);
}

describe('fdJacobian', () => {
  it('has truncation error O(h) forward and O(h²) central, then rounding error O(ε/h) for tiny h', () => {
    const chain = planarArm([1, 0.8, 0.6]);
    const problem = createProblem({ skeleton: chain, effectors: [{ joint: 'end', target: [0, 0, 0] }] });
    const theta = Float64Array.from([0.4, -0.9, 1.3]);
    const hs = [1e-1, 1e-2, 1e-3, 1e-4];
    const fwd = fdErrorCurve(problem, theta, hs, 'forward');
    const cen = fdErrorCurve(problem, theta, hs, 'central');
    for (let i = 1; i < hs.length; i++) {
      // forward: error ∝ h, so a 10× smaller h gives about a 10× smaller error
      expect(Math.log10(fwd[i - 1].error / fwd[i].error)).toBeCloseTo(1, 0);
      // central: ∝ h², 100× smaller
      expect(Math.log10(cen[i - 1].error / cen[i].error)).toBeCloseTo(2, 0);
    }
    const tiny = fdErrorCurve(problem, theta, [1e-13], 'central')[0];
    expect(tiny.error).toBeGreaterThan(cen[2].error);
  });
});

describe('adJacobian', () => {
  it('matches a hand-derived planar-arm Jacobian J = [−y_i…; x_i…] exactly', () => {
    const l = [1, 2];
    const th = [0.3, 0.5];
    const problem = createProblem({ skeleton: planarArm(l), effectors: [{ joint: 'end', target: [0, 0, 0] }] });
    const J = adJacobian(createAdJacobian(problem, null), Float64Array.from(th), new Float64Array(6));
    const s0 = Math.sin(th[0]),
      c0 = Math.cos(th[0]),
      s01 = Math.sin(th[0] + th[1]),
      c01 = Math.cos(th[0] + th[1]);
    expect(J).toBeCloseToArray([-l[0] * s0 - l[1] * s01, -l[1] * s01, l[0] * c0 + l[1] * c01, l[1] * c01, 0, 0], 1e-15);
  });
});

describe('evaluateFk', () => {
  it('gives the same Q and p as forwardKinematics when the base is not pinned (random trees)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 2 ** 31 - 1 }), (seed) => {
        const rand = seededRandom(seed);
        const skeleton = randomSkeleton(rand, { joints: 2 + Math.floor(rand() * 10) });
        const theta = randomTheta(rand, skeleton);
        const problem = createProblem({
          skeleton,
          effectors: [{ joint: skeleton.jointCount - 1, target: [0, 0, 0] }],
          base: 0,
        });
        const ev = createEvaluator(problem, theta);
        evaluateFk(ev, theta);
        const ref = forwardKinematics(skeleton, theta, createFkState(skeleton));
        expect(ev.fk.p).toBeCloseToArray(ref.p, 1e-12);
        for (let i = 0; i < skeleton.jointCount; i++)
          expect(ev.fk.Q.subarray(4 * i, 4 * i + 4)).toBeSameRotation(ref.Q.subarray(4 * i, 4 * i + 4), 1e-12);
      }),
      { seed: 42, numRuns: 200 },
    );
  });
});
