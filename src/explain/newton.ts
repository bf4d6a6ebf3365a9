/**
 * Newton's method on F(θ) = ½‖r(θ)‖² and the Gauss–Newton approximation of its Hessian,
 * at one pose, for the formula panel:
 *   ∇F  = Jᵀr,
 *   ∇²F = JᵀJ + Σ_k r_k ∇²r_k,
 *   Newton:        Δθ = −(∇²F)⁻¹ ∇F,
 *   Gauss–Newton:  Δθ = −(JᵀJ)⁻¹ Jᵀr   (the second term dropped).
 * J comes from the solvers' geometric Jacobian; the second term S = Σ_k r_k ∇²r_k from
 * central differences of J, S_ij = Σ_k r_k ∂J_ki/∂θ_j. It runs once per cursor move.
 */
import type { Problem } from '../solvers/problem';
import { createGeometricJacobian, geometricJacobian } from '../solvers/jacobian';
import { createObjective, evaluateError } from '../analysis/objective';
import { palette } from './palette';
import { colored, texMatrix, textNumber, texVector, type FormulaRow } from './tex';
import { t as words } from '../i18n';

export interface NewtonTerms {
  readonly n: number;
  /** ∇F = Jᵀr (n). */
  readonly gradient: number[];
  /** JᵀJ, n × n row-major. */
  readonly gramian: number[];
  /** S = Σ_k r_k ∇²r_k, n × n row-major. */
  readonly secondOrder: number[];
  /** ∇²F = JᵀJ + S, n × n row-major. */
  readonly hessian: number[];
  /** −(∇²F)⁻¹∇F, or null when ∇²F is singular. */
  readonly newtonStep: number[] | null;
  /** −(JᵀJ)⁻¹Jᵀr, or null when JᵀJ is singular (more DOFs than residuals, or a singular J). */
  readonly gaussNewtonStep: number[] | null;
  /** ‖r‖ at the pose. */
  readonly error: number;
}

/** Central-difference step for ∂J/∂θ_j (radians): error O(h²) ≈ 1e-10, rounding ε/h ≈ 1e-11. */
const H = 1e-5;

/** J (m × n row-major) and r at θ (the full DOF vector of the skeleton). */
function linearise(problem: Problem, theta: Float64Array): { J: Float64Array; r: Float64Array; error: number } {
  const obj = createObjective(problem, theta);
  const error = evaluateError(obj, theta);
  const J = new Float64Array(problem.m * problem.n);
  geometricJacobian(createGeometricJacobian(problem), obj.ev, theta, obj.f, J);
  return { J, r: Float64Array.from(obj.r), error };
}

/** x = A⁻¹ b for a small n × n A by Gaussian elimination with partial pivoting; null when singular. */
export function solveSmall(A: readonly number[], b: readonly number[], n: number): number[] | null {
  const M = A.slice();
  const x = b.slice();
  let scale = 0;
  for (const v of M) scale = Math.max(scale, Math.abs(v));
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let i = c + 1; i < n; i++) if (Math.abs(M[i * n + c]) > Math.abs(M[p * n + c])) p = i;
    // A pivot at rounding level of the matrix's size is a singular matrix, not a huge step.
    if (!(Math.abs(M[p * n + c]) > 1e-12 * scale)) return null;
    if (p !== c) {
      for (let k = 0; k < n; k++) [M[c * n + k], M[p * n + k]] = [M[p * n + k], M[c * n + k]];
      [x[c], x[p]] = [x[p], x[c]];
    }
    for (let i = c + 1; i < n; i++) {
      const f = M[i * n + c] / M[c * n + c];
      for (let k = c; k < n; k++) M[i * n + k] -= f * M[c * n + k];
      x[i] -= f * x[c];
    }
  }
  for (let c = n - 1; c >= 0; c--) {
    let s = x[c];
    for (let k = c + 1; k < n; k++) s -= M[c * n + k] * x[k];
    x[c] = s / M[c * n + c];
  }
  return x;
}

