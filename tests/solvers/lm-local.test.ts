import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { createProblem } from '../../src/solvers/problem';
import { lm, type LmOptions, type LmState } from '../../src/solvers/lm';
import { record, solve } from '../../src/solvers/run';
import {
  ballJoint,
  createFkState,
  createSkeleton,
  EULER_ORDERS,
  forwardKinematics,
  freeJoint,
  hingeJoint,
  planarArm,
  quatFromAxisAngle,
  quatFromEuler,
  quatFromRotationVector,
  quatMultiply,
  restPose,
  type EulerOrder,
} from '../../src/kinematics';
import { createGeometricJacobian } from '../../src/solvers/jacobian';
import { createEvaluator } from '../../src/solvers/kinematics';
import { evaluateLocal, evaluateLocalFk } from '../../src/solvers/local-rotations-fk';
import { localJacobianGram } from '../../src/solvers/local-rotations-jacobian';
import { LocalRotations, writeEuler } from '../../src/solvers/local-rotations';
import { poseAtFrame, readBvh } from '../../src/bvh';
import { ballChain, chainProblem, randomPointInBall, seededRandom, targetsInReach } from './test-problems';

const LOCAL: LmOptions = { rotations: 'local' };

/** ‖f_end − x‖ by plain FK (fk.ts) of θ, an FK this solver mode does not use. */
function fkDistance(problem: ReturnType<typeof chainProblem>, theta: ArrayLike<number>, x: ArrayLike<number>): number {
  const fk = createFkState(problem.skeleton);
  forwardKinematics(problem.skeleton, theta, fk);
  const e = problem.effectors[0].joint;
  return Math.hypot(fk.p[3 * e] - x[0], fk.p[3 * e + 1] - x[1], fk.p[3 * e + 2] - x[2]);
}

/** A random unit quaternion (uniform on S³). */
function randomQuat(rand: () => number): number[] {
  const u1 = rand(),
    u2 = 2 * Math.PI * rand(),
    u3 = 2 * Math.PI * rand();
  const a = Math.sqrt(1 - u1),
    b = Math.sqrt(u1);
  return [a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3), b * Math.cos(u3)];
}

