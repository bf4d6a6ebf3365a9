import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { seededRandom } from '../test-utils';
import { conditioning, conditioningOfSigma, manipulabilityEllipsoid, sortedSvd } from '../../src/analysis';
import { symmetricEigen } from './symmetric-eigen';
import { createSvdWorkspace, svd } from '../../src/solvers/linalg';

/** U Σ Vᵀ as a rows × cols row-major matrix. */
function recompose(U: Float64Array, sigma: Float64Array, V: Float64Array, m: number, n: number): Float64Array {
  const k = sigma.length;
  const out = new Float64Array(m * n);
  for (let r = 0; r < m; r++)
    for (let c = 0; c < n; c++) {
      let s = 0;
      for (let q = 0; q < k; q++) s += U[r * k + q] * sigma[q] * V[c * k + q];
      out[r * n + c] = s;
    }
  return out;
}

/** The planar 2-link arm's J (3 × 2): columns a_z × (x − p_i). */
function armJacobian(l1: number, l2: number, t1: number, t2: number): number[] {
  const s1 = Math.sin(t1),
    c1 = Math.cos(t1),
    s12 = Math.sin(t1 + t2),
    c12 = Math.cos(t1 + t2);
  return [-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12, 0, 0];
}

const matrix = (m: number, n: number) =>
  fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: m * n, maxLength: m * n });

describe('sortedSvd', () => {
  it('recomposes J = U Σ Vᵀ with orthonormal V and descending σ ≥ 0, tall and wide', () => {
    for (const [m, n] of [
      [3, 2],
      [2, 3],
      [6, 4],
      [3, 7],
    ] as const) {
      fc.assert(
        fc.property(matrix(m, n), (entries) => {
          const { U, sigma, V } = sortedSvd(entries, m, n);
          const k = Math.min(m, n);
          expect(sigma).toHaveLength(k);
          for (let q = 0; q + 1 < k; q++) expect(sigma[q]).toBeGreaterThanOrEqual(sigma[q + 1]);
          expect(sigma[k - 1]).toBeGreaterThanOrEqual(0);
          expect(recompose(U, sigma, V, m, n)).toBeCloseToArray(entries, 1e-11);
          for (let a = 0; a < k; a++)
            for (let b = 0; b < k; b++) {
              let d = 0;
              for (let r = 0; r < n; r++) d += V[r * k + a] * V[r * k + b];
              expect(d).toBeCloseTo(a === b ? 1 : 0, 10);
            }
        }),
        { seed: 42, numRuns: 100 },
      );
    }
  });

  it('gives σ = 0 and no NaN for a zero or rank-deficient J', () => {
    const zero = sortedSvd(new Float64Array(6), 3, 2);
    expect(Array.from(zero.sigma)).toEqual([0, 0]);
    expect(Array.from(zero.U).every(Number.isFinite)).toBe(true);
    // The stretched 2-link arm: both columns parallel, rank 1.
    const J = armJacobian(1, 1, 0.4, 0);
    const s = sortedSvd(J, 3, 2);
    expect(s.sigma[1]).toBe(0);
    expect(Array.from(s.U).every(Number.isFinite)).toBe(true);
  });
});

/** max |QᵀQ − I| of a rows × k row-major matrix. */
function orthonormalError(Q: Float64Array, rows: number, k: number): number {
  let worst = 0;
  for (let a = 0; a < k; a++)
    for (let b = 0; b < k; b++) {
      let d = 0;
      for (let r = 0; r < rows; r++) d += Q[r * k + a] * Q[r * k + b];
      worst = Math.max(worst, Math.abs(d - (a === b ? 1 : 0)));
    }
  return worst;
}

