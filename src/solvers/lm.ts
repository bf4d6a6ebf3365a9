/**
 * Levenberg–Marquardt, in the lecture's notation. Each iteration solves the damped
 * normal equations
 *   (JᵀJ + λ DᵀD) Δθ = −Jᵀ r
 * for a trial step, measures it, and accepts it or damps harder, until one trial is
 * accepted (one trace event per trial).
 *
 *  - Scaling D: 'identity' (Levenberg, D = I) or 'marquardt' (D² = diag(JᵀJ), floored at
 *    1e-8 · max diag(JᵀJ) so that a column that does not move the effector, such as a
 *    twist about the bone, cannot make D singular).
 *  - Gain ratio  ρ = actual / predicted reduction,
 *      actual    = F(θ) − F(θ + Δθ),              F = ½‖r‖²
 *      predicted = L(0) − L(Δθ) = −rᵀJΔθ − ½‖JΔθ‖²   (L the Gauss–Newton model ½‖r + JΔθ‖²)
 *    both for the step actually taken (projected into the joint limits). A trial is
 *    accepted when ρ > rhoAccept (default 1e-4); so an accepted step never raises F.
 *    A projected step with predicted ≤ 0 gets ρ = −1 (rejected).
 *  - form 'damped' adapts λ from ρ:
 *      'nielsen' (default): accepted: λ ← λ · max(1/3, 1 − (2ρ − 1)³), ν ← 2;
 *                           rejected: λ ← λ ν, ν ← 2ν            (Nielsen 1999);
 *      'classic':           ρ < rhoLow: λ ← λ · lambdaUp;  ρ > rhoHigh: λ ← λ / lambdaDown
 *                           (defaults 0.25, 0.75, ×2, ÷3).
 *    The equivalent trust radius of a damped step is μ = ‖D Δθ‖.
 *  - form 'trust-region' (Moré 1978): minimise the model subject to ‖D Δθ‖ ≤ μ. The
 *    Gauss–Newton step (λ → 0) is taken if it fits; otherwise λ is found by a few
 *    safeguarded Newton iterations on the secular equation  1/μ − 1/‖DΔθ(λ)‖ = 0  until
 *    ‖DΔθ‖ is within secularTolerance (10 %) of μ. Then μ adapts from ρ:
 *    ρ < rhoLow: μ ← muShrink · min(μ, ‖DΔθ‖);  ρ > rhoHigh: μ ← max(μ, muGrow · ‖DΔθ‖).
 *    (The shrink starts from the step that failed, as in Nocedal & Wright's Algorithm 4.1:
 *    a Gauss–Newton step well inside μ would otherwise be tried again, unchanged.)
 *
 * How it is computed: with Ĵ = J D⁻¹ and y = DΔθ the system is (ĴᵀĴ + λI) y = −Ĵᵀr.
 * When J has fewer rows than columns (one effector, many joints) the equivalent
 * y = −Ĵᵀ(ĴĴᵀ + λI)⁻¹ r needs only a 3m × 3m Cholesky; otherwise the n × n one is used.
 * λ is never below 1e-12 · (largest diagonal entry of that Gram matrix), so a zero
 * row of J (a planar arm's z) cannot make the solve singular.
 *
 * Event 'lm-trial' (one per trial; θ, effectors, error are after the trial: the new
 * point when accepted, unchanged when rejected):
 *   J: number[][] (3m × n, at the iteration's θ), r: number[] (3m), g: number[] (Jᵀr),
 *   D: number[] (diagonal of D, n), lambda (λ of this trial), dTheta: number[] (the
 *   step tried, projected), predicted, actual, rho, accepted: boolean,
 *   mu (‖DΔθ‖ of this trial), radius (the bound μ the trial had to respect: in the
 *   damped form equal to mu), lambdaNext, radiusNext (after adapting), form, scaling,
 *   clipped (a joint limit cut the step), secularIterations (trust-region form),
 *   trial: the trial point { theta, effectors, error }, and on the event that ends the
 *   solve, status and reason (and nearest, the reachable point nearest the target, when unreachable).
 *
 * Option rotations: 'euler' (default, the lecture's: every DOF is stepped additively,
 * θ ← θ + Δθ, and a ball joint's columns are its Euler axes) or 'local': each ball joint
 * (its moving DOFs exactly three rotations about different principal axes, any Euler
 * order) keeps its local rotation as a quaternion and is stepped on SO(3),
 *   R_j ← exp([ω]) R_j,   ω = its three entries of Δθ, in the parent frame,
 * with the columns a × (x − p_j), a = Q_parent e_x, Q_parent e_y, Q_parent e_z
 * (local-rotations.ts). Only on the fast path (one effector, D = I, no
 * finite limit on a moving DOF, no pinned base, the geometric Jacobian, n > 3); init
 * throws a RangeError naming the condition that fails otherwise. θ's ball entries are
 * written back from the quaternions (Euler angles in the joint's order, nearest the
 * previous values) when the solve ends and, when recording, before every event; the
 * events then carry rotations: 'local', and dTheta holds ω for the ball joints. 'auto'
 * steps the balls on SO(3) when the problem and the options allow it (and the problem
 * has a ball joint), and as Euler angles otherwise, with no error (what a tool that
 * solves whatever it is given wants: kinelab solve). The
 * option is left out of the resolved options unless it is given, so that traces and
 * option lists of the default are exactly what they were.
 */
import type { EventSink } from './solver';
import type { Problem } from './problem';
import { snapshot } from './run';
import {
  acceptTrial, checkIterativeOptions, endIteration, evaluateTrial, finishConverged, finishStopped, IterativeWorkspace, isStationary,
  isStationaryOf, isTinyStep, isTinyStepOf, ITERATIVE_DEFAULTS, matrixRows, resetIterative, trialPoint, updateJacobian, lastResolved, type IterativeOptions, type IterativeState, type ResettableSolver, outcomeFields } from './iterative';
