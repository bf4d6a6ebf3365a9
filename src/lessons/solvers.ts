/** The solvers a lesson can name: src/solvers/registry.ts by kind. */
import type { Solver } from '../solvers/solver';
import type { SolverKind } from '../trace/trace';
import { getSolver, isSolverKind } from '../solvers/registry';

export function lessonSolver(kind: SolverKind): Solver | undefined {
  return isSolverKind(kind) ? (getSolver(kind).solver as Solver) : undefined;
}
