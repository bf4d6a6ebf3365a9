/**
 * The solvers the motion view offers: every Solver the solvers layer exports, so a
 * solver added there (GD, GN, …) appears here without a change. LM is the default.
 */
import * as solvers from '../../solvers/index';
import type { Solver, SolverState } from '../../solvers/solver';
import type { SolverKind } from '../../trace/trace';

// eslint-disable-next-line @typescript-eslint/no-explicit-any
function isSolver(x: unknown): x is Solver<any, SolverState> {
  return (
    typeof x === 'object' &&
    x !== null &&
    typeof (x as Solver).kind === 'string' &&
    typeof (x as Solver).init === 'function' &&
    typeof (x as Solver).step === 'function'
  );
}

const ORDER: SolverKind[] = ['lm', 'gn', 'gd', 'ccd', 'two-joint'];

// eslint-disable-next-line @typescript-eslint/no-explicit-any
export const MOTION_SOLVERS: readonly Solver<any, SolverState>[] = (Object.values(solvers) as unknown[])
  .filter(isSolver)
  .sort((a, b) => ORDER.indexOf(a.kind) - ORDER.indexOf(b.kind));

// eslint-disable-next-line @typescript-eslint/no-explicit-any
export function solverByKind(kind: string): Solver<any, SolverState> {
  return MOTION_SOLVERS.find((s) => s.kind === kind) ?? MOTION_SOLVERS[0];
}
