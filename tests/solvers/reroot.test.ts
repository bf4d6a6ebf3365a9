import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Bone, Euler, Quaternion, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import '../test-utils';
import { createProblem, ProblemError, type Problem } from '../../src/solvers/problem';
import { commitRoot, createEvaluator, evaluate, evaluateFk } from '../../src/solvers/kinematics';
import { lm } from '../../src/solvers/lm';
import { gn } from '../../src/solvers/gn';
import { solve } from '../../src/solvers/run';
import { poseAtFrame, readBvh } from '../../src/bvh';
import {
  createFkState,
  forwardKinematics,
  freeJoint,
  createSkeleton,
  EULER_ORDERS,
  type Skeleton,
} from '../../src/kinematics';
import { ballChain, randomSkeleton, randomTheta, seededRandom } from './test-problems';

const DATA = new URL('../fixtures/bvh/', import.meta.url);

/** three.js's scene graph as an independent FK: bones from BVHLoader, local transforms from θ. */
function threeWorld(
  text: string,
  skeleton: Skeleton,
  theta: ArrayLike<number>,
): { positions: Vector3[]; quaternions: Quaternion[] } {
  const bones: Bone[] = new BVHLoader().parse(text).skeleton.bones;
  expect(bones.length).toBe(skeleton.jointCount);
  bones.forEach((bone, i) => {
    const j = skeleton.joints[i];
    const angles = [0, 0, 0];
    let order = '';
    const t = [...j.offset];
    for (const d of j.dofs) {
      if (d.kind === 'translation') t[d.principal] += theta[d.index];
      else {
        angles[d.principal] = theta[d.index];
        order += 'XYZ'[d.principal];
      }
    }
    bone.position.set(t[0], t[1], t[2]);
    // three's Euler takes the angle about x, y, z and an order string read as we read it (XYZ: R_X R_Y R_Z).
    if (order.length === 3) bone.quaternion.setFromEuler(new Euler(angles[0], angles[1], angles[2], order as 'XYZ'));
    else bone.quaternion.identity();
  });
  bones[0].updateMatrixWorld(true);
  return {
    positions: bones.map((b) => b.getWorldPosition(new Vector3())),
    quaternions: bones.map((b) => b.getWorldQuaternion(new Quaternion())),
  };
}

