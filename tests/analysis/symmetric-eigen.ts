/**
 * A symmetric eigen-decomposition by cyclic Jacobi rotations: an independent reference
 * for the SVD in the tests (radii² of the manipulability ellipsoid are the eigenvalues
 * of J Jᵀ). Row-major k × k matrices.
 */
const SWEEPS = 60;

export interface SymmetricEigen {
  /** Eigenvalues, descending. */
  readonly values: Float64Array;
  /** Eigenvectors, k × k row-major: column c belongs to values[c]. */
  readonly vectors: Float64Array;
}

/** A = V Λ Vᵀ for a symmetric k × k matrix, by cyclic Jacobi rotations. */
export function symmetricEigen(A: ArrayLike<number>, k: number): SymmetricEigen {
  if (A.length !== k * k)
    throw new Error(`symmetricEigen: a ${k} × ${k} matrix needs ${k * k} entries, got ${A.length}`);
  const M = Float64Array.from(A);
  const V = new Float64Array(k * k);
  for (let c = 0; c < k; c++) V[c * k + c] = 1;
  for (let sweep = 0; sweep < SWEEPS; sweep++) {
    let off = 0,
      diag = 0;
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
        const c = 1 / Math.sqrt(1 + t * t),
          s = t * c;
        for (let r = 0; r < k; r++) {
          // M ← M G (columns p, q)
          const mp = M[r * k + p],
            mq = M[r * k + q];
          M[r * k + p] = c * mp - s * mq;
          M[r * k + q] = s * mp + c * mq;
        }
        for (let r = 0; r < k; r++) {
          // M ← Gᵀ M (rows p, q)
          const mp = M[p * k + r],
            mq = M[q * k + r];
          M[p * k + r] = c * mp - s * mq;
          M[q * k + r] = s * mp + c * mq;
        }
        for (let r = 0; r < k; r++) {
          const vp = V[r * k + p],
            vq = V[r * k + q];
          V[r * k + p] = c * vp - s * vq;
          V[r * k + q] = s * vp + c * vq;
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
