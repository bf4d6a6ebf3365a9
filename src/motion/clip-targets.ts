/**
 * Targets over a whole clip. Each target gives, per axis, where the effector should
 * be on every frame:
 *   'world'  x̃_a = value                      (fixed in the world)
 *   'root'   x̃_a = p_root,a(f) + value        (fixed relative to the root's position)
 *   'clip'   x̃_a = f_a(θ_clip(f)) + value     (wherever the clip puts it, plus an offset)
 * so a target can be mixed per axis, e.g. the lab's "keep the hand at height 1.4 and
 * 0.1, 0.3 from the root horizontally while the walk plays".
 *
 * The clip is solved frame by frame. Each frame starts from the clip's own pose with
 * the moving DOFs taken from the previous frame's solution (a warm start: continuous
 * in time and a few iterations per frame), and only the moving DOFs change, so the
 * rest of the body follows the clip. With a base that is not an ancestor (a planted
 * foot) the base is held where the clip puts it on that frame and the root follows.
 */
import { createFkState, forwardKinematics, pointToWorld, type FkState } from '../kinematics/fk';
import type { Skeleton } from '../kinematics/skeleton';
import { createProblem, type Problem, type Vec3Tuple } from '../solvers/problem';
import { applyPin, createPin, followRoot } from '../solvers/reroot';
import type { SolveStatus } from '../trace/trace';
import type { SolverChoice } from './character-ik';
import { createMotion, type Motion } from './motion';

export type AxisMode = 'world' | 'root' | 'clip';

export interface ClipTarget {
  /** The effector joint (its origin). */
  readonly joint: number;
  readonly modes: readonly [AxisMode, AxisMode, AxisMode];
  readonly values: readonly [number, number, number];
  readonly weight?: number;
}

export interface ClipTargetSetup {
  readonly targets: readonly ClipTarget[];
  readonly base: number;
  /** Start each frame from the previous frame's solution (default true). */
  readonly warmStart?: boolean;
}

export interface FrameSolve {
  readonly status: SolveStatus;
  readonly iterations: number;
  /** Largest distance of an effector from its target on this frame. */
  readonly error: number;
}

export class ClipTargetError extends Error {
  override name = 'ClipTargetError';
}

/** x̃ of one target on a frame whose clip pose has FK in `fk` (root: the tree's root joint). */
export function targetOnFrame(target: ClipTarget, fk: FkState, root: number, out: Vec3Tuple): Vec3Tuple {
  for (let a = 0; a < 3; a++) {
    const m = target.modes[a],
      v = target.values[a];
    out[a] = m === 'world' ? v : m === 'root' ? fk.p[3 * root + a] + v : fk.p[3 * target.joint + a] + v;
  }
  return out;
}

/** Solves one frame at a time; keep one per clip and call solveFrame in frame order. */
export class ClipTargetSolver {
  readonly skeleton: Skeleton;
  readonly problem: Problem;
  readonly setup: ClipTargetSetup;
  readonly choice: SolverChoice;
  readonly root: number;
  private readonly fk: FkState;
  private readonly fkCheck: FkState;
  /** The previous frame's solution (valid when `warm` is true). */
  private readonly previous: Float64Array;
  private readonly clip: Float64Array;
  private warm = false;
  private readonly x = new Float64Array(3);
  private readonly t: Vec3Tuple = [0, 0, 0];

  constructor(skeleton: Skeleton, setup: ClipTargetSetup, choice: SolverChoice) {
    if (setup.targets.length === 0) throw new ClipTargetError('a clip target needs at least one effector');
    this.skeleton = skeleton;
    this.setup = setup;
    this.choice = choice;
    this.problem = createProblem({
      skeleton,
      base: setup.base,
      effectors: setup.targets.map((t) => ({ joint: t.joint, target: [0, 0, 0] as Vec3Tuple, weight: t.weight })),
    });
    this.root = this.problem.root;
    this.fk = createFkState(skeleton);
    this.fkCheck = createFkState(skeleton);
    this.previous = new Float64Array(skeleton.dofCount);
    this.clip = new Float64Array(skeleton.dofCount);
  }