import { freezeAtLimits } from './limits';
import { evaluate } from './kinematics';
import { geometricJacobianGram, maxColumnNorm2 } from './jacobian';
import { cholesky3, cholesky3Solve, choleskyFactor, choleskySolve, dot, gramAAt, gramAtA, matTVec, matVec, maxDiag, norm } from './linalg';
import { acceptRotations, evaluateLocal, evaluateLocalFk, localJacobianGram, LocalRotations, quatsFromTheta, rotationsNorm2, stepRotation, writeEuler } from './local-rotations';

/** How ball joints are stepped: 'euler' (θ ← θ + Δθ on their angles), 'local' (R_j ← exp([ω]) R_j) or 'auto' (local where possible). */
export type LmRotations = 'euler' | 'local' | 'auto';
export const LM_ROTATIONS: readonly LmRotations[] = ['euler', 'local', 'auto'];
/** The two forms: λ adapted from ρ ('damped'), or the trust radius μ adapted from ρ ('trust-region'). */
export type LmForm = 'damped' | 'trust-region';
export const LM_FORMS: readonly LmForm[] = ['damped', 'trust-region'];

export interface LmOptions extends IterativeOptions {
  /** Initial λ, or 'auto': τ · max_c (ĴᵀĴ)_cc (Nielsen's choice). Default 'auto'. */
  readonly lambda0?: number | 'auto';
  /** τ for lambda0 'auto' (default 1e-3). */
  readonly tau?: number;
  readonly scaling?: 'identity' | 'marquardt';
  readonly form?: LmForm;
  readonly update?: 'nielsen' | 'classic';
  /** Reject a trial when ρ ≤ rhoAccept (default 1e-4; must be ≥ 0). */
  readonly rhoAccept?: number;
  readonly rhoLow?: number;
  readonly rhoHigh?: number;
  /** Classic update factors (default ×2 and ÷3). */
  readonly lambdaUp?: number;
  readonly lambdaDown?: number;
  /** Initial trust radius μ (trust-region form), or 'auto': ‖r(θ₀)‖. */
  readonly mu0?: number | 'auto';
  readonly muShrink?: number;
  readonly muGrow?: number;
  /** Trials allowed in one iteration before the solve is called stalled (default 40). */
  readonly maxTrials?: number;
  readonly secularTolerance?: number;
  readonly maxSecularIterations?: number;
  /** 'euler' (default) or 'local': ball joints stepped on SO(3) (fast path only; see the header). */
  readonly rotations?: LmRotations;
}

/** The options after defaults; rotations is present only when it was given (see the header). */
export type ResolvedLmOptions = Required<Omit<LmOptions, 'rotations'>> & { readonly rotations?: LmRotations };

export const LM_DEFAULTS: Required<Omit<LmOptions, 'rotations'>> = {
  ...ITERATIVE_DEFAULTS,
  lambda0: 'auto', tau: 1e-3, scaling: 'identity', form: 'damped', update: 'nielsen',
  rhoAccept: 1e-4, rhoLow: 0.25, rhoHigh: 0.75, lambdaUp: 2, lambdaDown: 3,
  mu0: 'auto', muShrink: 0.25, muGrow: 2, maxTrials: 40, secularTolerance: 0.1, maxSecularIterations: 10,
};

export interface LmState extends IterativeState {
  readonly options: ResolvedLmOptions;
  lambda: number;
  nu: number;
  /** Trust radius (trust-region form). */
  mu: number;
  /** ‖DΔθ‖ of the last trial. */
  stepNorm: number;
  /** Diagonal of D, n. */
  readonly D: Float64Array;
  /** Ĵ = J D⁻¹ with frozen columns zeroed, 3m × n. */
  readonly Js: Float64Array;
  /** ĝ = Ĵᵀ r, n. */
  readonly gs: Float64Array;
  /** True when the 3m × 3m form is used (3m < n). */
  readonly wide: boolean;
  /** The Gram matrix ĴĴᵀ (wide) or ĴᵀĴ, its damped copy and factor, and solve vectors. */
  readonly gram: Float64Array;
  readonly fac: Float64Array;
  readonly u: Float64Array;
  readonly w: Float64Array;
  readonly y: Float64Array;
  readonly Jd: Float64Array;
  lambdaMin: number;
  /** max_c (ĴᵀĴ)_cc, the scale of λ; −1 on the fast path until columnScale() is asked for it. */
  colScale: number;
  /**
   * The fast path: one effector, 3 < n, the geometric J, D = I and no finite joint
   * limit on a moving DOF (so no column is ever frozen and Ĵ = J). J, g and ĴĴᵀ then
   * come from one pass (geometricJacobianGram), and J and ĴĴᵀ at the start point are
   * kept for the next reset to the same θ₀ (the start cache of iterative.ts).
   */
  readonly fused: boolean;
  /** J, ĴĴᵀ and max_c ‖J_c‖² at the start point of start generation jGeneration (fast path only). */
  readonly J0: Float64Array;
  readonly gram0: Float64Array;
  colScale0: number;
  jGeneration: number;
  /** Fast path: ‖g‖∞ from the last linearisation. */
  gradInf: number;
  /** ‖θ_trial‖² over the moving DOFs at the last fast-path trial. */
  thetaTrial2: number;
  /** Fast path: the (floored) λ that u = (ĴĴᵀ + λI)⁻¹ r in s.u was solved for at this linearisation, NaN when stale. */
  uLambda: number;
  trials: number;
  secularIterations: number;
  /** The ball joints stepped on SO(3) (rotations: 'local'), or null. */
  readonly local: LocalRotations | null;
}

