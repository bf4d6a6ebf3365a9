/**
 * The solvers the page can run: every Solver the solvers layer exports (an object
 * with a kind, init and step), found by kind. Reading the exports instead of a
 * hand-kept list means a solver that lands is offered without a UI change.
 */
import * as solversLayer from '../../solvers';
import type { Solver } from '../../solvers/solver';
import type { SolverKind } from '../../trace/trace';

export const SOLVER_TITLES: Record<SolverKind, string> = {
  'two-joint': 'Two-joint (analytic)',
  ccd: 'CCD',
  gd: 'Gradient descent',
  gn: 'Gauss–Newton',
  lm: 'Levenberg–Marquardt',
};

type AnySolver = Solver<Record<string, unknown>>;
const ORDER: SolverKind[] = ['lm', 'gn', 'gd', 'ccd', 'two-joint'];

const isSolver = (v: unknown): v is AnySolver =>
  !!v && typeof v === 'object' && typeof (v as AnySolver).kind === 'string' && typeof (v as AnySolver).init === 'function'
  && typeof (v as AnySolver).step === 'function' && typeof (v as AnySolver).defaults === 'function';

let table: Map<SolverKind, AnySolver> | null = null;
function registry(): Map<SolverKind, AnySolver> {
  if (table) return table;
  table = new Map();
  for (const v of Object.values(solversLayer as Record<string, unknown>)) if (isSolver(v)) table.set(v.kind, v);
  return table;
}

export function availableSolvers(): SolverKind[] {
  return ORDER.filter((k) => registry().has(k));
}

export function getSolver(kind: SolverKind): AnySolver {
  const s = registry().get(kind);
  if (!s) throw new Error(`the ${SOLVER_TITLES[kind] ?? kind} solver is not available in this build (have: ${availableSolvers().join(', ') || 'none'})`);
  return s;
}
