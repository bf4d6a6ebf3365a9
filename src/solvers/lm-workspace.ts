/**
 * Levenberg–Marquardt's state: the shared iterative workspace plus λ, μ, D, the scaled
 * Jacobian Ĵ = J D⁻¹, the Gram matrix and its factor, all allocated once in init.
 */
import { localUnsupported, type ResolvedLmOptions } from './lm-options';
import type { Problem } from './problem';
import { IterativeWorkspace } from './iterative';
import { LocalRotations } from './local-rotations';

/** Levenberg–Marquardt's state: its workspace. */
export type LmState = LmWorkspace;

export class LmWorkspace extends IterativeWorkspace {
  readonly options: ResolvedLmOptions;
  lambda = 0;
  nu = 2;
  /** Trust radius (trust-region form). */
  mu = 0;
  /** ‖DΔθ‖ of the last trial. */
  stepNorm = 0;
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
  lambdaMin = 0;
  /** max_c (ĴᵀĴ)_cc, the scale of λ; −1 on the fast path until columnScale() is asked for it. */
  colScale = 0;
  trials = 0;
  secularIterations = 0;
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
  colScale0 = 0;
  jGeneration = -1;
  /** Fast path: ‖g‖∞ from the last linearisation. */
  gradInf = 0;
  /** ‖θ_trial‖² over the moving DOFs at the last fast-path trial. */
  thetaTrial2 = 0;
  /** Fast path: the (floored) λ that u = (ĴĴᵀ + λI)⁻¹ r in s.u was solved for at this linearisation, NaN when stale. */
  uLambda = Number.NaN;
  /** The ball joints stepped on SO(3) (rotations: 'local'), or null. */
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
      if (why.length)
        throw new RangeError(
          `lm: rotations 'local' needs the fast path (one effector, D = I, no finite limit on a moving DOF, no pinned base, the geometric Jacobian, more than 3 moving DOFs), but ${why.join('; ')}`,
        );
      local = new LocalRotations(problem);
    } else if (o.rotations === 'auto' && localUnsupported(problem, o, this.bounded).length === 0) {
      local = new LocalRotations(problem);
      // No ball joint to step on SO(3): the Euler path is the same steps, without the bookkeeping.
      if (local.count === 0) local = null;
    }
    this.local = local;
  }
}