const resolve = lastResolved(function resolveOptions(options?: LmOptions): ResolvedLmOptions {
  const o: ResolvedLmOptions = { ...LM_DEFAULTS, ...options };
  checkIterativeOptions(o, 'lm');
  const pos = (v: number, name: string) => { if (!(v > 0) || !Number.isFinite(v)) throw new RangeError(`lm: option ${name} must be a positive number, got ${v}`); };
  if (o.lambda0 !== 'auto') { if (!(o.lambda0 >= 0) || !Number.isFinite(o.lambda0)) throw new RangeError(`lm: option lambda0 must be ≥ 0 or 'auto', got ${o.lambda0}`); }
  if (o.mu0 !== 'auto') pos(o.mu0, 'mu0');
  pos(o.tau, 'tau'); pos(o.lambdaDown, 'lambdaDown'); pos(o.muGrow, 'muGrow'); pos(o.secularTolerance, 'secularTolerance');
  if (!(o.lambdaUp > 1)) throw new RangeError(`lm: option lambdaUp must be > 1, got ${o.lambdaUp}`);
  if (!(o.muShrink > 0 && o.muShrink < 1)) throw new RangeError(`lm: option muShrink must be in (0, 1), got ${o.muShrink}`);
  if (!(o.rhoAccept >= 0 && o.rhoAccept < 1)) throw new RangeError(`lm: option rhoAccept must be in [0, 1), got ${o.rhoAccept}`);
  if (!(o.rhoLow >= o.rhoAccept && o.rhoLow <= o.rhoHigh && o.rhoHigh < 1)) throw new RangeError(`lm: options need rhoAccept ≤ rhoLow ≤ rhoHigh < 1, got ${o.rhoAccept}, ${o.rhoLow}, ${o.rhoHigh}`);
  if (!['identity', 'marquardt'].includes(o.scaling)) throw new RangeError(`lm: option scaling must be 'identity' or 'marquardt', got ${String(o.scaling)}`);
  if (!LM_FORMS.includes(o.form)) throw new RangeError(`lm: option form must be 'damped' or 'trust-region', got ${String(o.form)}`);
  if (!['nielsen', 'classic'].includes(o.update)) throw new RangeError(`lm: option update must be 'nielsen' or 'classic', got ${String(o.update)}`);
  if (!Number.isInteger(o.maxTrials) || o.maxTrials < 1) throw new RangeError(`lm: option maxTrials must be a positive integer, got ${o.maxTrials}`);
  if (!Number.isInteger(o.maxSecularIterations) || o.maxSecularIterations < 1) throw new RangeError(`lm: option maxSecularIterations must be a positive integer`);
  if (o.rotations !== undefined && !LM_ROTATIONS.includes(o.rotations)) throw new RangeError(`lm: option rotations must be 'euler', 'local' or 'auto', got ${String(o.rotations)}`);
  return o;
});

/**
 * After J changed: g = Jᵀr, the active set, D, Ĵ = J D⁻¹, ĝ = Ĵᵀr and the Gram
 * matrix, in one pass over the columns (the fast path of a drag computes them from
 * J while its column is at hand, not in six passes).
 */
function prepare(s: LmState): void {
  const { problem, J, D, Js, gs, g, active, r, theta } = s;
  const { m, n, dofs, limits } = problem;
  const { dofMin, dofMax } = problem.skeleton;
  const marquardt = s.options.scaling === 'marquardt';
  if (m !== 3) {
    // g = Jᵀ r
    matTVec(g, J, m, n, r);
  }
  // D² = diag(JᵀJ) (Marquardt), floored; with D = I, D stays all ones from init.
  if (marquardt) {
    let maxCol = 0;
    for (let c = 0; c < n; c++) {
      let d2 = 0;
      for (let i = 0; i < m; i++) d2 += J[i * n + c] * J[i * n + c];
      D[c] = d2;
      if (d2 > maxCol) maxCol = d2;
    }
    const floor = maxCol > 0 ? 1e-8 * maxCol : 1;
    for (let c = 0; c < n; c++) D[c] = Math.sqrt(D[c] > floor ? D[c] : floor);
  }
  let colScale = 0;
  if (m === 3) {
    // One effector: the three rows of J and r held in registers, ĴĴᵀ summed as we go.
    const r0 = r[0], r1 = r[1], r2 = r[2];
    let G00 = 0, G01 = 0, G02 = 0, G11 = 0, G12 = 0, G22 = 0;
    for (let c = 0; c < n; c++) {
      const j0 = J[c], j1 = J[n + c], j2 = J[2 * n + c];
      // g = Jᵀ r
      const gc = j0 * r0 + j1 * r1 + j2 * r2;
      g[c] = gc;
      // Frozen (limits.ts): on a bound with the descent direction −g pointing out of the box.
      const k = dofs[c];
      const frozen = limits && ((theta[k] <= dofMin[k] && gc > 0) || (theta[k] >= dofMax[k] && gc < 0));
      active[c] = frozen ? 0 : 1;
      // Ĵ = J D⁻¹, frozen columns left out
      const sc = frozen ? 0 : marquardt ? 1 / D[c] : 1;
      const v0 = j0 * sc, v1 = j1 * sc, v2 = j2 * sc;
      Js[c] = v0; Js[n + c] = v1; Js[2 * n + c] = v2;
      const c2 = v0 * v0 + v1 * v1 + v2 * v2;
      if (c2 > colScale) colScale = c2;
      // ĝ = Ĵᵀ r
      gs[c] = v0 * r0 + v1 * r1 + v2 * r2;
      // ĴĴᵀ (3 × 3)
      G00 += v0 * v0; G01 += v0 * v1; G02 += v0 * v2; G11 += v1 * v1; G12 += v1 * v2; G22 += v2 * v2;
    }
    if (s.wide) {
      const G = s.gram;
      G[0] = G00; G[1] = G01; G[2] = G02; G[3] = G01; G[4] = G11; G[5] = G12; G[6] = G02; G[7] = G12; G[8] = G22;
    } else gramAtA(s.gram, Js, m, n);
  } else {
    freezeAtLimits(problem, theta, g, active);
    // Ĵ = J D⁻¹, frozen columns left out
    for (let c = 0; c < n; c++) {
      const k = active[c] ? 1 / D[c] : 0;
      let c2 = 0;
      for (let i = 0; i < m; i++) { const v = J[i * n + c] * k; Js[i * n + c] = v; c2 += v * v; }
      if (c2 > colScale) colScale = c2;
    }
    // ĝ = Ĵᵀ r
    for (let c = 0; c < n; c++) { let v = 0; for (let i = 0; i < m; i++) v += Js[i * n + c] * r[i]; gs[c] = v; }
    if (s.wide) gramAAt(s.gram, Js, m, n); else gramAtA(s.gram, Js, m, n);
  }
  s.colScale = colScale;
  const md = maxDiag(s.gram, s.wide ? m : n);
  s.lambdaMin = md > 0 ? 1e-12 * md : 1e-300;
}

