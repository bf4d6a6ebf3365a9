/**
 * Turns of 360° that a solve adds to a rotation DOF, taken out again. A rotation about
 * a fixed axis is 2π-periodic, R_a(θ + 2π) = R_a(θ), so each Euler angle of a pose can
 * be moved by whole turns without moving a single joint. Solvers are free to wander
 * (LM's first steps from a straight chain often turn a joint by several radians), but
 * a BVH file with a 725° channel is a poor thing to hand an animator, and a curve
 * editor draws it as a jump. So, for output:
 *
 *   θ_k ← θ₀_k + w(θ_k − θ₀_k),   w(d) = d − 2π·round(d / 2π) ∈ [−π, π],
 *
 * the same rotation, at most half a turn from the start value θ₀_k (the frame's own
 * angle, so an edited frame stays close to its neighbours). A DOF with limits keeps
 * its value when the wrapped one would leave them. Translations are left alone.
 */
import type { Skeleton } from '../kinematics/skeleton';

const TWO_PI = 2 * Math.PI;

/** One rotation angle θ moved by whole turns to within half a turn of θ₀, or θ itself when that would leave [min, max]. */
export function unwrapTurn(theta: number, theta0: number, min = -Infinity, max = Infinity): number {
  // w(d) = d − 2π round(d / 2π): whole turns only, so a step under half a turn is never touched
  const turns = Math.round((theta - theta0) / TWO_PI);
  if (turns === 0 || !Number.isFinite(turns)) return theta;
  const v = theta - turns * TWO_PI;
  return v < min || v > max ? theta : v;
}

/** Wraps θ's rotation DOFs among `dofs` to within half a turn of θ₀ (in place); returns how many changed. */
export function unwrapTurns(
  skeleton: Skeleton,
  dofs: ArrayLike<number>,
  theta: Float64Array,
  theta0: ArrayLike<number>,
): number {
  const { dofKind, dofMin, dofMax } = skeleton;
  let changed = 0;
  for (let c = 0; c < dofs.length; c++) {
    const k = dofs[c];
    if (dofKind[k] !== 0) continue;
    const v = unwrapTurn(theta[k], theta0[k], dofMin[k], dofMax[k]);
    if (v !== theta[k]) {
      theta[k] = v;
      changed++;
    }
  }
  return changed;
}
