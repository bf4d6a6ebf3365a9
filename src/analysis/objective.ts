/**
 * The objective every landscape, basin map and batch statistic is built on:
 *   f(θ)  the effector positions (3 per effector),
 *   r(θ) = W (f(θ) − x̃),   F(θ) = ½ ‖r(θ)‖²
 * evaluated with the solvers' own kinematics (src/solvers/kinematics.ts), so a pinned
 * base is honoured exactly as the solvers honour it, and F = ½ error² holds for every
 * event of a trace.
 *
 * A workspace is made once per problem (createObjective) and evaluated many times
 * with no allocation: the landscape calls it 40 000 times for a 200 × 200 grid.
 */
import type { Problem } from '../solvers/problem';
import { createEvaluator, effectorPositions, evaluateFk, residual, type Evaluator } from '../solvers/kinematics';

export class AnalysisError extends Error {
  override name = 'AnalysisError';
}

export interface Objective {
  readonly problem: Problem;
  readonly ev: Evaluator;
  /** f(θ) after the last evaluation, 3 per effector. */
  readonly f: Float64Array;
  /** r(θ) after the last evaluation. */
  readonly r: Float64Array;
}

/** theta0 fixes a pinned base's world transform (see reroot.ts); the rest pose if omitted. */
export function createObjective(problem: Problem, theta0?: ArrayLike<number>): Objective {
  const ev = createEvaluator(problem, theta0 ?? new Float64Array(problem.skeleton.dofCount));
  return { problem, ev, f: new Float64Array(problem.m), r: new Float64Array(problem.m) };
}

/** Fills obj.f and obj.r at θ and returns the weighted error ‖r‖ = ‖W (f(θ) − x̃)‖. */
export function evaluateError(obj: Objective, theta: ArrayLike<number>): number {
  evaluateFk(obj.ev, theta);
  effectorPositions(obj.ev, obj.f);
  return residual(obj.problem, obj.f, obj.r);
}

/** F(θ) = ½ ‖r(θ)‖², the objective the lecture's GD, GN and LM minimise. */
export function evaluateObjective(obj: Objective, theta: ArrayLike<number>): number {
  const e = evaluateError(obj, theta);
  return 0.5 * e * e;
}