/**
 * y = DΔθ(λ) and Δθ for damping λ (floored at lambdaMin); returns ‖y‖, or −1 if the
 * factorisation fails (only for non-finite input). Leaves the Cholesky factor in
 * s.fac and, in the wide form, u = (ĴĴᵀ + λI)⁻¹ r in s.u.
 */
function solveDamped(s: LmState, lambda: number): number {
  const { problem, gram, fac, u, y, Js, gs, D, dTheta } = s;
  const { m, n } = problem;
  const size = s.wide ? m : n;
  const lam = lambda > s.lambdaMin ? lambda : s.lambdaMin;
  for (let i = 0; i < size * size; i++) fac[i] = gram[i];
  for (let i = 0; i < size; i++) fac[i * size + i] += lam;
  if (!choleskyFactor(fac, size)) return -1;
  const identity = s.options.scaling === 'identity';
  let y2 = 0;
  if (s.wide) {
    // u = (ĴĴᵀ + λI)⁻¹ r,  y = −Ĵᵀ u
    choleskySolve(fac, size, s.r, u);
    if (m === 3) {
      const u0 = u[0], u1 = u[1], u2 = u[2];
      for (let c = 0; c < n; c++) {
        const v = -(Js[c] * u0 + Js[n + c] * u1 + Js[2 * n + c] * u2);
        y[c] = v;
        y2 += v * v;
        // Δθ = D⁻¹ y
        dTheta[c] = identity ? v : v / D[c];
      }
      return Math.sqrt(y2);
    }
    for (let c = 0; c < n; c++) { let v = 0; for (let i = 0; i < m; i++) v += Js[i * n + c] * u[i]; y[c] = -v; }
  } else {
    // (ĴᵀĴ + λI) y = −ĝ
    for (let c = 0; c < n; c++) y[c] = -gs[c];
    choleskySolve(fac, size, y, y);
  }
  // Δθ = D⁻¹ y
  for (let c = 0; c < n; c++) { const v = y[c]; y2 += v * v; dTheta[c] = identity ? v : v / D[c]; }
  return Math.sqrt(y2);
}

/** d‖y‖²/dλ at the last solveDamped (factor in s.fac). */
function dNorm2(s: LmState, lambda: number): number {
  const { problem, fac, u, w, y } = s;
  const size = s.wide ? problem.m : problem.n;
  const lam = lambda > s.lambdaMin ? lambda : s.lambdaMin;
  if (s.wide) {
    // ‖y‖² = uᵀGu, d/dλ = −2 uᵀ G (G + λI)⁻¹ u = −2 (u·u − λ u·w) with w = (G + λI)⁻¹ u
    if (size === 3) cholesky3Solve(fac, u, w); else choleskySolve(fac, size, u, w);
    return -2 * (dot(u, u, size) - lam * dot(u, w, size));
  }
  // d‖y‖²/dλ = −2 yᵀ (H + λI)⁻¹ y
  choleskySolve(fac, size, y, w);
  return -2 * dot(y, w, size);
}

/**
 * Moré's trust-region step: λ ≥ 0 with ‖y(λ)‖ ≈ μ, or the Gauss–Newton step if it fits.
 * Returns ‖y‖ and leaves Δθ; sets s.lambda to the λ used.
 */
function solveTrustRegion(s: LmState, stepNorm: (s: LmState, lambda: number) => number = solveDamped): number {
  const mu = s.mu, sigma = s.options.secularTolerance;
  s.secularIterations = 0;
  let yn = stepNorm(s, 0);
  if (yn >= 0 && yn <= (1 + sigma) * mu) { s.lambda = 0; return yn; }
  // Bounds: φ(λ) = 1/μ − 1/‖y(λ)‖ is increasing; ‖y(λ)‖ ≤ ‖ĝ‖/λ gives hi = ‖ĝ‖/μ.
  let lo = 0, hi = norm(s.gs, s.problem.n) / mu;
  let lam = s.lambda > 0 && s.lambda < hi ? s.lambda : Math.max(1e-3 * hi, Math.sqrt(s.lambdaMin * hi));
  // The λ whose step was measured last (yn is its ‖y‖): the step taken is that one.
  let measured = lam;
  for (let it = 0; it < s.options.maxSecularIterations; it++) {
    s.secularIterations++;
    yn = stepNorm(s, lam);
    measured = lam;
    if (yn < 0) { lo = lam; lam = Math.sqrt(lo * hi) || hi; continue; }
    if (Math.abs(yn - mu) <= sigma * mu) break;
    if (yn > mu) lo = lam; else hi = lam;
    // Newton on φ: λ ← λ − φ/φ′, φ′ = (d‖y‖²/dλ) / (2‖y‖³)
    const d = dNorm2(s, lam);
    let next = d < 0 ? lam - (1 / mu - 1 / yn) * 2 * yn * yn * yn / d : NaN;
    if (!(next > lo && next < hi)) next = Math.max(1e-3 * hi, Math.sqrt(lo * hi));
    lam = next;
  }
  // Out of iterations with no step, or with one still too long: the upper bound hi always
  // fits (‖y(hi)‖ ≤ μ: hi is ‖ĝ‖/μ or a λ whose step was measured inside μ).
  if (yn < 0 || yn > (1 + sigma) * mu) { yn = stepNorm(s, hi); measured = hi; }
  s.lambda = measured;
  return yn;
}

/**
 * ‖y(λ)‖ on the fast path without forming y: with one effector (3 rows) and D = I,
 *   (ĴĴᵀ + λI) u = r,   y = −Ĵᵀu,   ‖y‖² = uᵀ(ĴĴᵀ)u,
 * all 3 × 3, so the secular iterations of the trust-region form cost nothing per column.
 * Leaves the factor in s.fac and u in s.u (for dNorm2); −1 if the factorisation fails.
 */
