/**
 * The conditioning of J at the pose on screen, for the formula panel and the
 * manipulability ellipsoid (src/analysis/conditioning.ts does the maths).
 *
 * A planar arm's task lives in its plane: J's z row is zero at every pose, so over
 * all three rows σ_min would be 0 and cond(J) = ∞ for any arm with three or more
 * links, which says nothing about the pose. For a planar chain σ and cond(J) are
 * therefore taken over J's x and y rows (as Gauss–Newton leaves out a zero row); the
 * ellipsoid keeps all three rows and is a flat ellipse in the plane.
 */
import { conditioning, conditioningAt, type Ellipsoid } from '../../analysis/conditioning';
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

export function poseConditioning(problem: Problem, theta: ArrayLike<number>, planar: boolean): PoseConditioning {
  const c = conditioningAt(problem, theta);
  const ellipsoid = c.ellipsoids[0] ?? null;
  if (!planar || problem.effectors.length !== 1) {
    return { sigmaMin: c.sigmaMin, sigmaMax: c.sigmaMax, cond: c.cond, rows: c.rows, ellipsoid };
  }
  // J's x and y rows (row-major 3 × n): the first 2n entries.
  const n = c.cols;
  const p = conditioning(c.J.subarray(0, 2 * n), 2, n);
  return { sigmaMin: p.sigmaMin, sigmaMax: p.sigmaMax, cond: p.cond, rows: 2, ellipsoid };
}