describe("sortedSvd (adapting the solvers' svd)", () => {
  it("gives the solvers' own σ (the ones Gauss–Newton uses), sorted", () => {
    fc.assert(
      fc.property(matrix(3, 5), matrix(6, 2), (wide, tall) => {
        for (const [J, m, n] of [
          [wide, 3, 5],
          [tall, 6, 2],
        ] as const) {
          const ws = svd(createSvdWorkspace(m, n), J, m, n);
          const theirs = Array.from(ws.s.subarray(0, ws.k)).sort((a, b) => b - a);
          expect(Array.from(sortedSvd(J, m, n).sigma)).toBeCloseToArray(theirs, 1e-12);
        }
      }),
      { seed: 42, numRuns: 100 },
    );
  });

  it('keeps U and V orthonormal for rank-deficient J, completing the directions of σ = 0, tall and wide', () => {
    const vec = (k: number) => fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: k, maxLength: k });
    for (const [m, n] of [
      [5, 3],
      [3, 5],
      [3, 3],
    ] as const) {
      fc.assert(
        fc.property(vec(m), vec(n), (a, b) => {
          // Rank one (or zero): J = a bᵀ.
          const J = new Float64Array(m * n);
          for (let r = 0; r < m; r++) for (let c = 0; c < n; c++) J[r * n + c] = a[r] * b[c];
          const { U, sigma, V } = sortedSvd(J, m, n);
          const k = Math.min(m, n);
          for (let q = 1; q < k; q++) expect(sigma[q]).toBe(0);
          expect(sigma[0]).toBeCloseTo(Math.hypot(...a) * Math.hypot(...b), 10);
          expect(orthonormalError(U, m, k)).toBeLessThan(1e-10);
          expect(orthonormalError(V, n, k)).toBeLessThan(1e-10);
          expect(recompose(U, sigma, V, m, n)).toBeCloseToArray(J, 1e-11);
        }),
        { seed: 42, numRuns: 100 },
      );
    }
  });

  it('scales: σ(cJ) = |c| σ(J) with the same vectors, down to 1e−160 and up to 1e+160 (no underflow in the sweeps)', () => {
    const J = [0.3, -1.2, 2.0, 0.7, -0.4, 1.1];
    const ref = sortedSvd(J, 3, 2);
    for (const c of [1e-160, 1e160, -3]) {
      const s = sortedSvd(
        J.map((v) => c * v),
        3,
        2,
      );
      expect(Array.from(s.sigma, (v) => v / Math.abs(c))).toBeCloseToArray(ref.sigma, 1e-12);
      expect(orthonormalError(s.U, 3, 2)).toBeLessThan(1e-12);
      expect(orthonormalError(s.V, 2, 2)).toBeLessThan(1e-12);
    }
  });

  it('rejects a matrix whose size does not match its entries', () => {
    expect(() => sortedSvd([1, 2, 3], 2, 2)).toThrow(/2 × 2 matrix needs 4 entries, got 3/);
    expect(() => sortedSvd([], 0, 2)).toThrow(/at least 1 × 1/);
  });
});

describe('symmetricEigen', () => {
  it('decomposes A = V Λ Vᵀ for random symmetric matrices', () => {
    fc.assert(
      fc.property(matrix(4, 4), (e) => {
        const A = new Float64Array(16);
        for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) A[r * 4 + c] = e[r * 4 + c] + e[c * 4 + r];
        const { values, vectors } = symmetricEigen(A, 4);
        const back = recompose(vectors, values, vectors, 4, 4);
        expect(back).toBeCloseToArray(A, 1e-11);
        for (let q = 0; q < 3; q++) expect(values[q]).toBeGreaterThanOrEqual(values[q + 1]);
      }),
      { seed: 42, numRuns: 100 },
    );
  });
});

