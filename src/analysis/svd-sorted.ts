/**
 * J = U Σ Vᵀ with σ sorted and both sets of singular vectors, for the conditioning view,
 * from the solvers' one-sided Jacobi SVD (src/solvers/linalg.ts: the same decomposition
 * Gauss–Newton's truncated pseudoinverse uses, so the panel's σ are the solver's σ).
 * The solvers' form is built for the pseudoinverse and leaves σ unsorted with the
 * columns w_j = σ_j u_j; this adapter sorts, normalises and completes them.
 * Matrices are row-major Float64Arrays: A[r·cols + c]. Never NaN, at any scale of J: a
 * zero matrix gives σ = 0 and orthonormal vectors.
 */
import { createSvdWorkspace, svd } from '../solvers/linalg';

export interface Svd {
  /** Singular values σ_1 ≥ σ_2 ≥ … ≥ σ_k ≥ 0, k = min(m, n); rounding noise of a rank-deficient J is 0. */
  readonly sigma: Float64Array;
  /** Left singular vectors, m × k row-major (column q is u_q). */
  readonly U: Float64Array;
  /** Right singular vectors, n × k row-major (column q is v_q). */
  readonly V: Float64Array;
}

/**
 * The SVD of an m × n J. The solvers' svd orthogonalises the narrower side:
 *   m ≥ n:  J  = W Vᵀ, W's column c = σ_c u_c   → u = W_c / σ_c,  v = V_c;
 *   m < n:  Jᵀ = W Vᵀ, so J = V Wᵀ               → u = V_c,        v = W_c / σ_c.
 * Where σ_c = 0 the normalised side has no direction; it is completed to an
 * orthonormal set, so U and V stay orthonormal for any J.
 */
export function sortedSvd(J: ArrayLike<number>, m: number, n: number): Svd {
  if (!Number.isInteger(m) || !Number.isInteger(n) || m < 1 || n < 1)
    throw new Error(`sortedSvd: a matrix needs at least 1 × 1 entries, got ${m} × ${n}`);
  if (J.length !== m * n) throw new Error(`sortedSvd: a ${m} × ${n} matrix needs ${m * n} entries, got ${J.length}`);
  let scale = 0;
  for (let i = 0; i < J.length; i++) scale = Math.max(scale, Math.abs(J[i]));
  // Decompose J / max|J|, then σ = scale · σ(J / scale): the Jacobi sweeps square the
  // entries, which would underflow (|J| ~ 1e−160) or overflow (1e+160) otherwise.
  const A = new Float64Array(m * n);
  if (scale > 0) for (let i = 0; i < A.length; i++) A[i] = J[i] / scale;
  const ws = svd(createSvdWorkspace(m, n), A, m, n);
  const { W, V: R, s, k } = ws;
  const tall = m >= n;
  const len = tall ? m : n;
  // A σ below this (of J / scale) is rounding noise of a rank-deficient J: treat it as zero.
  const tiny = 1e-13 * Math.max(m, n);
  const order = Array.from({ length: k }, (_, c) => c).sort((x, y) => s[y] - s[x]);
  const sigma = new Float64Array(k);
  // The normalised side (len × k) and the rotation side (k × k), in σ's order.
  const N = new Float64Array(len * k);
  const Rs = new Float64Array(k * k);
  for (let q = 0; q < k; q++) {
    const c = order[q];
    const sq = s[c] > tiny ? s[c] : 0;
    sigma[q] = sq * scale;
    for (let r = 0; r < k; r++) Rs[r * k + q] = R[r * k + c];
    if (sq > 0) for (let r = 0; r < len; r++) N[r * k + q] = W[r * k + c] / sq;
  }
  completeOrthonormal(N, len, k, sigma);
  return tall ? { sigma, U: N, V: Rs } : { sigma, U: Rs, V: N };
}

/**
 * Fills the columns of Q (rows × k) whose σ is 0 with unit vectors orthogonal to the
 * others: Gram–Schmidt on the basis vector e_i with the largest residual (at least
 * 1/√rows is always left, so the result is accurate, never a rounding remnant).
 */
function completeOrthonormal(Q: Float64Array, rows: number, k: number, sigma: Float64Array): void {
  const v = new Float64Array(rows);
  const best = new Float64Array(rows);
  for (let c = 0; c < k; c++) {
    if (sigma[c] > 0) continue;
    let bestLen = -1;
    for (let i = 0; i < rows; i++) {
      v.fill(0);
      v[i] = 1;
      // Orthogonalise against the columns already set: those with σ > 0 and the completed ones before c.
      for (let o = 0; o < k; o++) {
        if (o === c || (sigma[o] === 0 && o > c)) continue;
        // v ← v − (q_o · v) q_o
        let d = 0;
        for (let r = 0; r < rows; r++) d += Q[r * k + o] * v[r];
        for (let r = 0; r < rows; r++) v[r] -= d * Q[r * k + o];
      }
      let len = 0;
      for (let r = 0; r < rows; r++) len += v[r] * v[r];
      if (len > bestLen) {
        bestLen = len;
        best.set(v);
      }
    }
    const len = Math.sqrt(bestLen);
    for (let r = 0; r < rows; r++) Q[r * k + c] = best[r] / len;
  }
}