describe('lm', () => {
  for (const [bones, options] of [5, 10, 20].flatMap(
    (b) =>
      [
        [b, LOCAL],
        [b, { ...LOCAL, form: 'trust-region' }],
      ] as const,
  )) {
    it(`converges 100 % to 1e-6 from rest on 200 targets inside 0.7 of the reach with ${JSON.stringify(options)} (${bones} unit bones, 3-DOF balls), FK of θ within 1e-9 of f`, () => {
      const problem = chainProblem(bones, [0, 0, 0]);
      const theta0 = restPose(problem.skeleton);
      const state = lm.init(problem, theta0, options);
      let worst = 0,
        worstF = 0,
        iterations = 0;
      for (const t of targetsInReach(1000 + bones, 200, bones, 0.7)) {
        problem.effectors[0].target = [t[0], t[1], t[2]];
        lm.reset(state, theta0);
        const res = solve(lm, problem, theta0, options, state);
        expect(res.status, `target ${t}`).toBe('converged');
        worst = Math.max(worst, fkDistance(problem, res.theta, t));
        worstF = Math.max(worstF, fkDistance(problem, res.theta, state.f));
        iterations += res.iterations;
      }
      expect(worst).toBeLessThanOrEqual(1e-6);
      expect(worstF).toBeLessThanOrEqual(1e-9);
      expect(iterations / 200).toBeLessThan(30);
    });
  }

  it("converges with 'local' on a chain of hinges and balls in mixed orders (hinges stay additive)", () => {
    const specs = [];
    for (let i = 0; i < 8; i++) {
      const dofs = i % 3 === 1 ? hingeJoint('Y') : ballJoint(EULER_ORDERS[i % 6]);
      specs.push({
        name: `j${i}`,
        parent: i === 0 ? null : `j${i - 1}`,
        offset: [i === 0 ? 0 : 1, 0, 0] as [number, number, number],
        dofs,
      });
    }
    specs.push({ name: 'end', parent: 'j7', offset: [1, 0, 0] as [number, number, number], dofs: [] });
    const skeleton = createSkeleton(specs);
    const problem = createProblem({ skeleton, effectors: [{ joint: 'end', target: [0, 0, 0] }] });
    const theta0 = restPose(skeleton);
    const state = lm.init(problem, theta0, LOCAL) as LmState;
    expect(state.local!.count).toBe(5);
    for (const t of targetsInReach(9, 50, 8, 0.7)) {
      problem.effectors[0].target = [t[0], t[1], t[2]];
      lm.reset(state, theta0);
      const res = solve(lm, problem, theta0, LOCAL, state);
      expect(res.status, `target ${t}`).toBe('converged');
      expect(fkDistance(problem, res.theta, t)).toBeLessThanOrEqual(1e-6);
    }
  });

  it("solves a real BVH arm with 'local' (the root's ball follows its translations) and plain FK of θ agrees", () => {
    const clip = readBvh(readFileSync(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url), 'utf8'));
    const theta0 = poseAtFrame(clip, 40);
    const problem = createProblem({ skeleton: clip.skeleton, effectors: [{ joint: 'lWrist', target: [0, 0, 0] }] });
    const fk = createFkState(clip.skeleton);
    forwardKinematics(clip.skeleton, theta0, fk);
    const w = problem.effectors[0].joint;
    const target: [number, number, number] = [fk.p[3 * w] + 0.2, fk.p[3 * w + 1] + 0.3, fk.p[3 * w + 2] - 0.1];
    problem.effectors[0].target = target;
    const state = lm.init(problem, theta0, LOCAL) as LmState;
    expect(state.local!.slot[clip.skeleton.roots[0]]).toBeGreaterThanOrEqual(0);
    const res = solve(lm, problem, theta0, LOCAL, state);
    expect(res.status).toBe('converged');
    expect(fkDistance(problem, res.theta, target)).toBeLessThanOrEqual(1e-6);
    expect(fkDistance(problem, res.theta, state.f)).toBeLessThanOrEqual(1e-9);
    // Translations and joints off the path are untouched.
    for (let k = 0; k < theta0.length; k++) if (!problem.dofs.includes(k)) expect(res.theta[k]).toBe(theta0[k]);
  });

  it("never raises the error with an accepted step in 'local' mode (property)", () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 8 }),
        fc.integer({ min: 1, max: 1e9 }),
        fc.constantFrom<EulerOrder>(...EULER_ORDERS),
        (bones, seed, order) => {
          const rand = seededRandom(seed);
          // Reachable or not: radius up to 1.3 × reach.
          const t = randomPointInBall(rand, 1.3 * bones);
          const trace = record(lm, chainProblem(bones, t, order), restPose(ballChain(bones, order)), {
            ...LOCAL,
            maxIterations: 40,
          });
          let error = trace.events[0].error;
          for (const e of trace.events.slice(1)) {
            if (e.type !== 'lm-trial') continue;
            expect(e.rotations).toBe('local');
            if (e.accepted) {
              expect(e.error).toBeLessThanOrEqual(error);
              expect(e.rho as number).toBeGreaterThan(0);
            } else expect(e.error).toBe(error);
            error = e.error;
          }
          // Every event's θ (written from the quaternions) reproduces its effector position.
          const p = chainProblem(bones, t, order);
          for (const e of trace.events) expect(fkDistance(p, e.theta, e.effectors[0])).toBeLessThanOrEqual(1e-9);
        },
      ),
      { seed: 42, numRuns: 100 },
    );
  });

  it("is deterministic in 'local' mode: the same inputs give the same trace, bit for bit", () => {
    const run = () =>
      JSON.stringify(record(lm, chainProblem(6, [2, -1, 3], 'YXZ'), restPose(ballChain(6, 'YXZ')), LOCAL));
    expect(run()).toBe(run());
  });

  it('gives solve() the same result from a fresh state and after resets to the same θ₀ (start cache), and uses the cache', () => {
    const problem = chainProblem(10, [0, 0, 0]);
    const theta0 = restPose(problem.skeleton);
    const state = lm.init(problem, theta0, LOCAL) as LmState;
    const generation = state.startGeneration;
    for (const t of targetsInReach(5, 10, 10, 0.7)) {
      problem.effectors[0].target = [t[0], t[1], t[2]];
      lm.reset(state, theta0);
      const a = solve(lm, problem, theta0, LOCAL, state);
      const b = solve(lm, problem, theta0, LOCAL);
      expect(Array.from(a.theta)).toEqual(Array.from(b.theta));
      expect(a.iterations).toBe(b.iterations);
    }
    expect(state.startGeneration).toBe(generation);
    expect(state.local!.generation).toBe(generation);
  });

  it("records events that say rotations: 'local' with dTheta = ω, and the record's end pose matches solve()'s rotation", () => {
    const problem = chainProblem(4, [1.5, 2, 0.5]);
    const theta0 = restPose(problem.skeleton);
    const trace = record(lm, problem, theta0, LOCAL);
    expect(trace.options.rotations).toBe('local');
    const trials = trace.events.filter((e) => e.type === 'lm-trial');
    expect(trials.length).toBeGreaterThan(2);
    // The first trial from rest: ω = Δθ = −Jᵀ(JJᵀ + λI)⁻¹ r, and the trial pose rotates joint j by exp([ω_j]).
    const first = trials[0];
    const w = first.dTheta as number[];
    const q = new Float64Array(4),
      qw = new Float64Array(4);
    // ZXY ball: columns (Z, X, Y) carry ω_z, ω_x, ω_y; exp([ω]) as a quaternion.
    quatFromRotationVector(qw, [w[1], w[2], w[0]]);
    const th = (first.trial as { theta: number[] }).theta;
    quatFromEuler(q, th[0], th[1], th[2], 'ZXY');
    expect(q).toBeSameRotation(qw, 1e-12);
    const res = solve(lm, problem, theta0, LOCAL);
    const end = trace.events.at(-1)!;
    expect(fkDistance(problem, res.theta, end.effectors[0])).toBeLessThanOrEqual(1e-12);
    expect(trace.status).toBe('converged');
  });

  it("says unreachable for a target beyond the reach with 'local', the chain stretched toward it, and never gives NaN on degenerate targets", () => {
    const far = chainProblem(5, [20, 5, -3]);
    const res = solve(lm, far, restPose(far.skeleton), LOCAL);
    expect(res.status).toBe('unreachable');
    // Stretched: the effector lies on the segment towards the target, at the reach 5.
    const fk = createFkState(far.skeleton);
    forwardKinematics(far.skeleton, res.theta, fk);
    const tip = fk.p.subarray(15, 18),
      len = Math.hypot(20, 5, -3);
    expect(tip).toBeCloseToArray([(5 * 20) / len, (5 * 5) / len, (5 * -3) / len], 1e-3);
    for (const target of [
      [0, 0, 0],
      [1, 0, 0],
      [5, 0, 0],
    ] as [number, number, number][]) {
      const p = chainProblem(5, target);
      const r = solve(lm, p, restPose(p.skeleton), LOCAL);
      expect(['converged', 'stalled', 'unreachable']).toContain(r.status);
      expect(Array.from(r.theta).every(Number.isFinite)).toBe(true);
      expect(Number.isFinite(r.error)).toBe(true);
    }
  });

  it("throws a RangeError naming the fast-path condition that 'local' misses", () => {
    const p = chainProblem(4, [1, 1, 1]);
    const th = restPose(p.skeleton);
    expect(() => lm.init(p, th, { ...LOCAL, scaling: 'marquardt' })).toThrow(
      /rotations 'local'.*scaling is 'marquardt'/,
    );
    expect(() => lm.init(p, th, { ...LOCAL, form: 'trust-region' })).not.toThrow();
    expect(() => lm.init(p, th, { ...LOCAL, jacobian: 'fd' })).toThrow(/jacobian is 'fd'/);
    expect(() => lm.init(p, th, { rotations: 'quaternion' as 'local' })).toThrow(RangeError);
    const two = createProblem({
      skeleton: ballChain(4),
      effectors: [
        { joint: 'end', target: [1, 1, 1] },
        { joint: 2, target: [0, 1, 0] },
      ],
    });
    expect(() => lm.init(two, th, LOCAL)).toThrow(/2 effectors/);
    const limited = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: ballJoint('ZXY', [{ min: -1, max: 1 }]) },
      { name: 'b', parent: 'a', offset: [1, 0, 0], dofs: ballJoint('ZXY') },
      { name: 'end', parent: 'b', offset: [1, 0, 0], dofs: [] },
    ]);
    const pl = createProblem({ skeleton: limited, effectors: [{ joint: 'end', target: [1, 1, 0] }] });
    expect(() => lm.init(pl, restPose(limited), LOCAL)).toThrow(/a\.Zrotation has a finite limit/);
    // The same skeleton with limits off is on the fast path.
    expect(() =>
      lm.init(
        createProblem({ skeleton: limited, limits: false, effectors: [{ joint: 'end', target: [1, 1, 0] }] }),
        restPose(limited),
        LOCAL,
      ),
    ).not.toThrow();
    const tree = createSkeleton([
      { name: 'root', parent: null, offset: [0, 0, 0], dofs: freeJoint('ZXY') },
      { name: 'foot', parent: 'root', offset: [0, -1, 0], dofs: ballJoint('ZXY') },
      { name: 'arm', parent: 'root', offset: [1, 0, 0], dofs: ballJoint('ZXY') },
      { name: 'hand', parent: 'arm', offset: [1, 0, 0], dofs: [] },
    ]);
    const pinned = createProblem({ skeleton: tree, base: 'foot', effectors: [{ joint: 'hand', target: [1, 1, 0] }] });
    expect(() => lm.init(pinned, restPose(tree), LOCAL)).toThrow(/base "foot" is pinned/);
    const one = createProblem({ skeleton: ballChain(1), effectors: [{ joint: 'end', target: [0, 1, 0] }] });
    expect(() => lm.init(one, restPose(one.skeleton), LOCAL)).toThrow(/only 3 moving DOFs/);
    // Every condition that fails is named, in one message.
    expect(() => lm.init(p, th, { ...LOCAL, scaling: 'marquardt', jacobian: 'fd' })).toThrow(
      /scaling is 'marquardt'.*; jacobian is 'fd'/,
    );
  });

  it("with rotations 'auto' steps the balls on SO(3) where 'local' would be accepted, and as Euler angles (no error) where not", () => {
    const AUTO: LmOptions = { rotations: 'auto' };
    const p = chainProblem(4, [1, 1, 1]);
    const th = restPose(p.skeleton);
    expect((lm.init(p, th, AUTO) as LmState).local?.count).toBe(4);
    expect((lm.init(p, th, { ...AUTO, form: 'trust-region' }) as LmState).local?.count).toBe(4);
    // Where 'local' throws, 'auto' falls back to the Euler steps and still converges.
    for (const options of [
      { ...AUTO, scaling: 'marquardt' },
      { ...AUTO, jacobian: 'fd' },
    ] as LmOptions[]) {
      const s = lm.init(p, th, options) as LmState;
      expect(s.local).toBeNull();
      expect(solve(lm, p, th, options, s).status).toBe('converged');
    }
    const two = createProblem({
      skeleton: ballChain(4),
      effectors: [
        { joint: 'end', target: [1, 1, 1] },
        { joint: 2, target: [0, 1, 0] },
      ],
    });
    expect((lm.init(two, th, AUTO) as LmState).local).toBeNull();
    // A chain of hinges has no ball to step: the Euler path, the same steps as the default.
    const arm = createProblem({
      skeleton: planarArm([1, 0.8, 0.5, 0.4]),
      effectors: [{ joint: 'end', target: [1, 1.2, 0] }],
    });
    expect((lm.init(arm, [0.2, 0.3, 0.1, 0.1], AUTO) as LmState).local).toBeNull();
    expect(solve(lm, arm, [0.2, 0.3, 0.1, 0.1], AUTO).theta).toEqual(solve(lm, arm, [0.2, 0.3, 0.1, 0.1]).theta);
  });

  it("keeps 'euler' (the default) bit for bit: traces and a batch equal those recorded with main's LM", () => {
    const fixture = JSON.parse(readFileSync(new URL('./fixtures/lm-euler-main.json', import.meta.url), 'utf8')) as {
      traces: {
        bones: number;
        order: EulerOrder;
        target: [number, number, number];
        options: LmOptions;
        trace: unknown;
      }[];
      armTrace: unknown;
      batch: { target: [number, number, number]; status: string; iterations: number; error: number; theta: number[] }[];
    };
    const json = (x: unknown) => JSON.parse(JSON.stringify(x)) as unknown;
    for (const c of fixture.traces) {
      const p = chainProblem(c.bones, c.target, c.order);
      const trace = json(record(lm, p, restPose(p.skeleton), c.options));
      // The trust-region form has since moved to the fast path, whose secular equation
      // measures ‖DΔθ‖ as uᵀ(JJᵀ)u: the same steps up to rounding.
      if (c.options.form === 'trust-region') expectClose(trace, c.trace, 'trace');
      else expect(trace).toEqual(c.trace);
    }
    const arm = createProblem({
      skeleton: planarArm([1, 0.8, 0.5]),
      effectors: [{ joint: 'end', target: [1, 1.2, 0] }],
    });
    expect(json(record(lm, arm, [0.2, 0.3, 0.1], {}))).toEqual(fixture.armTrace);
    const p = chainProblem(10, [0, 0, 0]);
    const theta0 = restPose(p.skeleton);
    const s = lm.init(p, theta0);
    for (const b of fixture.batch) {
      p.effectors[0].target = b.target;
      lm.reset(s, theta0);
      const res = solve(lm, p, theta0, undefined, s);
      expect({
        status: res.status,
        iterations: res.iterations,
        error: res.error,
        theta: Array.from(res.theta),
      }).toEqual({ status: b.status, iterations: b.iterations, error: b.error, theta: b.theta });
    }
  });
});