describe('conditioning', () => {
  it('gives σ₁σ₂ = l₁l₂|sin θ₂| for the 2-link arm, and cond = σ₁/σ₂', () => {
    for (const t2 of [0.3, 1, 2.5, -1.2]) {
      const c = conditioning(armJacobian(1, 0.6, 0.7, t2), 3, 2);
      // det of the 2 × 2 block: l₁ l₂ sin θ₂
      expect(c.sigma[0] * c.sigma[1]).toBeCloseTo(0.6 * Math.abs(Math.sin(t2)), 12);
      expect(c.cond).toBeCloseTo(c.sigmaMax / c.sigmaMin, 10);
      expect(c.rank).toBe(2);
    }
  });
  it('reports the stretched arm as singular: σ_min = 0, cond = ∞, rank 1', () => {
    const c = conditioning(armJacobian(1, 1, 0.2, 0), 3, 2);
    expect(c.sigmaMin).toBe(0);
    expect(c.cond).toBe(Infinity);
    expect(c.rank).toBe(1);
  });
  it('gives cond = 1 for a zero J instead of 0/0', () => {
    expect(conditioning(new Float64Array(6), 3, 2).cond).toBe(1);
  });
});

describe('conditioningOfSigma', () => {
  it("gives the figures conditioning(J) gives from J's own σ", () => {
    for (const t2 of [0.3, 2.5, 0]) {
      const J = armJacobian(1, 0.6, 0.7, t2);
      const ref = conditioning(J, 3, 2);
      const c = conditioningOfSigma(Array.from(sortedSvd(J, 3, 2).sigma));
      expect(c).toEqual(ref);
    }
  });
  it('takes σ_max, σ_min and the rank from a given σ list, with ∞ for a zero σ_min and 1 for all zero', () => {
    const c = conditioningOfSigma([4, 2, 0.5]);
    expect(c.sigmaMax).toBe(4);
    expect(c.sigmaMin).toBe(0.5);
    expect(c.cond).toBeCloseTo(8, 12);
    expect(c.rank).toBe(3);
    const lost = conditioningOfSigma([3, 0]);
    expect(lost.cond).toBe(Infinity);
    expect(lost.rank).toBe(1);
    expect(conditioningOfSigma([0, 0]).cond).toBe(1);
    expect(conditioningOfSigma([]).cond).toBe(1);
  });
});

describe('manipulabilityEllipsoid', () => {
  it('has radii² = the eigenvalues of J Jᵀ and axes that are its eigenvectors (an independent check of the SVD)', () => {
    fc.assert(
      fc.property(matrix(3, 4), (J) => {
        const ell = manipulabilityEllipsoid(J, 3, 4, 0, [1, 2, 3]);
        const JJt = new Float64Array(9);
        for (let a = 0; a < 3; a++)
          for (let b = 0; b < 3; b++) {
            let s = 0;
            for (let c = 0; c < 4; c++) s += J[a * 4 + c] * J[b * 4 + c];
            JJt[a * 3 + b] = s;
          }
        const eig = symmetricEigen(JJt, 3);
        expect(ell.radii.map((r) => r * r)).toBeCloseToArray(eig.values, 1e-10);
        for (let k = 0; k < 3; k++) {
          // (J Jᵀ) a_k = r_k² a_k
          const a = ell.axes[k];
          const Ja = [0, 1, 2].map((r) => JJt[r * 3] * a[0] + JJt[r * 3 + 1] * a[1] + JJt[r * 3 + 2] * a[2]);
          expect(Ja).toBeCloseToArray(
            a.map((x) => x * ell.radii[k] ** 2),
            1e-10,
          );
          expect(Math.hypot(...a)).toBeCloseTo(1, 12);
        }
        // w² = det(J Jᵀ) = Π λ_k (compared squared: √ of a rounding-level λ is ~1e−9)
        expect(ell.manipulability ** 2).toBeCloseTo(eig.values[0] * eig.values[1] * eig.values[2], 9);
        expect(ell.centre).toEqual([1, 2, 3]);
      }),
      { seed: 42, numRuns: 200 },
    );
  });
  it('gives a 2-link arm radii σ₁σ₂ = l₁l₂|sin θ₂| in the plane, zero across it, and a right-handed frame', () => {
    const ell = manipulabilityEllipsoid(armJacobian(1, 0.5, 0.3, 1.2), 3, 2);
    expect(ell.radii[0] * ell.radii[1]).toBeCloseTo(0.5 * Math.sin(1.2), 12);
    expect(ell.radii[2]).toBe(0);
    expect(Math.abs(ell.axes[2][2])).toBeCloseTo(1, 12);
    const [a, b, c] = ell.axes;
    const cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    expect(cross).toBeCloseToArray(c, 1e-12);
  });
  it('flattens to a segment for the stretched arm, its long axis across the arm', () => {
    const ell = manipulabilityEllipsoid(armJacobian(1, 1, 0, 0), 3, 2);
    // Stretched along x: every joint moves the tip along y, with radius √(2² + 1²).
    expect(ell.radii).toBeCloseToArray([Math.sqrt(5), 0, 0], 1e-12);
    expect(Math.abs(ell.axes[0][1])).toBeCloseTo(1, 12);
  });
  it('picks the rows of the chosen effector of a stacked J', () => {
    const J = [...armJacobian(1, 1, 0.3, 0.5), ...armJacobian(2, 1, 0.1, 1.1)];
    const second = manipulabilityEllipsoid(J, 6, 2, 1);
    expect(second.radii).toBeCloseToArray(manipulabilityEllipsoid(armJacobian(2, 1, 0.1, 1.1), 3, 2).radii, 1e-12);
    expect(() => manipulabilityEllipsoid(J, 6, 2, 2)).toThrow(/no effector 2/);
  });
});

