/**
 * Levenberg–Marquardt's fast path (one effector, D = I, no limits, geometric J): the
 * damped step from the 3 × 3 system (ĴĴᵀ + λI) u = r, y = −Ĵᵀu.
 */
import type { LmState } from './lm-workspace';
import { evaluate } from './kinematics';
import { cholesky3, cholesky3Solve } from './linalg';

/**
 * u = (ĴĴᵀ + λI)⁻¹ r into s.u for one effector (3 × 3, λ floored at lambdaMin), by an
 * unrolled Cholesky factorisation; a pivot that is not positive and finite (only from
 * non-finite input) leaves u = 0, so the step is Δθ = 0.
 */
export function dampedU3(s: LmState, lambda: number): void {
  const { gram: G, u, r } = s;
  const lam = lambda > s.lambdaMin ? lambda : s.lambdaMin;
  // The trust-region form has just solved for this λ (its last secular iteration, or the
  // Gauss–Newton step that fits): u is at hand.
  if (lam === s.uLambda) return;
  // (ĴĴᵀ + λI) = L Lᵀ; a failed factorisation (not positive and finite) leaves u = 0
  if (cholesky3(G, lam, s.fac)) {
    cholesky3Solve(s.fac, r, u);
    s.uLambda = lam;
  } else {
    u.fill(0);
    s.uLambda = Number.NaN;
  }
}

/**
 * The damped trial on the fast path (s.fused: D = I, nothing frozen, no bound to clip),
 * all in one pass over the columns after a 3 × 3 Cholesky solve:
 *   u = (ĴĴᵀ + λI)⁻¹ r,   Δθ = y = −Ĵᵀ u,   θ_trial = θ + Δθ,   JΔθ,
 * then f(θ_trial). Returns ‖Δθ‖² (= ‖DΔθ‖², D = I) and leaves ‖θ_trial‖² over the
 * moving DOFs in s.thetaTrial2 for the small-step test of an accepted trial. The same
 * arithmetic, in the same order, as solveDamped, projectStep and stepNormAndJd (y is
 * not stored: only the trust-region form reads it).
 */
export function dampedTrialFast(s: LmState, lambda: number): number {
  const { u, J, Jd, dTheta, theta, thetaTrial } = s;
  const { n, dofs } = s.problem;
  dampedU3(s, lambda);
  const u0 = u[0],
    u1 = u[1],
    u2 = u[2];
  thetaTrial.set(theta);
  let mu2 = 0,
    jd0 = 0,
    jd1 = 0,
    jd2 = 0,
    tt2 = 0;
  for (let c = 0; c < n; c++) {
    // Δθ = y = −Ĵᵀ u with Ĵ = J (a failed factorisation leaves u = 0, so Δθ = 0)
    const j0 = J[c],
      j1 = J[n + c],
      j2 = J[2 * n + c];
    const v = -(j0 * u0 + j1 * u1 + j2 * u2);
    const k = dofs[c];
    const t0 = theta[k];
    const t = t0 + (Number.isFinite(v) ? v : 0);
    thetaTrial[k] = t;
    const d = t - t0;
    dTheta[c] = d;
    mu2 += d * d;
    // JΔθ
    jd0 += j0 * d;
    jd1 += j1 * d;
    jd2 += j2 * d;
    tt2 += t * t;
  }
  Jd[0] = jd0;
  Jd[1] = jd1;
  Jd[2] = jd2;
  s.thetaTrial2 = tt2;
  s.clipped = false;
  s.errorTrial = evaluate(s.ev, thetaTrial, s.fTrial, s.rTrial);
  s.fkCurrent = false;
  return mu2;
}
