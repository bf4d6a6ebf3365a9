/**
 * The options gradient descent, Gauss–Newton and Levenberg–Marquardt share: their
 * defaults, their validation, and the cache that resolves an options object once.
 */
import type { CommonOptions } from './solver';
import type { FdMode } from './jacobian-fd';
import { checkMaxIterations } from './work-bounds';

export type JacobianMethod = 'geometric' | 'fd' | 'ad';

export interface IterativeOptions extends CommonOptions {
  /** How J is computed (default 'geometric'). */
  readonly jacobian?: JacobianMethod;
  /** Finite-difference step h and scheme, for jacobian 'fd' (default 1e-6, 'central'). */
  readonly fdStep?: number;
  readonly fdMode?: FdMode;
  /** Stationary when ‖g‖∞ = ‖Jᵀr‖∞ falls below this at a positive error (default 1e-12). */
  readonly gradientTolerance?: number;
  /** Stalled when an accepted step has ‖Δθ‖ ≤ stepTolerance · (‖θ‖ + stepTolerance) (default 1e-12). */
  readonly stepTolerance?: number;
}

export const ITERATIVE_DEFAULTS = {
  maxIterations: 100,
  tolerance: 1e-6,
  jacobian: 'geometric' as JacobianMethod,
  fdStep: 1e-6,
  fdMode: 'central' as FdMode,
  gradientTolerance: 1e-12,
  stepTolerance: 1e-12,
};

export type ResolvedIterativeOptions = Required<IterativeOptions>;

/**
 * Wraps an options resolver so that calling it again with the same options object
 * (or none) returns the same frozen result: solve() asks for the defaults on every
 * call, and a drag calls solve() every frame. Options objects are read-only inputs;
 * a caller that mutates one between calls must pass a new object.
 */
export function lastResolved<O extends object, R extends object>(resolve: (options?: O) => R): (options?: O) => R {
  let lastIn: O | undefined,
    lastOut: R | null = null;
  return (options?: O) => {
    if (lastOut !== null && options === lastIn) return lastOut;
    const out = Object.freeze(resolve(options));
    lastIn = options;
    lastOut = out;
    return out;
  };
}

/** Checks the shared options and says which one is wrong. */
export function checkIterativeOptions(o: ResolvedIterativeOptions, solver: string): void {
  const positive = (v: number, name: string) => {
    if (!(v > 0) || !Number.isFinite(v))
      throw new RangeError(`${solver}: option ${name} must be a positive number, got ${v}`);
  };
  if (!Number.isInteger(o.maxIterations) || o.maxIterations < 0)
    throw new RangeError(`${solver}: option maxIterations must be a non-negative integer, got ${o.maxIterations}`);
  checkMaxIterations(o.maxIterations, solver);
  if (!(o.tolerance >= 0)) throw new RangeError(`${solver}: option tolerance must be ≥ 0, got ${o.tolerance}`);
  positive(o.fdStep, 'fdStep');
  if (!['geometric', 'fd', 'ad'].includes(o.jacobian))
    throw new RangeError(`${solver}: option jacobian must be 'geometric', 'fd' or 'ad', got ${String(o.jacobian)}`);
  if (!['forward', 'central'].includes(o.fdMode))
    throw new RangeError(`${solver}: option fdMode must be 'forward' or 'central', got ${String(o.fdMode)}`);
  if (!(o.gradientTolerance >= 0)) throw new RangeError(`${solver}: option gradientTolerance must be ≥ 0`);
  if (!(o.stepTolerance >= 0)) throw new RangeError(`${solver}: option stepTolerance must be ≥ 0`);
}