function wideStepNorm(s: LmState, lambda: number): number {
  const { gram: G, fac, u, r } = s;
  const lam = lambda > s.lambdaMin ? lambda : s.lambdaMin;
  if (!cholesky3(G, lam, fac)) { s.uLambda = Number.NaN; return -1; }
  cholesky3Solve(fac, r, u);
  s.uLambda = lam;
  const u0 = u[0], u1 = u[1], u2 = u[2];
  // uᵀ G u
  const q = u0 * (G[0] * u0 + G[1] * u1 + G[2] * u2) + u1 * (G[3] * u0 + G[4] * u1 + G[5] * u2) + u2 * (G[6] * u0 + G[7] * u1 + G[8] * u2);
  return Math.sqrt(q > 0 ? q : 0);
}

class LmWorkspace extends IterativeWorkspace implements LmState {
  readonly options: ResolvedLmOptions;
  lambda = 0;
  nu = 2;
  mu = 0;
  stepNorm = 0;
  readonly D: Float64Array;
  readonly Js: Float64Array;
  readonly gs: Float64Array;
  readonly wide: boolean;
  readonly gram: Float64Array;
  readonly fac: Float64Array;
  readonly u: Float64Array;
  readonly w: Float64Array;
  readonly y: Float64Array;
  readonly Jd: Float64Array;
  lambdaMin = 0;
  colScale = 0;
  trials = 0;
  secularIterations = 0;
  readonly fused: boolean;
  readonly J0: Float64Array;
  readonly gram0: Float64Array;
  colScale0 = 0;
  jGeneration = -1;
  gradInf = 0;
  thetaTrial2 = 0;
  uLambda = Number.NaN;
  readonly local: LocalRotations | null;

  constructor(problem: Problem, theta0: ArrayLike<number>, o: ResolvedLmOptions) {
    super(problem, theta0, o);
    const { m, n } = problem;
    this.options = o;
    this.wide = m < n;
    const size = this.wide ? m : n;
    this.fused = o.jacobian === 'geometric' && o.scaling === 'identity' && m === 3 && this.wide && !this.bounded;
    this.D = new Float64Array(n).fill(1);
    // On the fast path Ĵ = J and ĝ = g: the same arrays.
    this.Js = this.fused ? this.J : new Float64Array(m * n);
    this.gs = this.fused ? this.g : new Float64Array(n);
    this.gram = new Float64Array(size * size);
    this.fac = new Float64Array(size * size);
    this.u = new Float64Array(size);
    this.w = new Float64Array(Math.max(size, n));
    this.y = new Float64Array(n);
    this.Jd = new Float64Array(m);
    this.J0 = new Float64Array(this.fused ? m * n : 0);
    this.gram0 = new Float64Array(this.fused ? size * size : 0);
    let local: LocalRotations | null = null;
    if (o.rotations === 'local') {
      const why = localUnsupported(problem, o, this.bounded);
      if (why.length) throw new RangeError(`lm: rotations 'local' needs the fast path (one effector, D = I, no finite limit on a moving DOF, no pinned base, the geometric Jacobian, more than 3 moving DOFs), but ${why.join('; ')}`);
      local = new LocalRotations(problem);
    } else if (o.rotations === 'auto' && localUnsupported(problem, o, this.bounded).length === 0) {
      local = new LocalRotations(problem);
      // No ball joint to step on SO(3): the Euler path is the same steps, without the bookkeeping.
      if (local.count === 0) local = null;
    }
    this.local = local;
  }
}

/** The fast-path conditions that rotations 'local' needs and this problem and these options miss, in words. */
function localUnsupported(problem: Problem, o: ResolvedLmOptions, bounded: boolean): string[] {
  const why: string[] = [];
  if (problem.effectors.length !== 1) why.push(`the problem has ${problem.effectors.length} effectors`);
  if (o.scaling !== 'identity') why.push(`scaling is '${o.scaling}' (D = I needs 'identity')`);
  if (bounded) {
    const { dofMin, dofMax, dofs } = problem.skeleton;
    const k = Array.from(problem.dofs).find((d) => Number.isFinite(dofMin[d]) || Number.isFinite(dofMax[d]));
    why.push(`moving DOF ${k === undefined ? '?' : dofs[k].name} has a finite limit (limits can be switched off in the problem)`);
  }
  if (problem.pinnedBase) why.push(`the base "${problem.skeleton.joints[problem.base].name}" is pinned (not an ancestor of the effector)`);
  if (o.jacobian !== 'geometric') why.push(`jacobian is '${o.jacobian}' (needs 'geometric')`);
  if (!(problem.n > problem.m)) why.push(`only ${problem.n} moving DOFs for ${problem.m} residual rows`);
  return why;
}

/** J at θ and what prepare derives from it (g, D, the active set, Ĵ, ĝ, the Gram matrix, λ's floor). */
function linearise(s: LmState): void {
  s.uLambda = Number.NaN;
  if (!s.fused) {
    updateJacobian(s, false);
    prepare(s);
    return;
  }
  if (!s.fkCurrent) {
    if (s.local) evaluateLocal(s.local, s.ev, s.theta, s.local.q, s.f, s.r);
    else evaluate(s.ev, s.theta, s.f, s.r);
    s.fkCurrent = true;
  }
  // J, g = Jᵀr and ĴĴᵀ = JJᵀ in one pass; Ĵ = J, ĝ = g (D = I, nothing frozen; the same arrays).
  s.gradInf = s.local ? localJacobianGram(s.local, s.geo, s.ev, s.f, s.r, s.J, s.g, s.gram) : geometricJacobianGram(s.geo, s.ev, s.f, s.r, s.J, s.g, s.gram);
  s.colScale = -1;
  const md = maxDiag(s.gram, 3);
  s.lambdaMin = md > 0 ? 1e-12 * md : 1e-300;
}

/** max_c (ĴᵀĴ)_cc (computed from Ĵ = J on the fast path, where only λ₀ and the runaway test need it). */
function columnScale(s: LmState): number {
  if (s.colScale < 0) s.colScale = maxColumnNorm2(s.Js, s.problem.n);
  return s.colScale;
}

