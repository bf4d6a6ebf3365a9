/**
 * The IK benchmark's contestants on the same chains and targets: a serial chain
 * of n unit bones along +x, each joint a 3-DOF ball, the effector at the tip, every
 * solve starting from the straight rest pose. Targets lie inside 0.7 of the reach
 * (random direction, uniform radius), from a seeded generator.
 *
 *  - ours: Levenberg–Marquardt (any options) and CCD from the registry (Float64, no allocation per solve);
 *  - the plain textbook LM of plain-lm.ts, a yardstick;
 *  - three.js's CCDIKSolver on a SkinnedMesh with no renderer (ik.iteration = 100);
 *  - closed-chain-ik's damped least squares Solver (its core only, no three.js).
 *
 * Each runner solves every target and returns the final distances and iterations,
 * so one function serves both the timing and the accuracy figures.
 */
import { Bone, BufferGeometry, MeshBasicMaterial, Skeleton as ThreeSkeleton, SkinnedMesh, Vector3 } from 'three';
import { CCDIKSolver } from 'three/examples/jsm/animation/CCDIKSolver.js';
import * as ccik from 'closed-chain-ik/src/core/index.js';
import { Goal, Joint, Link, Solver as CcikSolver } from 'closed-chain-ik/src/core/index.js';
import { serialChain } from '../src/kinematics';
import { createProblem, type Problem } from '../src/solvers/problem';
import { solve } from '../src/solvers/run';
import { getSolver } from '../src/solvers/registry';
import type { SolverState } from '../src/solvers/solver';

export type Vec3 = [number, number, number];

// closed-chain-ik declares DOF as an ambient const enum, which isolated modules cannot
// read; the runtime object has the same values.
type DofName = 'X' | 'Y' | 'Z' | 'EX' | 'EY' | 'EZ';
const DOF = (ccik as unknown as { DOF: Record<DofName, number> }).DOF;

/** mulberry32, the same generator the tests and the batch runs use. */
import { mulberry32 as seededRandom } from '../src/analysis/random';

/** `count` targets inside `frac` of the reach n: a uniform direction and a uniform radius in (0.05, frac]·n. */
export function makeTargets(n: number, count: number, seed = 42, frac = 0.7): Vec3[] {
  const rand = seededRandom(seed + n);
  const out: Vec3[] = [];
  while (out.length < count) {
    const x = 2 * rand() - 1,
      y = 2 * rand() - 1,
      z = 2 * rand() - 1;
    const l = Math.hypot(x, y, z);
    if (l < 0.1 || l > 1) continue;
    const r = n * (0.05 + (frac - 0.05) * rand());
    out.push([(x / l) * r, (y / l) * r, (z / l) * r]);
  }
  return out;
}

export interface RunResult {
  /** Final distance to the target, per target. */
  readonly errors: Float64Array;
  /** Iterations per target (NaN where the library does not say). */
  readonly iterations: Float64Array;
}

export interface Runner {
  readonly name: string;
  /** Solves every target from rest; fills `into` when given (for the accuracy pass). */
  run(targets: readonly Vec3[], into?: RunResult): void;
}

export function newResult(count: number): RunResult {
  return { errors: new Float64Array(count), iterations: new Float64Array(count) };
}

/** Our solvers: one problem and one state per chain, reset for each target (what `kinelab solve --targets` does). */
export function oursRunner(kind: 'lm' | 'ccd', n: number, options: Record<string, unknown> = {}): Runner {
  const skeleton = serialChain({ lengths: Array(n).fill(1), joint: 'ball' });
  const problem: Problem = createProblem({ skeleton, effectors: [{ joint: 'end', target: [0, 0, 0] }] });
  const entry = getSolver(kind);
  const theta0 = new Float64Array(skeleton.dofCount);
  const state: SolverState = entry.solver.init(problem, theta0, options);
  return {
    name: kind === 'lm' ? 'kinelab LM' : 'kinelab CCD',
    run(targets, into) {
      const eff = problem.effectors[0];
      for (let i = 0; i < targets.length; i++) {
        eff.target = targets[i] as Vec3;
        entry.reset(state, theta0);
        solve(entry.solver, problem, theta0, options, state);
        if (into) {
          into.errors[i] = Math.hypot(
            state.f[0] - eff.target[0],
            state.f[1] - eff.target[1],
            state.f[2] - eff.target[2],
          );
          into.iterations[i] = state.iteration;
        }
      }
    },
  };
}