/** a equals b, numbers within 1e-9 (relative to max(1, |b|)), everything else exactly. */
function expectClose(a: unknown, b: unknown, path: string): void {
  if (typeof b === 'number' && typeof a === 'number') {
    expect(Math.abs(a - b), path).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(b)));
  } else if (b && typeof b === 'object') {
    expect(typeof a, path).toBe('object');
    const ka = Object.keys(a as object),
      kb = Object.keys(b);
    expect(ka, path).toEqual(kb);
    for (const k of kb)
      expectClose((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k], `${path}.${k}`);
  } else expect(a, path).toEqual(b);
}

describe('writeEuler', () => {
  for (const order of EULER_ORDERS) {
    it(`writes Euler angles (${order}) whose FK equals the quaternions' FK to 1e-12, near gimbal lock too, each angle within π of its previous value`, () => {
      const bones = 4;
      const problem = chainProblem(bones, [1, 1, 1], order);
      const { skeleton } = problem;
      const lr = new LocalRotations(problem);
      expect(lr.count).toBe(bones);
      const ev = createEvaluator(problem, restPose(skeleton));
      const fk = createFkState(skeleton);
      const rand = seededRandom(7 + order.charCodeAt(0) * 3 + order.charCodeAt(1));
      const half = Math.PI / 2;
      for (let trial = 0; trial < 300; trial++) {
        for (let b = 0; b < bones; b++) {
          let qb: ArrayLike<number>;
          if (trial % 3 === 0) {
            // Near (or at) gimbal lock: the middle angle ±π/2 within 1e-9, or exactly.
            const mid = (rand() < 0.5 ? -half : half) + (trial % 2 === 0 ? 0 : (2 * rand() - 1) * 1e-9);
            qb = quatFromEuler(new Float64Array(4), 6 * rand() - 3, mid, 6 * rand() - 3, order);
          } else qb = randomQuat(rand);
          lr.q.set(qb, 4 * b);
        }
        const theta = Float64Array.from({ length: skeleton.dofCount }, () => 8 * rand() - 4);
        const before = Float64Array.from(theta);
        writeEuler(lr, lr.q, theta);
        evaluateLocalFk(lr, ev, theta, lr.q);
        forwardKinematics(skeleton, theta, fk);
        for (let j = 0; j < skeleton.jointCount; j++) {
          expect(fk.Q.subarray(4 * j, 4 * j + 4)).toBeSameRotation(ev.fk.Q.subarray(4 * j, 4 * j + 4), 1e-12);
          expect(fk.p.subarray(3 * j, 3 * j + 3)).toBeCloseToArray(ev.fk.p.subarray(3 * j, 3 * j + 3), 1e-12);
        }
        for (let k = 0; k < theta.length; k++)
          expect(Math.abs(theta[k] - before[k])).toBeLessThanOrEqual(Math.PI + 1e-12);
      }
    });
  }
});

