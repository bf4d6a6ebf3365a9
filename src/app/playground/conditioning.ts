/**
 * The conditioning of J at the pose on screen, for the formula panel and the
 * manipulability ellipsoid (src/analysis/conditioning.ts does the maths).
 *
 * A planar arm's task lives in its plane: J's z row is zero at every pose, so over
 * all three rows σ_min would be 0 and cond(J) = ∞ for any arm with three or more
 * links, which says nothing about the pose. For a planar chain σ and cond(J) are
 * therefore taken over J's x and y rows (as Gauss–Newton leaves out a zero row); the
 * ellipsoid keeps all three rows and is a flat ellipse in the plane.
 *
 * One SVD per pose: with one effector J is the effector's own 3 × n block J_e, so the
 * decomposition J_e = U Σ Vᵀ that gives the ellipsoid's axes (U) and radii (Σ) gives
 * σ_min, σ_max and cond(J) too, read off the radii. A chain of several effectors needs
 * a second one, of the whole 3m × n J.
 */
import { conditioning, manipulabilityEllipsoid, type Ellipsoid } from '../../analysis/conditioning';
import { createObjective, evaluateError } from '../../analysis/objective';
import { createGeometricJacobian, geometricJacobian } from '../../solvers/jacobian';
import type { Problem } from '../../solvers/problem';

export interface PoseConditioning {
  readonly sigmaMin: number;
  readonly sigmaMax: number;
  /** σ_max / σ_min; ∞ when σ_min = 0. */
  readonly cond: number;
  /** The task rows the numbers are over: 2 for a planar chain's first effector, else 3m. */
  readonly rows: number;
  /** The first effector's manipulability ellipsoid, centred at it. */
  readonly ellipsoid: Ellipsoid | null;
}

/**
 * σ_min, σ_max, cond(J) and the first effector's ellipsoid at pose θ. This allocates a
 * small workspace per call (the pinned base's transform depends on θ): it runs once per
 * cursor move, not in a loop.
 */
export function poseConditioning(problem: Problem, theta: ArrayLike<number>, planar: boolean): PoseConditioning {
  const { m, n } = problem;
  const obj = createObjective(problem, theta);
  evaluateError(obj, theta);
  // J = ∂f/∂θ at θ, 3m × n row-major (the solvers' geometric Jacobian).
  const J = new Float64Array(m * n);
  geometricJacobian(createGeometricJacobian(problem), obj.ev, theta, obj.f, J);
  // J_e = U Σ Vᵀ of the first effector's rows (J's first 3n entries): its radii are σ(J_e), descending.
  const ellipsoid = manipulabilityEllipsoid(J.subarray(0, 3 * n), 3, n, 0, obj.f.subarray(0, 3));
  if (problem.effectors.length > 1) {
    const c = conditioning(J, m, n);
    return { sigmaMin: c.sigmaMin, sigmaMax: c.sigmaMax, cond: c.cond, rows: m, ellipsoid };
  }
  // J = J_e. A planar chain's z row is zero, so σ of its x and y rows are J_e's first
  // min(2, n) singular values (J_eᵀJ_e = J_xyᵀJ_xy); a spatial chain's are its first min(3, n).
  const rows = planar ? 2 : 3;
  const sigmaMax = ellipsoid.radii[0];
  const sigmaMin = ellipsoid.radii[Math.min(rows, n) - 1];
  // cond(J) = σ_max / σ_min (1 for a zero J, ∞ for a lost rank, as conditioning() defines it)
  const cond = sigmaMax === 0 ? 1 : sigmaMin === 0 ? Infinity : sigmaMax / sigmaMin;
  return { sigmaMin, sigmaMax, cond, rows, ellipsoid };
}
