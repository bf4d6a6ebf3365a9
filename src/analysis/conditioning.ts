/**
 * How well-conditioned the IK problem is at a pose, from the Jacobian J (3m × n,
 * row-major): the singular values σ, σ_min, cond(J) = σ_max / σ_min, and for each
 * effector the manipulability ellipsoid {J_e Δθ : ‖Δθ‖ ≤ 1}, whose axes are the
 * eigenvectors of J_e J_eᵀ and whose radii are the square roots of its eigenvalues
 * (= the singular values of J_e). Near the stretched arm σ_min → 0, the ellipsoid
 * flattens, cond(J) → ∞ and Gauss–Newton's (JᵀJ)⁻¹ blows up; LM's λ keeps it bounded.
 */
import type { Problem } from '../solvers/problem';
import { createGeometricJacobian, geometricJacobian } from '../solvers/jacobian';
import { createObjective, evaluateError } from './objective';
import { sortedSvd } from './svd-sorted';

export interface Conditioning {
  /** σ_1 ≥ … ≥ σ_k ≥ 0, k = min(rows, cols). */
  readonly sigma: number[];
  readonly sigmaMax: number;
  readonly sigmaMin: number;
  /** σ_max / σ_min; Infinity when σ_min = 0 (J loses rank), 1 for a zero J by convention (every direction equally dead). */
  readonly cond: number;
  /** Number of σ above the rank tolerance (see svd-sorted.ts). */
  readonly rank: number;
}

/** σ, σ_min and cond(J) of a rows × cols Jacobian. */
export function conditioning(J: ArrayLike<number>, rows: number, cols: number): Conditioning {
  return conditioningOfSigma(Array.from(sortedSvd(J, rows, cols).sigma));
}

/**
 * The figures of a J with singular values s (descending, as sortedSvd gives them), for
 * a caller that has them already: e.g. the radii of a one-effector J's ellipsoid, or
 * their first min(2, n) for a planar chain's x and y rows.
 */
export function conditioningOfSigma(s: number[]): Conditioning {
  const sigmaMax = s.length ? s[0] : 0;
  const sigmaMin = s.length ? s[s.length - 1] : 0;
  const rank = s.filter((x) => x > 0).length;
  // cond(J) = σ_max / σ_min
  const cond = sigmaMax === 0 ? 1 : sigmaMin === 0 ? Infinity : sigmaMax / sigmaMin;
  return { sigma: s, sigmaMax, sigmaMin, cond, rank };
}

export interface Ellipsoid {
  /** The effector position the ellipsoid is drawn around. */
  readonly centre: [number, number, number];
  /** Unit axes, longest first: axes[k] belongs to radii[k]. */
  readonly axes: [[number, number, number], [number, number, number], [number, number, number]];
  /** Radii √λ_k(J_e J_eᵀ), descending; a zero radius is a direction the effector cannot move in. */
  readonly radii: [number, number, number];
  /** Yoshikawa's manipulability w = √det(J_e J_eᵀ) = Π radii. */
  readonly manipulability: number;
}

/**
 * The manipulability ellipsoid of effector e from its 3 rows J_e (rows 3e … 3e+2 of J):
 * J_e = U Σ Vᵀ gives J_e J_eᵀ = U Σ² Uᵀ, so the axes are U's columns and the radii are σ.
 * Taking σ from the SVD rather than √eig(J_e J_eᵀ) keeps a flat direction at radius 0
 * instead of √(rounding) ≈ 1e−9.
 */
export function manipulabilityEllipsoid(
  J: ArrayLike<number>,
  rows: number,
  cols: number,
  effector = 0,
  centre: ArrayLike<number> = [0, 0, 0],
): Ellipsoid {
  if (J.length !== rows * cols)
    throw new Error(`manipulabilityEllipsoid: a ${rows} × ${cols} J needs ${rows * cols} entries, got ${J.length}`);
  if (!Number.isInteger(effector) || effector < 0 || 3 * effector + 3 > rows)
    throw new Error(`manipulabilityEllipsoid: no effector ${effector} in a J with ${rows} rows`);
  const Je = new Float64Array(3 * cols);
  for (let i = 0; i < 3 * cols; i++) Je[i] = J[3 * effector * cols + i];
  const { sigma, U } = sortedSvd(Je, 3, cols);
  const k = sigma.length;
  const radii = [0, 0, 0] as [number, number, number];
  const axes = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ] as Ellipsoid['axes'];
  for (let q = 0; q < k; q++) {
    radii[q] = sigma[q];
    for (let r = 0; r < 3; r++) axes[q][r] = U[r * k + q];
  }
  if (k < 3) completeAxes(axes, k);
  return { centre: [centre[0], centre[1], centre[2]], axes, radii, manipulability: radii[0] * radii[1] * radii[2] };
}

/** With fewer than 3 DOFs, the missing axes (radius 0) complete a right-handed frame. */
function completeAxes(axes: Ellipsoid['axes'], k: number): void {
  if (k === 2) {
    const [a, b] = axes;
    axes[2] = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    return;
  }
  // k = 1: any unit vector orthogonal to a, then a × that.
  const a = axes[0];
  const t = Math.abs(a[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const d = a[0] * t[0] + a[1] * t[1] + a[2] * t[2];
  const u = [t[0] - d * a[0], t[1] - d * a[1], t[2] - d * a[2]];
  const len = Math.hypot(u[0], u[1], u[2]);
  axes[1] = [u[0] / len, u[1] / len, u[2] / len];
  const b = axes[1];
  axes[2] = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export interface PoseConditioning extends Conditioning {
  /** J at the pose, 3m × n row-major (the solvers' geometric Jacobian). */
  readonly J: Float64Array;
  readonly rows: number;
  readonly cols: number;
  /** One ellipsoid per effector, centred at the effector. */
  readonly ellipsoids: Ellipsoid[];
}

/**
 * Conditioning at any pose of a problem (an event of any method's trace, CCD's too):
 * J from the solvers' geometric Jacobian, then σ, cond(J) and the ellipsoids. This
 * allocates a small workspace per call: it runs once per cursor move, not in a loop.
 */
export function conditioningAt(problem: Problem, theta: ArrayLike<number>): PoseConditioning {
  const obj = createObjective(problem, theta);
  evaluateError(obj, theta);
  const J = new Float64Array(problem.m * problem.n);
  geometricJacobian(createGeometricJacobian(problem), obj.ev, theta, obj.f, J);
  const ellipsoids = problem.effectors.map((_, e) =>
    manipulabilityEllipsoid(J, problem.m, problem.n, e, obj.f.subarray(3 * e, 3 * e + 3)),
  );
  // One effector: J is J_e, whose SVD the ellipsoid has just taken; σ(J) are its first min(3, n) radii.
  const c =
    problem.effectors.length === 1
      ? conditioningOfSigma(ellipsoids[0].radii.slice(0, Math.min(3, problem.n)))
      : conditioning(J, problem.m, problem.n);
  return { ...c, J, rows: problem.m, cols: problem.n, ellipsoids };
}