describe('localJacobianGram', () => {
  it('gives the columns ∂f/∂ω_a = (Q_parent e_a) × (x − p_j), matching central differences of f(exp(h e_a) R_j), with g = Jᵀr and G = JJᵀ', () => {
    const rand = seededRandom(11);
    for (const order of EULER_ORDERS) {
      const bones = 5;
      const problem = chainProblem(bones, [1, 2, 0.5], order);
      const n = problem.n;
      const lr = new LocalRotations(problem);
      const ev = createEvaluator(problem, restPose(problem.skeleton));
      const jac = createGeometricJacobian(problem);
      for (let b = 0; b < bones; b++) lr.q.set(randomQuat(rand), 4 * b);
      const theta = restPose(problem.skeleton);
      const f = new Float64Array(3),
        r = new Float64Array(3);
      evaluateLocal(lr, ev, theta, lr.q, f, r);
      const J = new Float64Array(3 * n),
        g = new Float64Array(n),
        G = new Float64Array(9);
      localJacobianGram(lr, jac, ev, f, r, J, g, G);
      const h = 1e-6,
        fp = new Float64Array(3),
        fm = new Float64Array(3),
        rr = new Float64Array(3);
      const q = new Float64Array(lr.q.length);
      for (let c = 0; c < n; c++) {
        const b = Math.floor(c / 3),
          a = lr.orderAxes[3 * b + (c - 3 * b)];
        for (const [sign, out] of [
          [1, fp],
          [-1, fm],
        ] as const) {
          q.set(lr.q);
          // q_b ← exp(± h e_a / 2) ⊗ q_b (a turn by ± h about the parent frame's axis e_a)
          const axis = [0, 0, 0];
          axis[a] = 1;
          const o = 4 * b;
          quatMultiply(
            q.subarray(o, o + 4),
            quatFromAxisAngle(new Float64Array(4), axis, sign * h),
            lr.q.subarray(o, o + 4),
          );
          evaluateLocal(lr, ev, theta, q, out, rr);
        }
        const col = [J[c], J[n + c], J[2 * n + c]];
        expect(col).toBeCloseToArray(
          [(fp[0] - fm[0]) / (2 * h), (fp[1] - fm[1]) / (2 * h), (fp[2] - fm[2]) / (2 * h)],
          1e-7,
        );
        expect(g[c]).toBeCloseTo(col[0] * r[0] + col[1] * r[1] + col[2] * r[2], 12);
      }
      for (let i = 0; i < 3; i++)
        for (let k = 0; k < 3; k++) {
          let v = 0;
          for (let c = 0; c < n; c++) v += J[i * n + c] * J[k * n + c];
          expect(G[3 * i + k]).toBeCloseTo(v, 12);
        }
    }
  });
});