describe('pinned base (reroot)', () => {
  for (const [file, frame, base, effector, offset] of [
    ['games105_walk60.bvh', 0, 'lToeJoint', 'lWrist', [0.15, -0.35, 0.2]],
    ['games105_walk60.bvh', 40, 'rAnkle', 'lWrist', [-0.2, -0.3, 0.25]],
    ['games105_idle.bvh', 10, 'lAnkle', 'rWrist', [0.1, -0.5, -0.1]],
  ] as const) {
    it(`keeps ${base} fixed within 1e-9 while ${effector} reaches, on ${file} frame ${frame}, checked with three.js's scene graph`, () => {
      const text = readFileSync(new URL(file, DATA), 'utf8');
      const clip = readBvh(text);
      const { skeleton } = clip;
      const theta0 = poseAtFrame(clip, frame);
      const fk0 = forwardKinematics(skeleton, theta0, createFkState(skeleton));
      const e = skeleton.joints.findIndex((j) => j.name === effector);
      const b = skeleton.joints.findIndex((j) => j.name === base);
      const target: [number, number, number] = [
        fk0.p[3 * e] + offset[0],
        fk0.p[3 * e + 1] + offset[1],
        fk0.p[3 * e + 2] + offset[2],
      ];
      const problem = createProblem({ skeleton, base, effectors: [{ joint: effector, target }] });
      expect(problem.pinnedBase).toBe(true);
      // The base side turns the other way.
      expect(Array.from(problem.dofSide)).toContain(-1);
      const res = solve(lm, problem, theta0, { tolerance: 1e-9, maxIterations: 200 });
      expect(res.status).toBe('converged');
      // The root moved (it follows), other joints off the path did not.
      const rootDofs = skeleton.joints[0].dofs.map((d) => d.index);
      expect(Math.max(...rootDofs.map((k) => Math.abs(res.theta[k] - theta0[k])))).toBeGreaterThan(1e-3);
      const moving = new Set(problem.dofs);
      skeleton.dofs.forEach((d) => {
        if (!moving.has(d.index) && !rootDofs.includes(d.index)) expect(res.theta[d.index]).toBe(theta0[d.index]);
      });

      // Our plain FK of θ alone (no pin machinery): the base is where it was, the effector on target.
      const fk = forwardKinematics(skeleton, res.theta, createFkState(skeleton));
      expect(fk.p.subarray(3 * b, 3 * b + 3)).toBeCloseToArray(fk0.p.subarray(3 * b, 3 * b + 3), 1e-9);
      expect(fk.Q.subarray(4 * b, 4 * b + 4)).toBeSameRotation(fk0.Q.subarray(4 * b, 4 * b + 4), 1e-9);
      expect(fk.p.subarray(3 * e, 3 * e + 3)).toBeCloseToArray(target, 1e-9);

      // three.js's scene graph, fed the solved θ: the same.
      const before = threeWorld(text, skeleton, theta0);
      const after = threeWorld(text, skeleton, res.theta);
      expect(after.positions[b].toArray()).toBeCloseToArray(before.positions[b].toArray(), 1e-9);
      expect(after.quaternions[b].toArray()).toBeSameRotation(before.quaternions[b].toArray(), 1e-9);
      expect(after.positions[e].toArray()).toBeCloseToArray(target, 1e-9);
      for (let i = 0; i < skeleton.jointCount; i++)
        expect(after.positions[i].toArray()).toBeCloseToArray(Array.from(fk.p.subarray(3 * i, 3 * i + 3)), 1e-12);
    });
  }

  it('writes the root so that plain FK of θ reproduces the pinned FK, for every Euler order of the root (property)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 1e9 }), fc.constantFrom(...EULER_ORDERS), (seed, order) => {
        const rand = seededRandom(seed);
        const base = randomSkeleton(rand, { joints: 6 });
        // Re-root the random tree on a free root in the given order.
        const skeleton = createSkeleton(
          base.joints.map((j, i) => ({
            name: j.name,
            parent: j.parent,
            offset: j.offset,
            dofs:
              i === 0 ? freeJoint(order) : j.dofs.map((d) => ({ kind: d.kind, axis: d.axis, min: d.min, max: d.max })),
          })),
        );
        const problem = pinnedProblem(skeleton, rand);
        if (!problem) return;
        const theta0 = randomTheta(rand, skeleton);
        const ev = createEvaluator(problem, theta0);
        const theta = Float64Array.from(theta0);
        for (const k of problem.dofs) theta[k] += 0.5 * (rand() - 0.5);
        const f = new Float64Array(problem.m),
          r = new Float64Array(problem.m);
        evaluate(ev, theta, f, r);
        const pinnedP = Float64Array.from(ev.fk.p),
          pinnedQ = Float64Array.from(ev.fk.Q);
        commitRoot(ev, theta);
        const plain = forwardKinematics(skeleton, theta, createFkState(skeleton));
        expect(plain.p).toBeCloseToArray(pinnedP, 1e-9);
        for (let i = 0; i < skeleton.jointCount; i++)
          expect(plain.Q.subarray(4 * i, 4 * i + 4)).toBeSameRotation(pinnedQ.subarray(4 * i, 4 * i + 4), 1e-9);
        // The base is at its start transform.
        const start = forwardKinematics(skeleton, theta0, createFkState(skeleton));
        const b = problem.base;
        expect(plain.p.subarray(3 * b, 3 * b + 3)).toBeCloseToArray(start.p.subarray(3 * b, 3 * b + 3), 1e-9);
        // The written root angles are the ones nearest the old ones (continuity): within π of each.
        for (const d of skeleton.joints[0].dofs)
          if (d.kind === 'rotation')
            expect(Math.abs(theta[d.index] - theta0[d.index])).toBeLessThanOrEqual(Math.PI + 1e-9);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('solves a planted-foot reach with GN too, base fixed', () => {
    const text = readFileSync(new URL('games105_walk60.bvh', DATA), 'utf8');
    const clip = readBvh(text);
    const theta0 = poseAtFrame(clip, 5);
    const fk0 = forwardKinematics(clip.skeleton, theta0, createFkState(clip.skeleton));
    const e = clip.skeleton.joints.findIndex((j) => j.name === 'rWrist');
    const target: [number, number, number] = [fk0.p[3 * e] + 0.1, fk0.p[3 * e + 1] - 0.2, fk0.p[3 * e + 2]];
    const problem = createProblem({
      skeleton: clip.skeleton,
      base: 'lToeJoint',
      effectors: [{ joint: 'rWrist', target }],
    });
    const res = solve(gn, problem, theta0, { tolerance: 1e-9 });
    expect(res.status).toBe('converged');
    const ev = createEvaluator(problem, theta0);
    evaluateFk(ev, res.theta);
    const b = problem.base;
    expect(ev.fk.p.subarray(3 * b, 3 * b + 3)).toBeCloseToArray(fk0.p.subarray(3 * b, 3 * b + 3), 1e-9);
  });

  it('refuses a pinned base whose root is not a free joint, saying why', () => {
    // A ball chain's root has only rotations.
    const chain = ballChain(4);
    const tree = createSkeleton([
      ...chain.joints.map((j) => ({
        name: j.name,
        parent: j.parent,
        offset: j.offset,
        dofs: j.dofs.map((d) => ({ kind: d.kind, axis: d.axis })),
      })),
      { name: 'side', parent: 'joint0', offset: [0, 1, 0], dofs: [{ kind: 'rotation', axis: 'Z' }] },
    ]);
    expect(() =>
      createProblem({ skeleton: tree, base: 'side', effectors: [{ joint: 'end', target: [1, 1, 1] }] }),
    ).toThrow(ProblemError);
    expect(() =>
      createProblem({ skeleton: tree, base: 'side', effectors: [{ joint: 'end', target: [1, 1, 1] }] }),
    ).toThrow(/root "joint0" must follow.*free root/);
  });
});

/** A problem on a random tree whose base is not an ancestor of its effector, or null. */
function pinnedProblem(skeleton: Skeleton, rand: () => number): Problem | null {
  for (let tries = 0; tries < 20; tries++) {
    const e = 1 + Math.floor(rand() * (skeleton.jointCount - 1));
    const b = 1 + Math.floor(rand() * (skeleton.jointCount - 1));
    if (e === b) continue;
    let anc = false;
    for (let j = e; j >= 0; j = skeleton.parents[j]) if (j === b) anc = true;
    if (anc) continue;
    return createProblem({
      skeleton,
      base: b,
      includeTranslations: true,
      effectors: [{ joint: e, target: [0, 0, 0] }],
    });
  }
  return null;
}
