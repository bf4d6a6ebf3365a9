import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  ballJoint,
  createFkState,
  createSkeleton,
  forwardKinematics,
  pointToWorld,
  type Skeleton,
} from '../../src/kinematics';
import { poseAtFrame } from '../../src/bvh';
import { createProblem, type Problem } from '../../src/solvers/problem';
import { record, solve } from '../../src/solvers/run';
import { ccd, type CcdOrder } from '../../src/solvers/ccd';
import { bvhClip } from './bvh-file';
import { randomSkeleton, randomTheta, seededRandom } from './test-problems';
import { ProblemError } from '../../src/solvers/problem';

type V = [number, number, number];

/** The world position of joint j at θ, by ordinary FK (the root's DOFs as θ has them). */
function jointAt(skeleton: Skeleton, theta: ArrayLike<number>, j: number): V {
  const fk = forwardKinematics(skeleton, theta, createFkState(skeleton));
  return [fk.p[3 * j], fk.p[3 * j + 1], fk.p[3 * j + 2]];
}

function effectorAt(problem: Problem, theta: ArrayLike<number>, e = 0): V {
  const fk = forwardKinematics(problem.skeleton, theta, createFkState(problem.skeleton));
  const out = new Float64Array(3);
  pointToWorld(fk, problem.effectors[e].joint, problem.effectors[e].point, out);
  return [out[0], out[1], out[2]];
}

/** v rotated by angle about the unit axis a (Rodrigues). */
function rotate(v: V, a: V, angle: number): V {
  const c = Math.cos(angle),
    s = Math.sin(angle),
    d = (v[0] * a[0] + v[1] * a[1] + v[2] * a[2]) * (1 - c);
  const x: V = [a[1] * v[2] - a[2] * v[1], a[2] * v[0] - a[0] * v[2], a[0] * v[1] - a[1] * v[0]];
  return [v[0] * c + x[0] * s + a[0] * d, v[1] * c + x[1] * s + a[1] * d, v[2] * c + x[2] * s + a[2] * d];
}

const ORDERS: CcdOrder[] = ['leaf-to-root', 'root-to-leaf'];
const BALLS = ['axis-angle', 'per-dof'] as const;