/** The scale of λ: max_c (ĴᵀĴ)_cc, or 1 when J vanishes. */
function lambdaScale(s: LmState): number {
  const c = columnScale(s);
  return c > 0 ? c : 1;
}

/** linearise at the start point, from the J kept for this θ₀ when there is one (fast path). */
function lineariseStart(s: LmState): void {
  s.uLambda = Number.NaN;
  if (!s.fused) { linearise(s); return; }
  if (s.jGeneration !== s.startGeneration) {
    // 'local': the axes and pivots of the ball joints' columns come from the local FK
    // (ev.fk holds the Euler FK of the start); f(θ₀) is the same point.
    if (s.local) { evaluateLocalFk(s.local, s.ev, s.theta, s.local.q); s.fkCurrent = true; }
    linearise(s);
    s.J0.set(s.J); s.gram0.set(s.gram); s.colScale0 = columnScale(s);
    s.jGeneration = s.startGeneration;
    return;
  }
  const { J, g, r } = s;
  const n = s.problem.n;
  J.set(s.J0); s.gram.set(s.gram0); s.colScale = s.colScale0;
  // g = Jᵀ r for this start's targets (Ĵ = J, ĝ = g)
  const r0 = r[0], r1 = r[1], r2 = r[2];
  let gMax = 0;
  for (let c = 0; c < n; c++) {
    const gc = J[c] * r0 + J[n + c] * r1 + J[2 * n + c] * r2;
    g[c] = gc;
    const ga = Math.abs(gc);
    if (ga > gMax) gMax = ga;
  }
  s.gradInf = gMax;
  const md = maxDiag(s.gram, 3);
  s.lambdaMin = md > 0 ? 1e-12 * md : 1e-300;
}

function init(problem: Problem, theta0: ArrayLike<number>, options?: LmOptions): LmState {
  const s = new LmWorkspace(problem, theta0, resolve(options));
  begin(s);
  return s;
}

/** J, D, λ₀ and μ₀ at the start point. */
function begin(s: LmState): void {
  const o = s.options;
  s.nu = 2; s.trials = 0; s.secularIterations = 0; s.stepNorm = 0;
  if (s.local) startRotations(s, s.local);
  if (s.status !== 'running') return;
  lineariseStart(s);
  s.lambda = o.lambda0 === 'auto' ? o.tau * lambdaScale(s) : o.lambda0;
  s.mu = o.mu0 === 'auto' ? (s.error > 0 ? s.error : 1) : o.mu0;
  if (s.fused ? isStationaryOf(s, s.gradInf) : isStationary(s)) finishStopped(s, 'the gradient Jᵀr vanishes at the start pose');
}

/**
 * The ball joints' quaternions at θ₀, from the start cache when θ₀ is the cached start
 * point; and θ_trial = θ₀, which the trials then keep equal to θ off the additive moving DOFs.
 */
function startRotations(s: LmState, lr: LocalRotations): void {
  s.thetaTrial.set(s.theta);
  if (lr.generation === s.startGeneration) lr.q.set(lr.q0);
  else {
    quatsFromTheta(lr, s.theta, lr.q);
    lr.q0.set(lr.q);
    lr.generation = s.startGeneration;
  }
  lr.dirty = false;
}

/** Restarts the state from θ₀ in its own workspace, allocating nothing (see resetIterative). */
function reset(s: LmState, theta0: ArrayLike<number>): LmState {
  resetIterative(s, theta0);
  begin(s);
  return s;
}

/** Jd = J Δθ (the model's change of r) and returns ‖DΔθ‖², in one pass over the columns for one effector. */
function stepNormAndJd(s: LmState): number {
  const { J, D, dTheta, Jd } = s;
  const { m, n } = s.problem;
  let mu2 = 0;
  if (m === 3) {
    let d0 = 0, d1 = 0, d2 = 0;
    for (let c = 0; c < n; c++) {
      const d = dTheta[c];
      const v = D[c] * d;
      mu2 += v * v;
      d0 += J[c] * d; d1 += J[n + c] * d; d2 += J[2 * n + c] * d;
    }
    Jd[0] = d0; Jd[1] = d1; Jd[2] = d2;
    return mu2;
  }
  for (let c = 0; c < n; c++) { const v = D[c] * dTheta[c]; mu2 += v * v; }
  matVec(Jd, J, m, n, dTheta);
  return mu2;
}

/**
 * u = (ĴĴᵀ + λI)⁻¹ r into s.u for one effector (3 × 3, λ floored at lambdaMin), by an
 * unrolled Cholesky factorisation; a pivot that is not positive and finite (only from
 * non-finite input) leaves u = 0, so the step is Δθ = 0.
 */
