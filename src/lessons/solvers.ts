/**
 * The solvers a lesson can name, by kind. (src/solvers/registry.ts will own this
 * mapping; until it lands, the lessons list the solvers that exist.)
 */
import type { Solver } from '../solvers/solver';
import type { SolverKind } from '../trace/trace';
import { ccd } from '../solvers/ccd';
import { lm } from '../solvers/lm';
import { twoJoint } from '../solvers/two-joint';

const SOLVERS: Partial<Record<SolverKind, Solver>> = {
  'two-joint': twoJoint as unknown as Solver,
  ccd: ccd as unknown as Solver,
  lm: lm as unknown as Solver,
};

export function lessonSolver(kind: SolverKind): Solver | undefined {
  return SOLVERS[kind];
}
