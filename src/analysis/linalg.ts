/**
 * Small dense decompositions for the conditioning view: a singular value decomposition
 * by one-sided Jacobi (Hestenes) and a symmetric eigen-decomposition by cyclic Jacobi.
 * Both are exact to rounding for the tiny matrices here (J is 3m × n with n ≤ ~60) and
 * never produce NaN: a zero matrix gives zero singular values and identity vectors.
 * Matrices are row-major Float64Arrays: A[r·cols + c].
 */

export interface Svd {
  /** Singular values σ_1 ≥ σ_2 ≥ … ≥ σ_k ≥ 0, k = min(m, n). */
  readonly sigma: Float64Array;
  /** Left singular vectors, m × k row-major (column c is u_c); columns for σ = 0 are completed to an orthonormal set when k ≤ m. */
  readonly U: Float64Array;
  /** Right singular vectors, n × k row-major (column c is v_c). */
  readonly V: Float64Array;
}

const SWEEPS = 60;

/**
 * J = U Σ Vᵀ by one-sided Jacobi on the columns of J (or of Jᵀ when m < n, so the
 * rotations act on the shorter side): rotate column pairs until all are orthogonal;
 * then σ_c = ‖column c‖ and u_c = column c / σ_c.
 */
export function svd(J: ArrayLike<number>, m: number, n: number): Svd {
  if (J.length !== m * n) throw new Error(`svd: a ${m} × ${n} matrix needs ${m * n} entries, got ${J.length}`);
  if (m < n) {
    // Jᵀ = V Σ Uᵀ: decompose the transpose and swap the roles of U and V.
    const T = new Float64Array(m * n);
    for (let r = 0; r < m; r++) for (let c = 0; c < n; c++) T[c * m + r] = J[r * n + c];
    const s = svd(T, n, m);
    return { sigma: s.sigma, U: s.V, V: s.U };
  }
  // m ≥ n: W starts as J (m × n), V as I (n × n); W ← W G, V ← V G for each rotation G.
  const W = Float64Array.from(J);
  const V = new Float64Array(n * n);
  for (let c = 0; c < n; c++) V[c * n + c] = 1;
  let scale = 0;
  for (let i = 0; i < W.length; i++) scale = Math.max(scale, Math.abs(W[i]));
  const eps = 1e-15;
  for (let sweep = 0; sweep < SWEEPS; sweep++) {
    let rotated = false;
    for (let p = 0; p < n - 1; p++) {
      for (let q = p + 1; q < n; q++) {
        let alpha = 0, beta = 0, gamma = 0;
        for (let r = 0; r < m; r++) {
          const wp = W[r * n + p], wq = W[r * n + q];
          alpha += wp * wp; beta += wq * wq; gamma += wp * wq;
        }
        // Columns already orthogonal (relative to their lengths): nothing to do.
        if (gamma === 0 || Math.abs(gamma) <= eps * Math.sqrt(alpha * beta)) continue;
        rotated = true;
        // ζ = (β − α) / 2γ,  t = sign(ζ) / (|ζ| + √(1 + ζ²)),  c = 1/√(1 + t²),  s = c t
        const zeta = (beta - alpha) / (2 * gamma);
        const t = (zeta >= 0 ? 1 : -1) / (Math.abs(zeta) + Math.sqrt(1 + zeta * zeta));
        const c = 1 / Math.sqrt(1 + t * t), s = c * t;
        for (let r = 0; r < m; r++) {
          const wp = W[r * n + p], wq = W[r * n + q];
          W[r * n + p] = c * wp - s * wq; W[r * n + q] = s * wp + c * wq;
        }
        for (let r = 0; r < n; r++) {
          const vp = V[r * n + p], vq = V[r * n + q];
          V[r * n + p] = c * vp - s * vq; V[r * n + q] = s * vp + c * vq;
        }
      }
    }
    if (!rotated) break;
  }
  // σ_c = ‖W_c‖; sort descending and carry U and V's columns along.
  const norms = new Float64Array(n);
  for (let c = 0; c < n; c++) {
    let s2 = 0;
    for (let r = 0; r < m; r++) s2 += W[r * n + c] * W[r * n + c];
    norms[c] = Math.sqrt(s2);
  }
  const order = Array.from({ length: n }, (_, c) => c).sort((x, y) => norms[y] - norms[x]);
  const sigma = new Float64Array(n);
  const U = new Float64Array(m * n);
  const Vs = new Float64Array(n * n);
  // A σ below this is rounding noise of a rank-deficient J: treat it as zero.
  const tiny = Math.max(scale, 1e-300) * 1e-13 * Math.max(m, n);
  for (let k = 0; k < n; k++) {
    const c = order[k];
    const s = norms[c] > tiny ? norms[c] : 0;
    sigma[k] = s;
    for (let r = 0; r < n; r++) Vs[r * n + k] = V[r * n + c];
    if (s > 0) for (let r = 0; r < m; r++) U[r * n + k] = W[r * n + c] / s;
  }
  completeOrthonormal(U, m, n, sigma);
  return { sigma, U, V: Vs };
}