/** three.js's CCDIKSolver: bones 0…n−1 turn, bone n is the tip (effector), bone n+1 the target. */
export function threeRunner(
  n: number,
  iteration = 100,
): Runner & { sweepCounts(targets: readonly Vec3[], into: RunResult): void } {
  const bones: Bone[] = [];
  for (let i = 0; i <= n; i++) {
    const b = new Bone();
    b.name = `bone${i}`;
    if (i > 0) {
      b.position.set(1, 0, 0);
      bones[i - 1].add(b);
    }
    bones.push(b);
  }
  const target = new Bone();
  target.name = 'target';
  const mesh = new SkinnedMesh(new BufferGeometry(), new MeshBasicMaterial());
  mesh.add(bones[0]);
  mesh.add(target);
  mesh.bind(new ThreeSkeleton([...bones, target]));
  const links = [];
  for (let i = n - 1; i >= 0; i--) links.push({ index: i });
  const ik = { target: n + 1, effector: n, links, iteration };
  const solver = new CCDIKSolver(mesh, [ik]);
  const tip = new Vector3();
  const start = (t: Vec3) => {
    for (const b of bones) b.quaternion.identity();
    target.position.set(t[0], t[1], t[2]);
    mesh.updateMatrixWorld(true);
  };
  const distance = (t: Vec3) => {
    tip.setFromMatrixPosition(bones[n].matrixWorld);
    return Math.hypot(tip.x - t[0], tip.y - t[1], tip.z - t[2]);
  };
  return {
    name: 'three CCDIKSolver',
    run(targets, into) {
      for (let i = 0; i < targets.length; i++) {
        start(targets[i]);
        solver.update();
        if (into) {
          into.errors[i] = distance(targets[i]);
          into.iterations[i] = Number.NaN;
        }
      }
    },
    /**
     * Iterations CCDIKSolver takes (it does not say): the same sweeps one at a time,
     * counting until a sweep turns no link (its own stopping rule) or the cap.
     */
    sweepCounts(targets, into) {
      ik.iteration = 1;
      const before = new Float64Array(4 * n);
      for (let i = 0; i < targets.length; i++) {
        start(targets[i]);
        let k = 0;
        for (; k < iteration; k++) {
          for (let j = 0; j < n; j++) bones[j].quaternion.toArray(before, 4 * j);
          solver.update();
          let moved = false;
          for (let j = 0; j < n && !moved; j++) {
            const q = bones[j].quaternion;
            moved =
              q.x !== before[4 * j] ||
              q.y !== before[4 * j + 1] ||
              q.z !== before[4 * j + 2] ||
              q.w !== before[4 * j + 3];
          }
          if (!moved) break;
        }
        into.iterations[i] = k;
        into.errors[i] = distance(targets[i]);
      }
      ik.iteration = iteration;
    },
  };
}

/** closed-chain-ik: links and ball joints (EX, EY, EZ) down the chain, a position goal closing on the tip. */
export function ccikRunner(n: number, maxIterations = 100): Runner {
  const root = new Link();
  const joints: InstanceType<typeof Joint>[] = [];
  let parent: InstanceType<typeof Link> = root;
  for (let i = 0; i < n; i++) {
    const j = new Joint();
    j.setDoF(DOF.EX, DOF.EY, DOF.EZ);
    j.setPosition(i === 0 ? 0 : 1, 0, 0);
    parent.addChild(j);
    const l = new Link();
    j.addChild(l);
    joints.push(j);
    parent = l;
  }
  const tipJoint = new Joint();
  tipJoint.setPosition(1, 0, 0);
  parent.addChild(tipJoint);
  const tip = new Link();
  tipJoint.addChild(tip);
  const goal = new Goal();
  goal.setDoF(DOF.X, DOF.Y, DOF.Z);
  goal.makeClosure(tip);
  const solver = new CcikSolver([root, goal]);
  solver.maxIterations = maxIterations;
  solver.translationConvergeThreshold = 1e-6;
  const p: number[] = [0, 0, 0];
  return {
    name: 'closed-chain-ik',
    run(targets, into) {
      for (let i = 0; i < targets.length; i++) {
        const t = targets[i];
        for (const j of joints) j.setDoFValues(0, 0, 0);
        goal.setPosition(t[0], t[1], t[2]);
        solver.solve();
        if (into) {
          tip.getWorldPosition(p);
          into.errors[i] = Math.hypot(p[0] - t[0], p[1] - t[1], p[2] - t[2]);
          into.iterations[i] = Number.NaN;
        }
      }
    },
  };
}

export function share(errors: Float64Array, tol: number): number {
  let k = 0;
  for (const e of errors) if (e <= tol) k++;
  return k / errors.length;
}

export function mean(a: Float64Array): number {
  let s = 0,
    k = 0;
  for (const v of a)
    if (!Number.isNaN(v)) {
      s += v;
      k++;
    }
  return k ? s / k : Number.NaN;
}