describe('conditioningAt', () => {
  it("matches the 2-link arm's hand-derived J at a pose and centres the ellipsoid on the effector", async () => {
    const { planarArm } = await import('../../src/kinematics');
    const { createProblem } = await import('../../src/solvers/problem');
    const { conditioningAt } = await import('../../src/analysis');
    const problem = createProblem({ skeleton: planarArm([1, 0.6]), effectors: [{ joint: 'end', target: [1, 1, 0] }] });
    const c = conditioningAt(problem, [0.7, 1.1]);
    expect(c.J).toBeCloseToArray(armJacobian(1, 0.6, 0.7, 1.1), 1e-12);
    expect(c.sigma[0] * c.sigma[1]).toBeCloseTo(0.6 * Math.sin(1.1), 12);
    const tip = [Math.cos(0.7) + 0.6 * Math.cos(1.8), Math.sin(0.7) + 0.6 * Math.sin(1.8), 0];
    expect(c.ellipsoids[0].centre).toBeCloseToArray(tip, 1e-12);
  });

  it("gives with one effector the σ, rank and cond(J) of conditioning(J) (read off the ellipsoid's SVD), for n below and above 3", async () => {
    const { planarArm, serialChain } = await import('../../src/kinematics');
    const { createProblem } = await import('../../src/solvers/problem');
    const { conditioningAt } = await import('../../src/analysis');
    const rand = seededRandom(5);
    for (const skeleton of [
      planarArm([1, 0.6]),
      planarArm([1, 0.8, 0.5, 0.3]),
      serialChain({ lengths: [1, 1, 1], joint: 'ball' }),
    ]) {
      const problem = createProblem({ skeleton, effectors: [{ joint: 'end', target: [1, 1, 0] }] });
      for (let k = 0; k < 10; k++) {
        const theta = Array.from({ length: skeleton.dofCount }, () => 4 * rand() - 2);
        const c = conditioningAt(problem, theta);
        const ref = conditioning(c.J, c.rows, c.cols);
        expect(c.sigma).toEqual(ref.sigma);
        expect([c.sigmaMin, c.sigmaMax, c.cond, c.rank]).toEqual([ref.sigmaMin, ref.sigmaMax, ref.cond, ref.rank]);
      }
    }
  });
});