describe('ccd', () => {
  const clip = bvhClip('games105_walk60.bvh');
  const { skeleton } = clip;
  const theta0 = poseAtFrame(clip, 0);
  const index = (name: string) => skeleton.joints.findIndex((j) => j.name === name);
  /** Where effector joint `name` is at θ₀. */
  const startOf = (base: number, name: string) =>
    effectorAt(createProblem({ skeleton, base, effectors: [{ joint: name, target: [0, 0, 0] }] }), theta0);

  describe.each(ORDERS)('through the root (%s)', (order) => {
    it.each(BALLS)('keeps a planted toe fixed in the world while the other foot reaches its target (%s)', (ball) => {
      const base = index('lToeJoint_end');
      const start = startOf(base, 'rToeJoint_end');
      const target: V = [start[0] + 0.1, start[1] + 0.15, start[2] - 0.1];
      const problem = createProblem({ skeleton, base, effectors: [{ joint: 'rToeJoint_end', target }] });
      expect(problem.pinnedBase).toBe(true);
      const res = solve(ccd, problem, theta0, { order, ball, maxIterations: 500, tolerance: 1e-7 });
      expect(res.status).toBe('converged');
      // The base, by FK of θ alone (the root followed), is where it started.
      expect(jointAt(skeleton, res.theta, base)).toBeCloseToArray(jointAt(skeleton, theta0, base), 1e-9);
      // FK of θ puts the effector where the solver says.
      const at = effectorAt(problem, res.theta);
      expect(Math.hypot(at[0] - target[0], at[1] - target[1], at[2] - target[2])).toBeCloseTo(res.error, 9);
    });

    it('keeps the base fixed when a hand reaches from a planted foot', () => {
      const base = index('lToeJoint_end');
      const start = startOf(base, 'rWrist');
      const target: V = [start[0] - 0.2, start[1] + 0.3, start[2] + 0.2];
      const problem = createProblem({ skeleton, base, effectors: [{ joint: 'rWrist', target }] });
      const res = solve(ccd, problem, theta0, { order, maxIterations: 500, tolerance: 1e-7 });
      expect(res.status).toBe('converged');
      expect(jointAt(skeleton, res.theta, base)).toBeCloseToArray(jointAt(skeleton, theta0, base), 1e-9);
      expect(effectorAt(problem, res.theta)).toBeCloseToArray(target, 1e-6);
    });

    it('records events that carry e, t, the axis and the angle, turning e about the axis by the angle', () => {
      const base = index('lToeJoint_end');
      const start = startOf(base, 'rWrist');
      const target: V = [start[0] - 0.2, start[1] + 0.3, start[2] + 0.2];
      const problem = createProblem({ skeleton, base, effectors: [{ joint: 'rWrist', target }] });
      const trace = record(ccd, problem, theta0, { order, maxIterations: 3 });
      const joints = trace.events.filter((e) => e.type === 'ccd-joint');
      expect(joints.length).toBeGreaterThan(0);
      const names = new Set(joints.map((e) => e.joint));
      // The way up from the toe and the way down to the hand are both visited.
      expect(names.has('lKnee')).toBe(true);
      expect(names.has('rElbow')).toBe(true);
      for (const e of joints) {
        const ev = e.effectorVector as V,
          tv = e.targetVector as V,
          axis = e.axis as V,
          angle = e.angle as number;
        for (const v of [...ev, ...tv, ...axis, angle]) expect(Number.isFinite(v)).toBe(true);
        if (e.mode !== 'axis-angle' || e.clamped || angle === 0) continue;
        // An unclamped whole-joint turn points e at t.
        const turned = rotate(ev, axis, angle);
        const n = Math.hypot(...turned),
          m = Math.hypot(...tv);
        expect(turned.map((x) => x / n)).toBeCloseToArray(
          tv.map((x) => x / m),
          1e-9,
        );
      }
      // Every event's θ shows the base where it started, and the error FK gives for it.
      const pinned = jointAt(skeleton, theta0, base);
      for (const e of trace.events) {
        expect(jointAt(skeleton, e.theta, base)).toBeCloseToArray(pinned, 1e-9);
        const at = effectorAt(problem, e.theta);
        const t = problem.effectors[0].target;
        expect(Math.hypot(at[0] - t[0], at[1] - t[1], at[2] - t[2])).toBeCloseTo(e.error, 9);
      }
    });
  });

  it('never raises the error at a joint step through the root', () => {
    const base = index('rToeJoint_end');
    const problem = createProblem({ skeleton, base, effectors: [{ joint: 'lWrist', target: [0.5, 0.8, 0.9] }] });
    for (const order of ORDERS) {
      const trace = record(ccd, problem, theta0, { order, maxIterations: 20 });
      for (const e of trace.events.filter((x) => x.type === 'ccd-joint')) {
        expect(e.errorAfter as number).toBeLessThanOrEqual((e.errorBefore as number) + 1e-12);
      }
    }
  });

  it('holds a pinned base with several effectors, the base fixed', () => {
    const freeTranslations = (['X', 'Y', 'Z'] as const).map((axis) => ({ kind: 'translation' as const, axis }));
    const sk = createSkeleton([
      { name: 'hips', parent: null, offset: [0, 0, 0], dofs: [...freeTranslations, ...ballJoint()] },
      { name: 'leg', parent: 0, offset: [0, -1, 0], dofs: ballJoint() },
      { name: 'foot', parent: 1, offset: [0, -1, 0] },
      { name: 'arm', parent: 0, offset: [0, 1, 0], dofs: ballJoint() },
      { name: 'fore', parent: 3, offset: [1, 0, 0], dofs: ballJoint() },
      { name: 'hand', parent: 4, offset: [1, 0, 0] },
      { name: 'other', parent: 0, offset: [0, 1, 0], dofs: ballJoint() },
      { name: 'otherHand', parent: 6, offset: [-1, 0, 0] },
    ]);
    const targets: V[] = [
      [1.2, 0.8, 0.5],
      [-0.6, 0.9, 0.3],
    ];
    const effectors = [
      { joint: 'hand', target: targets[0] },
      { joint: 'otherHand', target: targets[1] },
    ];
    const problem = createProblem({ skeleton: sk, base: 'foot', effectors });
    const theta = new Float64Array(sk.dofCount);
    const res = solve(ccd, problem, theta, { maxIterations: 2000, tolerance: 1e-8 });
    expect(jointAt(sk, res.theta, 2)).toBeCloseToArray(jointAt(sk, theta, 2), 1e-9);
    const f0 = effectorAt(problem, res.theta, 0),
      f1 = effectorAt(problem, res.theta, 1);
    const d = [0, 1, 2].flatMap((i) => [f0[i] - targets[0][i], f1[i] - targets[1][i]]);
    const error = Math.hypot(...d);
    expect(error).toBeCloseTo(res.error, 9);
    expect(res.status).toBe('converged');
  });

  it('keeps a pinned base fixed and never raises the error, on random trees of hinges and balls (seeded)', () => {
    let tried = 0;
    for (let seed = 1; seed <= 60; seed++) {
      const rand = seededRandom(seed);
      const sk = randomSkeleton(rand, { joints: 10 });
      const base = 1 + Math.floor(rand() * 9),
        effector = 1 + Math.floor(rand() * 9);
      const theta0 = randomTheta(rand, sk, 1);
      let problem: Problem;
      try {
        problem = createProblem({ skeleton: sk, base, effectors: [{ joint: effector, target: [0, 0, 0] }] });
        if (!problem.pinnedBase) continue;
        problem.effectors[0].target = effectorAt(problem, theta0).map((v) => v + 0.3 * (rand() - 0.5)) as V;
        ccd.init(problem, theta0);
      } catch (err) {
        if (err instanceof ProblemError) continue; // the base is the effector, or a stretch after a rotation
        throw err;
      }
      tried++;
      const order = ORDERS[seed % 2],
        ball = BALLS[(seed >> 1) % 2];
      const trace = record(ccd, problem, theta0, { order, ball, maxIterations: 6 });
      const pinned = jointAt(sk, theta0, base);
      for (const e of trace.events) {
        expect(jointAt(sk, e.theta, base), `seed ${seed}`).toBeCloseToArray(pinned, 1e-9);
        if (e.type !== 'ccd-joint') continue;
        expect(e.errorAfter as number).toBeLessThanOrEqual((e.errorBefore as number) + 1e-12);
      }
      const at = effectorAt(problem, trace.events.at(-1)!.theta),
        t = problem.effectors[0].target;
      expect(Math.hypot(at[0] - t[0], at[1] - t[1], at[2] - t[2])).toBeCloseTo(trace.events.at(-1)!.error, 9);
    }
    expect(tried).toBeGreaterThanOrEqual(10);
  });
});