  /** Forget the previous frame (call when playback jumps). */
  reset(): void {
    this.warm = false;
  }

  /** The targets of the frame whose clip pose is θ_clip, 3 per target, into out. */
  targetsFor(thetaClip: ArrayLike<number>, out: Float64Array): Float64Array {
    forwardKinematics(this.skeleton, thetaClip, this.fk);
    const t = this.t;
    this.setup.targets.forEach((target, i) => {
      targetOnFrame(target, this.fk, this.root, t);
      out[3 * i] = t[0];
      out[3 * i + 1] = t[1];
      out[3 * i + 2] = t[2];
    });
    return out;
  }

  /** Solves the frame whose clip pose is θ_clip into `out` (which may be θ_clip itself). */
  solveFrame(thetaClip: ArrayLike<number>, out: Float64Array): FrameSolve {
    const { skeleton, problem, fk } = this;
    // Targets come from the clip's own pose on this frame.
    forwardKinematics(skeleton, thetaClip, fk);
    for (let i = 0; i < this.setup.targets.length; i++)
      targetOnFrame(this.setup.targets[i], fk, this.root, problem.effectors[i].target);
    // out may be θ_clip itself: keep the clip's pose for the pin before warm-starting over it.
    const clip = this.clip;
    clip.set(thetaClip);
    out.set(clip);
    if (this.warm && this.setup.warmStart !== false) {
      for (let c = 0; c < problem.n; c++) out[problem.dofs[c]] = this.previous[problem.dofs[c]];
      if (problem.pinnedBase) {
        // The base stays where the clip has it on this frame: move the warm pose rigidly onto it, root following.
        const pin = createPin(problem, clip, this.fkCheck);
        forwardKinematics(skeleton, out, this.fkCheck);
        applyPin(pin, this.fkCheck);
        followRoot(pin, problem, this.fkCheck, out);
      }
    }
    const { solver, options } = this.choice;
    const state = solver.init(problem, out, options);
    const limit = (solver.defaults(options).maxIterations ?? 100) + 1;
    for (let k = 0; state.status === 'running' && k <= limit; k++) solver.step(state);
    const status: SolveStatus = state.status === 'running' ? 'max-iterations' : state.status;
    out.set(state.theta);
    this.previous.set(out);
    this.warm = true;
    forwardKinematics(skeleton, out, this.fkCheck);
    let error = 0;
    const x = this.x;
    for (const e of problem.effectors) {
      pointToWorld(this.fkCheck, e.joint, e.point, x);
      error = Math.max(error, Math.hypot(x[0] - e.target[0], x[1] - e.target[1], x[2] - e.target[2]));
    }
    return { status, iterations: state.iteration, error };
  }
}

export interface ClipSolveSummary {
  readonly motion: Motion;
  /** Per frame: the largest effector error and the iterations used. */
  readonly errors: Float64Array;
  readonly iterations: Int32Array;
  readonly worstError: number;
}

/** Solves every frame of a clip in order (warm-started) and returns the new motion. */
export function solveClipTargets(
  motion: Motion,
  setup: ClipTargetSetup,
  choice: SolverChoice,
  name = `${motion.name} (IK)`,
): ClipSolveSummary {
  const solver = new ClipTargetSolver(motion.skeleton, setup, choice);
  const theta = motion.theta.slice();
  const n = motion.skeleton.dofCount;
  const errors = new Float64Array(motion.frameCount);
  const iterations = new Int32Array(motion.frameCount);
  let worstError = 0;
  for (let f = 0; f < motion.frameCount; f++) {
    const row = theta.subarray(f * n, (f + 1) * n);
    const r = solver.solveFrame(row, row);
    errors[f] = r.error;
    iterations[f] = r.iterations;
    worstError = Math.max(worstError, r.error);
  }
  return { motion: createMotion(name, motion.skeleton, theta, motion.frameTime), errors, iterations, worstError };
}