/**
 * Fills the columns of U (m × k) whose σ is 0 with unit vectors orthogonal to the
 * others: Gram–Schmidt on the basis vector e_i with the largest residual (at least
 * 1/√m is always left, so the result is accurate, never a rounding remnant).
 */
function completeOrthonormal(U: Float64Array, m: number, k: number, sigma: Float64Array): void {
  const v = new Float64Array(m);
  const best = new Float64Array(m);
  for (let c = 0; c < k; c++) {
    if (sigma[c] > 0) continue;
    let bestLen = -1;
    for (let i = 0; i < m; i++) {
      v.fill(0);
      v[i] = 1;
      // Orthogonalise against the columns already set: those with σ > 0 and the completed ones before c.
      for (let o = 0; o < k; o++) {
        if (o === c || (sigma[o] === 0 && o > c)) continue;
        let d = 0;
        for (let r = 0; r < m; r++) d += U[r * k + o] * v[r];
        for (let r = 0; r < m; r++) v[r] -= d * U[r * k + o];
      }
      let len = 0;
      for (let r = 0; r < m; r++) len += v[r] * v[r];
      if (len > bestLen) { bestLen = len; best.set(v); }
    }
    const len = Math.sqrt(bestLen);
    for (let r = 0; r < m; r++) U[r * k + c] = best[r] / len;
  }
}

export interface SymmetricEigen {
  /** Eigenvalues, descending. */
  readonly values: Float64Array;
  /** Eigenvectors, k × k row-major: column c belongs to values[c]. */
  readonly vectors: Float64Array;
}

/** A = V Λ Vᵀ for a symmetric k × k matrix, by cyclic Jacobi rotations. */
export function symmetricEigen(A: ArrayLike<number>, k: number): SymmetricEigen {
  if (A.length !== k * k) throw new Error(`symmetricEigen: a ${k} × ${k} matrix needs ${k * k} entries, got ${A.length}`);
  const M = Float64Array.from(A);
  const V = new Float64Array(k * k);
  for (let c = 0; c < k; c++) V[c * k + c] = 1;
  for (let sweep = 0; sweep < SWEEPS; sweep++) {
    let off = 0, diag = 0;
    for (let p = 0; p < k; p++) {
      diag += M[p * k + p] * M[p * k + p];
      for (let q = p + 1; q < k; q++) off += M[p * k + q] * M[p * k + q];
    }
    if (off <= 1e-30 * Math.max(diag, 1e-300)) break;
    for (let p = 0; p < k - 1; p++) {
      for (let q = p + 1; q < k; q++) {
        const apq = M[p * k + q];
        if (apq === 0) continue;
        // θ = (a_qq − a_pp) / 2a_pq,  t = sign(θ)/(|θ| + √(1 + θ²)): the rotation that zeroes a_pq.
        const th = (M[q * k + q] - M[p * k + p]) / (2 * apq);
        const t = (th >= 0 ? 1 : -1) / (Math.abs(th) + Math.sqrt(1 + th * th));
        const c = 1 / Math.sqrt(1 + t * t), s = t * c;
        for (let r = 0; r < k; r++) {
          // M ← M G (columns p, q)
          const mp = M[r * k + p], mq = M[r * k + q];
          M[r * k + p] = c * mp - s * mq; M[r * k + q] = s * mp + c * mq;
        }
        for (let r = 0; r < k; r++) {
          // M ← Gᵀ M (rows p, q)
          const mp = M[p * k + r], mq = M[q * k + r];
          M[p * k + r] = c * mp - s * mq; M[q * k + r] = s * mp + c * mq;
        }
        for (let r = 0; r < k; r++) {
          const vp = V[r * k + p], vq = V[r * k + q];
          V[r * k + p] = c * vp - s * vq; V[r * k + q] = s * vp + c * vq;
        }
      }
    }
  }
  const order = Array.from({ length: k }, (_, c) => c).sort((x, y) => M[y * k + y] - M[x * k + x]);
  const values = new Float64Array(k);
  const vectors = new Float64Array(k * k);
  order.forEach((c, i) => {
    values[i] = M[c * k + c];
    for (let r = 0; r < k; r++) vectors[r * k + i] = V[r * k + c];
  });
  return { values, vectors };
}