/** ∇F, JᵀJ, Σ r_k ∇²r_k, ∇²F and both steps at θ (the skeleton's full DOF vector). */
export function newtonTerms(problem: Problem, theta: ArrayLike<number>): NewtonTerms {
  const { m, n, dofs } = problem;
  const th = Float64Array.from(theta);
  const { J, r, error } = linearise(problem, th);
  const gradient = new Array<number>(n).fill(0);
  const gramian = new Array<number>(n * n).fill(0);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < m; k++) gradient[i] += J[k * n + i] * r[k];
    for (let j = 0; j < n; j++) for (let k = 0; k < m; k++) gramian[i * n + j] += J[k * n + i] * J[k * n + j];
  }
  const secondOrder = new Array<number>(n * n).fill(0);
  for (let j = 0; j < n; j++) {
    // Column j's variable is θ[dofs[j]], entering J with its sign (see Problem.signs).
    const s = problem.signs[j] || 1;
    const d = dofs[j];
    const saved = th[d];
    th[d] = saved + s * H;
    const plus = linearise(problem, th).J;
    th[d] = saved - s * H;
    const minus = linearise(problem, th).J;
    th[d] = saved;
    // S_ij = Σ_k r_k ∂J_ki/∂θ_j
    for (let i = 0; i < n; i++) {
      let v = 0;
      for (let k = 0; k < m; k++) v += (r[k] * (plus[k * n + i] - minus[k * n + i])) / (2 * H);
      secondOrder[i * n + j] = v;
    }
  }
  // S is symmetric exactly; the differences are not quite: use its symmetric part.
  for (let i = 0; i < n; i++)
    for (let j = i + 1; j < n; j++) {
      const v = 0.5 * (secondOrder[i * n + j] + secondOrder[j * n + i]);
      secondOrder[i * n + j] = secondOrder[j * n + i] = v;
    }
  const hessian = gramian.map((v, k) => v + secondOrder[k]);
  const minusG = gradient.map((v) => -v);
  return {
    n,
    gradient,
    gramian,
    secondOrder,
    hessian,
    newtonStep: solveSmall(hessian, minusG, n),
    gaussNewtonStep: solveSmall(gramian, minusG, n),
    error,
  };
}

const J = (s: string) => colored(palette.jacobian, s);
const r = (s: string) => colored(palette.residual, s);
const d = (s: string) => colored(palette.step, s);
const mat = (a: readonly number[], n: number) => texMatrix(a, n, n, 3);
const step = (v: number[] | null) => (v ? `${d(texVector(v))}\\,\\text{rad}` : words().explain.tex.noStep);

/**
 * What the sign of ∇²F means for Newton's step, from the leading principal minors
 * (Sylvester's criterion) of a 2 × 2 Hessian; larger ones are described by their trace only.
 */
export function definiteness(h: readonly number[], n: number): string {
  const w = words().explain;
  if (n === 1) return h[0] > 0 ? w.newtonMin1 : w.newtonNoMin1;
  if (n !== 2) return w.newtonLarge;
  // det ∇²F = h₁₁h₂₂ − h₁₂h₂₁
  const det = h[0] * h[3] - h[1] * h[2];
  if (det < 0) return w.newtonIndefinite(textNumber(det, 3));
  if (h[0] > 0 && det > 0) return w.newtonDefinite;
  return w.newtonNotDefinite(textNumber(det, 3));
}

/** The formula panel's rows for Newton's method and its Gauss–Newton approximation. */
export function newtonRows(t: NewtonTerms, mark: (key: string, tex: string) => string): FormulaRow[] {
  const { n } = t;
  const JtJ = `${J('J')}^{\\mathsf T}${J('J')}`;
  const S = '\\textstyle\\sum_k r_k \\nabla^2 r_k';
  return [
    { text: words().explain.newtonRow },
    {
      key: 'gradient',
      tex: `${mark('\\nabla F', '\\nabla F')} = ${J('J')}^{\\mathsf T}${r('r')} = ${texVector(t.gradient)}`,
    },
    {
      key: 'hessian',
      tex: `${mark('\\nabla^2 F', '\\nabla^2 F')} = ${mark('J^T J', JtJ)} + ${mark('\\sum_k r_k \\nabla^2 r_k', S)}`,
    },
    { key: 'hessian-numbers', tex: `${mat(t.hessian, n)} = ${mat(t.gramian, n)} + ${mat(t.secondOrder, n)}` },
    {
      key: 'newton',
      tex: words().explain.tex.newton(`${d('\\Delta\\theta')} = -(\\nabla^2 F)^{-1}\\nabla F = ${step(t.newtonStep)}`),
    },
    {
      key: 'gauss-newton',
      tex: words().explain.tex.gaussNewton(
        `${d('\\Delta\\theta')} = -(${JtJ})^{-1}${J('J')}^{\\mathsf T}${r('r')} = ${step(t.gaussNewtonStep)}`,
      ),
    },
    { hint: true, text: definiteness(t.hessian, n) },
    { hint: true, text: words().explain.gaussNewtonDrops(textNumber(t.error, 3)) },
  ];
}
