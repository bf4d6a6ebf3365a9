/**
 * The objective every landscape, basin map and batch statistic is built on:
 *   f(θ)  the effector positions (3 per effector),
 *   F(θ) = ½ Σ_e w_e² ‖f_e(θ) − x̃_e‖²   (½ of the squared weighted error).
 * ‖·‖ here is the same weighted residual norm the solvers report as `error`, so
 * F = ½ error² holds for every event of a trace.
 *
 * A workspace is made once per problem (createObjective) and evaluated many times
 * with no allocation: the landscape calls it 40 000 times for a 200 × 200 grid.
 *
 * Problems with a pinned base (the base is not an ancestor of the effector, see
 * src/solvers/problem.ts) are refused with a clear error: their f(θ) needs the
 * re-rooted FK that the solvers own, and the 2-DOF views have no such chains.
 */
import { createFkState, forwardKinematics, pointToWorld, type FkState } from '../kinematics/fk';
import type { Problem } from '../solvers/problem';

export class AnalysisError extends Error {
  override name = 'AnalysisError';
}

export interface Objective {
  readonly problem: Problem;
  readonly fk: FkState;
  /** f(θ) after the last evaluation, 3 per effector. */
  readonly f: Float64Array;
}

export function createObjective(problem: Problem): Objective {
  if (problem.pinnedBase) {
    throw new AnalysisError(`analysis: the problem's base "${problem.skeleton.joints[problem.base].name}" is not an ancestor of the effector; landscapes need a chain whose base is fixed at the root side`);
  }
  return { problem, fk: createFkState(problem.skeleton), f: new Float64Array(problem.m) };
}

const _x = new Float64Array(3);

/** Fills obj.f with f(θ) and returns the weighted error ‖f(θ) − x̃‖. */
export function evaluateError(obj: Objective, theta: ArrayLike<number>): number {
  const { problem, fk, f } = obj;
  forwardKinematics(problem.skeleton, theta, fk);
  let sum = 0;
  const effectors = problem.effectors;
  for (let e = 0; e < effectors.length; e++) {
    const eff = effectors[e];
    pointToWorld(fk, eff.joint, eff.point, _x);
    const w = eff.weight;
    // r_e = w_e (f_e(θ) − x̃_e)
    const rx = w * (_x[0] - eff.target[0]), ry = w * (_x[1] - eff.target[1]), rz = w * (_x[2] - eff.target[2]);
    f[3 * e] = _x[0]; f[3 * e + 1] = _x[1]; f[3 * e + 2] = _x[2];
    sum += rx * rx + ry * ry + rz * rz;
  }
  return Math.sqrt(sum);
}

/** F(θ) = ½ ‖r(θ)‖², the objective the lecture's GD, GN and LM minimise. */
export function evaluateObjective(obj: Objective, theta: ArrayLike<number>): number {
  const e = evaluateError(obj, theta);
  return 0.5 * e * e;
}
