/**
 * Joint limits for the iterative solvers. Every trial point is projected into the
 * box [θmin, θmax] of the moving DOFs,
 *   θ_trial = P(θ + Δθ),   P(v)_k = clamp(v_k, θmin_k, θmax_k),
 * and the step is replaced by the projected one, Δθ ← θ_trial − θ, so that the
 * reduction a solver predicts and measures is the reduction of the step it takes.
 *
 * A DOF already on a bound whose descent direction −g points out of the box is
 * frozen for the step (its column is left out), so that the other DOFs do the work
 * instead of the step being clipped to nothing: the projected-gradient active set.
 */
import type { Problem } from './problem';

/** Whether a joint limit can bind: the problem honours limits and a moving DOF has a finite bound. */
export function hasFiniteLimits(problem: Problem): boolean {
  if (!problem.limits) return false;
  const { dofMin, dofMax } = problem.skeleton;
  for (let c = 0; c < problem.n; c++) {
    const k = problem.dofs[c];
    if (Number.isFinite(dofMin[k]) || Number.isFinite(dofMax[k])) return true;
  }
  return false;
}

/** θ ← P(θ) on the moving DOFs (when the problem honours limits). */
export function clampMoving(problem: Problem, theta: Float64Array): void {
  if (!problem.limits) return;
  const { dofMin, dofMax } = problem.skeleton;
  for (let c = 0; c < problem.n; c++) {
    const k = problem.dofs[c];
    const v = theta[k];
    theta[k] = v < dofMin[k] ? dofMin[k] : v > dofMax[k] ? dofMax[k] : v;
  }
}

/**
 * thetaTrial = P(θ + Δθ) (all of θ copied, moving DOFs stepped), and Δθ ← the
 * projected step. Returns true when some DOF was clipped. A non-finite step entry
 * is treated as 0, so a projection never produces NaN.
 */
export function projectStep(
  problem: Problem,
  theta: ArrayLike<number>,
  dTheta: Float64Array,
  thetaTrial: Float64Array,
): boolean {
  const { dofMin, dofMax } = problem.skeleton;
  for (let k = 0; k < thetaTrial.length; k++) thetaTrial[k] = theta[k];
  let clipped = false;
  for (let c = 0; c < problem.n; c++) {
    const k = problem.dofs[c];
    const d = Number.isFinite(dTheta[c]) ? dTheta[c] : 0;
    let v = theta[k] + d;
    if (problem.limits) {
      if (v < dofMin[k]) {
        v = dofMin[k];
        clipped = true;
      } else if (v > dofMax[k]) {
        v = dofMax[k];
        clipped = true;
      }
    }
    thetaTrial[k] = v;
    dTheta[c] = v - theta[k];
  }
  return clipped;
}

/**
 * active[c] = 0 for a DOF on a bound with −g pointing outward (θ = θmin and g > 0, or
 * θ = θmax and g < 0), 1 otherwise. Returns the number of frozen DOFs.
 */
export function freezeAtLimits(
  problem: Problem,
  theta: ArrayLike<number>,
  g: ArrayLike<number>,
  active: Uint8Array,
): number {
  let frozen = 0;
  const { dofMin, dofMax } = problem.skeleton;
  for (let c = 0; c < problem.n; c++) {
    const k = problem.dofs[c];
    const out = problem.limits && ((theta[k] <= dofMin[k] && g[c] > 0) || (theta[k] >= dofMax[k] && g[c] < 0));
    active[c] = out ? 0 : 1;
    if (out) frozen++;
  }
  return frozen;
}
