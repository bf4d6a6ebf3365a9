/**
 * Levenberg–Marquardt's adaptation: the trust-region form's λ from the secular equation
 * 1/μ − 1/‖DΔθ(λ)‖ = 0, and λ or μ adapted from the gain ratio ρ (docs/solvers/lm.md).
 */
import type { LmState } from './lm-workspace';
import { dNorm2, solveDamped } from './lm-normal';
import { cholesky3, cholesky3Solve, norm } from './linalg';

/**
 * Moré's trust-region step: λ ≥ 0 with ‖y(λ)‖ ≈ μ, or the Gauss–Newton step if it fits.
 * Returns ‖y‖ and leaves Δθ; sets s.lambda to the λ used.
 */
export function solveTrustRegion(s: LmState, stepNorm: (s: LmState, lambda: number) => number = solveDamped): number {
  const mu = s.mu,
    sigma = s.options.secularTolerance;
  s.secularIterations = 0;
  let yn = stepNorm(s, 0);
  if (yn >= 0 && yn <= (1 + sigma) * mu) {
    s.lambda = 0;
    return yn;
  }
  // Bounds: φ(λ) = 1/μ − 1/‖y(λ)‖ is increasing; ‖y(λ)‖ ≤ ‖ĝ‖/λ gives hi = ‖ĝ‖/μ.
  let lo = 0,
    hi = norm(s.gs, s.problem.n) / mu;
  let lam = s.lambda > 0 && s.lambda < hi ? s.lambda : Math.max(1e-3 * hi, Math.sqrt(s.lambdaMin * hi));
  // The λ whose step was measured last (yn is its ‖y‖): the step taken is that one.
  let measured = lam;
  for (let it = 0; it < s.options.maxSecularIterations; it++) {
    s.secularIterations++;
    yn = stepNorm(s, lam);
    measured = lam;
    if (yn < 0) {
      lo = lam;
      lam = Math.sqrt(lo * hi) || hi;
      continue;
    }
    if (Math.abs(yn - mu) <= sigma * mu) break;
    if (yn > mu) lo = lam;
    else hi = lam;
    // Newton on φ: λ ← λ − φ/φ′, φ′ = (d‖y‖²/dλ) / (2‖y‖³)
    const d = dNorm2(s, lam);
    let next = d < 0 ? lam - ((1 / mu - 1 / yn) * 2 * yn * yn * yn) / d : NaN;
    if (!(next > lo && next < hi)) next = Math.max(1e-3 * hi, Math.sqrt(lo * hi));
    lam = next;
  }
  // Out of iterations with no step, or with one still too long: the upper bound hi always
  // fits (‖y(hi)‖ ≤ μ: hi is ‖ĝ‖/μ or a λ whose step was measured inside μ).
  if (yn < 0 || yn > (1 + sigma) * mu) {
    yn = stepNorm(s, hi);
    measured = hi;
  }
  s.lambda = measured;
  return yn;
}

/**
 * ‖y(λ)‖ on the fast path without forming y: with one effector (3 rows) and D = I,
 *   (ĴĴᵀ + λI) u = r,   y = −Ĵᵀu,   ‖y‖² = uᵀ(ĴĴᵀ)u,
 * all 3 × 3, so the secular iterations of the trust-region form cost nothing per column.
 * Leaves the factor in s.fac and u in s.u (for dNorm2); −1 if the factorisation fails.
 */
export function wideStepNorm(s: LmState, lambda: number): number {
  const { gram: G, fac, u, r } = s;
  const lam = lambda > s.lambdaMin ? lambda : s.lambdaMin;
  if (!cholesky3(G, lam, fac)) {
    s.uLambda = Number.NaN;
    return -1;
  }
  cholesky3Solve(fac, r, u);
  s.uLambda = lam;
  const u0 = u[0],
    u1 = u[1],
    u2 = u[2];
  // uᵀ G u
  const q =
    u0 * (G[0] * u0 + G[1] * u1 + G[2] * u2) +
    u1 * (G[3] * u0 + G[4] * u1 + G[5] * u2) +
    u2 * (G[6] * u0 + G[7] * u1 + G[8] * u2);
  return Math.sqrt(q > 0 ? q : 0);
}

/** λ and μ after a trial with gain ratio ρ. */
export function adapt(s: LmState, rho: number, accepted: boolean): void {
  const o = s.options;
  if (o.form === 'trust-region') {
    // (written so that a NaN step norm, which no path produces, would leave μ finite)
    if (rho < o.rhoLow) s.mu = o.muShrink * (s.stepNorm < s.mu ? s.stepNorm : s.mu);
    else if (rho > o.rhoHigh) s.mu = Math.max(s.mu, o.muGrow * s.stepNorm);
    return;
  }
  if (o.update === 'nielsen') {
    if (accepted) {
      const t = 2 * rho - 1;
      s.lambda *= Math.max(1 / 3, 1 - t * t * t);
      s.nu = 2;
    } else {
      s.lambda *= s.nu;
      s.nu *= 2;
    }
  } else if (rho < o.rhoLow) s.lambda *= o.lambdaUp;
  else if (rho > o.rhoHigh) s.lambda /= o.lambdaDown;
  // λ = 0 (lambda0: 0) would never grow: restart it from the floor.
  if (!accepted && s.lambda < s.lambdaMin) s.lambda = 10 * s.lambdaMin;
}
