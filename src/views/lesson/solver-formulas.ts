/**
 * The formula panel's solver formulas beyond the playground's update rows (describeEvent):
 *  - `newton`: Newton's method on F = ½‖r‖² at the pose shown, ∇F = Jᵀr and
 *    ∇²F = JᵀJ + Σ r_k ∇²r_k, beside the Gauss–Newton step that drops the second term;
 *  - `lm-trust-region`: an LM trial as the constrained model ‖DΔθ‖ ≤ μ beside the damped
 *    normal equations, with μ, ‖DΔθ‖, λ, ρ and the next radius.
 * Null for any other formula or event, where the panel keeps the update rows.
 */
import type { Problem } from '../../solvers/problem';
import type { Trace, TraceEvent } from '../../trace/trace';
import { newtonRows, newtonTerms } from '../../explain/newton';
import { trustRegionRows } from '../../explain/trust-region';
import type { FormulaRow } from '../../explain/tex';
import { t } from '../../i18n';

export interface SolverFormula {
  readonly explain: string;
  readonly rows: FormulaRow[];
}

export function solverFormula(
  formula: string,
  solve: Trace,
  e: TraceEvent,
  problem: Problem,
  mark: (key: string, tex: string) => string,
): SolverFormula | null {
  if (formula === 'newton') {
    return {
      explain: t().lesson.formulas.newtonExplain,
      rows: newtonRows(newtonTerms(problem, e.theta), mark),
    };
  }
  if (formula === 'lm-trust-region' && e.type === 'lm-trial') {
    return {
      explain: t().lesson.formulas.trustRegionExplain,
      rows: trustRegionRows(e, solve.options, mark),
    };
  }
  return null;
}