function dampedU3(s: LmState, lambda: number): void {
  const { gram: G, u, r } = s;
  const lam = lambda > s.lambdaMin ? lambda : s.lambdaMin;
  // The trust-region form has just solved for this λ (its last secular iteration, or the
  // Gauss–Newton step that fits): u is at hand.
  if (lam === s.uLambda) return;
  // (ĴĴᵀ + λI) = L Lᵀ; a failed factorisation (not positive and finite) leaves u = 0
  if (cholesky3(G, lam, s.fac)) { cholesky3Solve(s.fac, r, u); s.uLambda = lam; } else { u.fill(0); s.uLambda = Number.NaN; }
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
function dampedTrialFast(s: LmState, lambda: number): number {
  const { u, J, Jd, dTheta, theta, thetaTrial } = s;
  const { n, dofs } = s.problem;
  dampedU3(s, lambda);
  const u0 = u[0], u1 = u[1], u2 = u[2];
  thetaTrial.set(theta);
  let mu2 = 0, jd0 = 0, jd1 = 0, jd2 = 0, tt2 = 0;
  for (let c = 0; c < n; c++) {
    // Δθ = y = −Ĵᵀ u with Ĵ = J (a failed factorisation leaves u = 0, so Δθ = 0)
    const j0 = J[c], j1 = J[n + c], j2 = J[2 * n + c];
    const v = -(j0 * u0 + j1 * u1 + j2 * u2);
    const k = dofs[c];
    const t0 = theta[k];
    const t = t0 + (Number.isFinite(v) ? v : 0);
    thetaTrial[k] = t;
    const d = t - t0;
    dTheta[c] = d;
    mu2 += d * d;
    // JΔθ
    jd0 += j0 * d; jd1 += j1 * d; jd2 += j2 * d;
    tt2 += t * t;
  }
  Jd[0] = jd0; Jd[1] = jd1; Jd[2] = jd2;
  s.thetaTrial2 = tt2;
  s.clipped = false;
  s.errorTrial = evaluate(s.ev, thetaTrial, s.fTrial, s.rTrial);
  s.fkCurrent = false;
  return mu2;
}

/**
 * dampedTrialFast with the ball joints on SO(3) (rotations 'local'): the same
 *   u = (ĴĴᵀ + λI)⁻¹ r,   Δθ = −Ĵᵀ u,   JΔθ,
 * then θ_trial = θ + Δθ on the other moving DOFs and q_trial = exp(ω/2) ⊗ q on each ball
 * joint (ω its entries of Δθ), and f at (θ_trial, q_trial). Only the additive moving
 * entries of θ_trial are written: the rest already equal θ's (startRotations copies θ
 * once per start, acceptTrialLocal copies back only these entries), and the ball
 * entries are written from q_trial only when an event needs them (observeTrial), which
 * saves a copy of the whole pose per trial. Returns ‖Δθ‖² and leaves ‖θ_trial‖² (balls
 * measured by stepRotation) in s.thetaTrial2.
 */
function dampedTrialLocal(s: LmState, lr: LocalRotations, lambda: number): number {
  const { u, J, Jd, dTheta, theta, thetaTrial } = s;
  const { n, dofs } = s.problem;
  const { colFirstBall, axisCol } = lr;
  dampedU3(s, lambda);
  const u0 = u[0], u1 = u[1], u2 = u[2];
  let mu2 = 0, jd0 = 0, jd1 = 0, jd2 = 0, tt2 = 0;
  for (let c = 0; c < n; c++) {
    const b = colFirstBall[c];
    if (b >= 0) {
      // A ball's three columns c, c + 1, c + 2 (contiguous), unrolled (measured: 8.5 → 8.25 µs
      // a 10-bone solve against a nested loop over them): ω_a = Δθ = −Ĵ_cᵀ u (a failed factorisation
      // leaves u = 0, so ω = 0), ‖Δθ‖² and JΔθ, then q_trial = exp(ω/2) ⊗ q.
      const a0 = J[c], a1 = J[n + c], a2 = J[2 * n + c];
      const b0 = J[c + 1], b1 = J[n + c + 1], b2 = J[2 * n + c + 1];
      const e0 = J[c + 2], e1 = J[n + c + 2], e2 = J[2 * n + c + 2];
      const va = -(a0 * u0 + a1 * u1 + a2 * u2), vb = -(b0 * u0 + b1 * u1 + b2 * u2), ve = -(e0 * u0 + e1 * u1 + e2 * u2);
      const da = Number.isFinite(va) ? va : 0, db = Number.isFinite(vb) ? vb : 0, de = Number.isFinite(ve) ? ve : 0;
      dTheta[c] = da; dTheta[c + 1] = db; dTheta[c + 2] = de;
      mu2 += da * da + db * db + de * de;
      // JΔθ
      jd0 += a0 * da + b0 * db + e0 * de; jd1 += a1 * da + b1 * db + e1 * de; jd2 += a2 * da + b2 * db + e2 * de;
      tt2 += stepRotation(lr, b, dTheta[axisCol[3 * b]], dTheta[axisCol[3 * b + 1]], dTheta[axisCol[3 * b + 2]]);
      c += 2;
      continue;
    }
    // Δθ = y = −Ĵᵀ u with Ĵ = J, and θ_trial = θ + Δθ for a DOF that stays additive
    const j0 = J[c], j1 = J[n + c], j2 = J[2 * n + c];
    const v = -(j0 * u0 + j1 * u1 + j2 * u2);
    const k = dofs[c];
    const t0 = theta[k];
    const t = t0 + (Number.isFinite(v) ? v : 0);
    thetaTrial[k] = t;
    const d = t - t0;
    dTheta[c] = d;
    mu2 += d * d;
    jd0 += j0 * d; jd1 += j1 * d; jd2 += j2 * d;
    tt2 += t * t;
  }
  Jd[0] = jd0; Jd[1] = jd1; Jd[2] = jd2;
  s.thetaTrial2 = tt2;
  s.clipped = false;
  s.errorTrial = evaluateLocal(lr, s.ev, thetaTrial, lr.qTrial, s.fTrial, s.rTrial);
  s.fkCurrent = false;
  return mu2;
}

/**
 * acceptTrial for 'local': the trial becomes the current point, copying only what the
 * trial changed (f, r, the error and the additive moving DOFs; the ball joints' new
 * rotations come with acceptRotations). No pinned base here, so no root to follow.
 */
function acceptTrialLocal(s: LmState, lr: LocalRotations): void {
  const { theta, thetaTrial, f, r, fTrial, rTrial } = s;
  const { n, dofs } = s.problem;
  const ball = lr.colBall;
  for (let c = 0; c < n; c++) if (ball[c] === 0) { const k = dofs[c]; theta[k] = thetaTrial[k]; }
  f[0] = fTrial[0]; f[1] = fTrial[1]; f[2] = fTrial[2];
  r[0] = rTrial[0]; r[1] = rTrial[1]; r[2] = rTrial[2];
  s.error = s.errorTrial;
  s.F = 0.5 * s.error * s.error;
  s.fkCurrent = true;
  acceptRotations(lr);
}

/** ‖θ‖² over the moving DOFs at the current point, the balls measured as stepRotations does ('local'). */
function thetaNorm2Local(s: LmState, lr: LocalRotations): number {
  const { theta, problem } = s;
  let t2 = rotationsNorm2(lr);
  for (let c = 0; c < problem.n; c++) if (lr.colBall[c] === 0) { const v = theta[problem.dofs[c]]; t2 += v * v; }
  return t2;
}

/** 'local': writes θ's ball entries from the current quaternions if they moved since the last write. */
function syncTheta(s: LmState): void {
  const lr = s.local;
  if (lr && lr.dirty) { writeEuler(lr, lr.q, s.theta); lr.dirty = false; }
}

/** finishStopped, which reads θ (the reachability of the stopping point): 'local' writes θ's ball entries first. */
function stopAt(s: LmState, reason: string): void {
  syncTheta(s);
  finishStopped(s, reason);
}

/**
 * 'local', recording: θ and θ_trial as the event shows them, the ball entries written
 * from q and q_trial (θ_trial's nearest θ's, so a trial reads as a move from θ).
 */
function observeTrial(s: LmState, lr: LocalRotations): void {
  syncTheta(s);
  const { theta, thetaTrial } = s;
  for (let b = 0; b < lr.count; b++) {
    const d = lr.orderDofs[b];
    thetaTrial[d[0]] = theta[d[0]]; thetaTrial[d[1]] = theta[d[1]]; thetaTrial[d[2]] = theta[d[2]];
  }
  writeEuler(lr, lr.qTrial, thetaTrial);
}

/** λ and μ after a trial with gain ratio ρ. */
function adapt(s: LmState, rho: number, accepted: boolean): void {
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

function step(s: LmState, sink?: EventSink): void {
  if (s.status !== 'running') return;
  const { problem } = s;
  const { m, n } = problem;
  const o = s.options;
  const local = s.local;
  s.iteration++;
  for (let trial = 1; ; trial++) {
    s.trials++;
    const lambdaUsed = o.form === 'damped' ? Math.max(s.lambda, 0) : 0;
    const radius = s.mu;
    const fast = s.fused;
    let yn: number;
    if (fast) {
      // The trust-region form finds its λ with 3 × 3 algebra first (wideStepNorm), into s.lambda.
      if (o.form === 'trust-region') solveTrustRegion(s, wideStepNorm);
      const lam = o.form === 'damped' ? lambdaUsed : s.lambda;
      yn = Math.sqrt(local ? dampedTrialLocal(s, local, lam) : dampedTrialFast(s, lam));
    }
    else {
      yn = o.form === 'damped' ? solveDamped(s, lambdaUsed) : solveTrustRegion(s);
      if (yn < 0) s.dTheta.fill(0);
      evaluateTrial(s);
      // μ = ‖DΔθ‖ of the step actually tried (a joint limit can only shorten it), and JΔθ.
      yn = Math.sqrt(stepNormAndJd(s));
    }
    const lambdaTrial = o.form === 'damped' ? lambdaUsed : s.lambda;
    const clipped = s.clipped;
    s.stepNorm = yn;
    // predicted = −rᵀJΔθ − ½‖JΔθ‖² for the step taken (projected)
    const predicted = -dot(s.r, s.Jd, m) - 0.5 * dot(s.Jd, s.Jd, m);
    const Ftrial = 0.5 * s.errorTrial * s.errorTrial;
    const actual = Number.isFinite(Ftrial) ? s.F - Ftrial : -Infinity;
    const rho = predicted > 0 && Number.isFinite(actual) ? actual / predicted : -1;
    const accepted = rho > o.rhoAccept;
    adapt(s, rho, accepted);
    if (sink && local) observeTrial(s, local);
    // Copies for the event before the current point moves on.
    const extra = sink ? {
      J: matrixRows(s.J, m, n), r: Array.from(s.r), g: Array.from(s.g), D: Array.from(s.D), lambda: lambdaTrial,
      dTheta: Array.from(s.dTheta), predicted, actual: Number.isFinite(actual) ? actual : null, rho, accepted,
      mu: yn, radius: o.form === 'damped' ? yn : radius, form: o.form, scaling: o.scaling, clipped,
      secularIterations: o.form === 'trust-region' ? s.secularIterations : 0,
      trial: trialPoint(s.thetaTrial, s.fTrial, s.errorTrial),
      ...(local ? { rotations: 'local' } : {}),
    } : null;
    let ends = false;
    if (accepted) {
      if (local) acceptTrialLocal(s, local);
      else acceptTrial(s);
      ends = true;
      // Converged: J, g and the Gram matrix at the new θ would never be used.
      if (s.error <= s.tolerance) finishConverged(s);
      else {
        linearise(s);
        if (s.fused ? isStationaryOf(s, s.gradInf) : isStationary(s)) stopAt(s, 'the gradient Jᵀr vanishes at a positive error');
        else if (fast ? isTinyStepOf(s, yn, s.thetaTrial2) : isTinyStep(s)) stopAt(s, 'the accepted step ‖Δθ‖ is negligible');
      }
    } else if ((local ? isTinyStepOf(s, yn, thetaNorm2Local(s, local)) : isTinyStep(s)) && s.error > s.tolerance) {
      ends = true;
      stopAt(s, `no trial step reduces the error any more (‖Δθ‖ ≈ 0, λ = ${s.lambda.toExponential(2)})`);
    } else if (o.form === 'damped' && s.lambda > 1e16 * lambdaScale(s)) {
      ends = true;
      stopAt(s, `λ ran away (${s.lambda.toExponential(2)}): no step reduces the error`);
    } else if (trial >= o.maxTrials) {
      ends = true;
      stopAt(s, `${o.maxTrials} trials in one iteration without a reduction`);
    }
    if (ends) endIteration(s);
    // 'local': θ's ball entries are written when the solve has ended or an event shows θ.
    if (local && (sink || s.status !== 'running')) syncTheta(s);
    if (sink && extra) {
      sink(snapshot(s, 'lm-trial', {
        endsIteration: ends, ...extra, lambdaNext: s.lambda, radiusNext: o.form === 'damped' ? null : s.mu,
        ...outcomeFields(s),
      }));
    }
    if (ends) return;
  }
}

export const lm: ResettableSolver<LmOptions, LmState> = {
  kind: 'lm',
  // Required<LmOptions> by the Solver interface; rotations is absent unless given (see the header).
  defaults: (options?: LmOptions) => resolve(options) as Required<LmOptions>,
  init,
  step,
  reset,
};
