/**
 * The solvers the page can run, read from the solvers layer's registry
 * (src/solvers/registry.ts: kind → solver, defaults, reset, capabilities), so a
 * solver added there is offered in the page's menu without a UI change.
 */
import { getSolver as registryEntry, listSolvers, unsupportedReason } from '../../solvers/registry';
import type { Problem } from '../../solvers/problem';
import type { Solver } from '../../solvers/solver';
import type { SolverKind } from '../../trace/trace';
import { methodLabels } from '../../explain/method-colors';

type AnySolver = Solver<Record<string, unknown>>;

/** Every solver kind, in the registry's (the lecture's) order. */
export function availableSolvers(): SolverKind[] {
  return listSolvers().map((e) => e.kind);
}

export interface SolverChoice {
  readonly kind: SolverKind;
  readonly title: string;
  readonly description: string;
  /** Why this solver cannot take the problem, or null if it can. */
  readonly unsupported: string | null;
}

/** The menu for a problem: every solver with a reason where it cannot solve this one. */
export function solverChoices(problem: Problem): SolverChoice[] {
  return listSolvers().map((e) => ({
    kind: e.kind,
    title: methodLabels[e.kind],
    description: e.description,
    unsupported: unsupportedReason(e.kind, problem),
  }));
}

/** The solver object of a kind; an unknown kind throws an error that lists the known ones. */
export function solverOfKind(kind: SolverKind): AnySolver {
  return registryEntry(kind).solver as AnySolver;
}
