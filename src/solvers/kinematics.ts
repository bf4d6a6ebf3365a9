/**
 * f(θ) for a problem: the world positions of its effectors, and the weighted
 * residual r the solvers minimise,
 *   f_e(θ) = p_k + Q_k x₀_e              (effector e: joint k, point x₀ in its frame)
 *   r_e    = w_e (f_e(θ) − x̃_e),   F(θ) = ½‖r‖²,   error = ‖r‖.
 * With a pinned base the tree is first moved rigidly so that the base stays at its
 * start transform (reroot.ts). Vectors are stacked 3 per effector: [x₀ y₀ z₀ x₁ …].
 *
 * An Evaluator owns its FK state; evaluating never allocates. Targets are read from
 * the problem on every call, so a dragged target needs no new evaluator.
 */
import { createFkState, forwardKinematics, type FkState } from '../kinematics/fk';
import type { Problem } from './problem';
import { applyPin, createPin, followRoot, type Pin } from './reroot';

export interface Evaluator {
  readonly problem: Problem;
  /** FK of the last evaluated θ (pin applied). */
  readonly fk: FkState;
  /** The pinned base transform, or null when the base is an ancestor of every effector. */
  readonly pin: Pin | null;
}

/**
 * An evaluator for a problem. With a pinned base, the pin is taken from θ₀ unless
 * one is given (evaluators that must agree, e.g. for finite differences, share it).
 */
export function createEvaluator(problem: Problem, theta0: ArrayLike<number>, pin?: Pin | null): Evaluator {
  const fk = createFkState(problem.skeleton);
  const p = pin !== undefined ? pin : problem.pinnedBase ? createPin(problem, theta0, fk) : null;
  return { problem, fk, pin: p };
}

/** FK at θ (with the pin), leaving the world frames in ev.fk. */
export function evaluateFk(ev: Evaluator, theta: ArrayLike<number>): FkState {
  forwardKinematics(ev.problem.skeleton, theta, ev.fk);
  if (ev.pin) applyPin(ev.pin, ev.fk);
  return ev.fk;
}

/** f = the effector positions from ev.fk (3 per effector). */
export function effectorPositions(ev: Evaluator, f: Float64Array): Float64Array {
  const { Q, p } = ev.fk;
  const effs = ev.problem.effectors;
  for (let e = 0; e < effs.length; e++) {
    const k = effs[e].joint, x0 = effs[e].point;
    const qx = Q[4 * k], qy = Q[4 * k + 1], qz = Q[4 * k + 2], qw = Q[4 * k + 3];
    const vx = x0[0], vy = x0[1], vz = x0[2];
    // f = p_k + Q_k x₀, with Q x₀ = x₀ + w u + q⃗ × u and u = 2 q⃗ × x₀
    const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
    f[3 * e] = p[3 * k] + vx + qw * ux + (qy * uz - qz * uy);
    f[3 * e + 1] = p[3 * k + 1] + vy + qw * uy + (qz * ux - qx * uz);
    f[3 * e + 2] = p[3 * k + 2] + vz + qw * uz + (qx * uy - qy * ux);
  }
  return f;
}

/** r = W (f − x̃); returns ‖r‖. A non-finite residual (never from finite θ) reads as Infinity. */
export function residual(problem: Problem, f: ArrayLike<number>, r: Float64Array): number {
  const effs = problem.effectors;
  let s = 0;
  for (let e = 0; e < effs.length; e++) {
    const w = effs[e].weight, x = effs[e].target;
    for (let a = 0; a < 3; a++) {
      const v = w * (f[3 * e + a] - x[a]);
      r[3 * e + a] = v;
      s += v * v;
    }
  }
  const n = Math.sqrt(s);
  return Number.isFinite(n) ? n : Infinity;
}

/** Evaluates f(θ) and r(θ) into f and r; returns the error ‖r‖. */
export function evaluate(ev: Evaluator, theta: ArrayLike<number>, f: Float64Array, r: Float64Array): number {
  evaluateFk(ev, theta);
  effectorPositions(ev, f);
  return residual(ev.problem, f, r);
}

/**
 * After an accepted step with a pinned base: writes the root's followed transform
 * (in ev.fk, from the last evaluate at θ) into θ's root DOFs. No-op otherwise.
 */
export function commitRoot(ev: Evaluator, theta: Float64Array): void {
  if (ev.pin) followRoot(ev.pin, ev.problem, ev.fk, theta);
}
