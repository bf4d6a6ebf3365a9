/**
 * Every solver by its SolverKind, for the CLI, the page and the lessons: the Solver
 * object, its option defaults, what it can solve, and a one-line description. The
 * page's solver menu and `kinelab solve --solver` both read this list, so a solver
 * added here appears in both.
 */
import type { Solver, SolverState } from './solver';
import type { Problem } from './problem';
import type { SolverKind } from '../trace/trace';
import { twoJoint } from './two-joint';
import { ccd } from './ccd';
import { gd } from './gd';
import { gn } from './gn';
import { lm } from './lm';

export interface SolverEntry {
  readonly kind: SolverKind;
  /** A human name for menus and legends. */
  readonly label: string;
  readonly description: string;
  // The registry holds solvers of different option types; callers pass each its own options.
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  readonly solver: Solver<any, SolverState>;
  /** Starts a used state again from θ₀ (same problem, current targets) without allocating. */
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  readonly reset: (state: any, theta0: ArrayLike<number>) => SolverState;
  /** The options after defaults (a fresh object each call). */
  defaults(): Record<string, unknown>;
  /** Whether it solves several effectors jointly. */
  readonly multipleEffectors: boolean;
  /** Whether it takes a base that is not an ancestor of the effectors (pinned base, the root follows). */
  readonly pinnedBase: boolean;
  /** Whether it moves translation DOFs (stretchable bones) when the problem includes them. */
  readonly translations: boolean;
}

export const SOLVER_KINDS: readonly SolverKind[] = ['two-joint', 'ccd', 'gd', 'gn', 'lm'];

const entries: Record<SolverKind, SolverEntry> = {
  'two-joint': {
    kind: 'two-joint',
    label: 'Two-joint (analytic)',
    solver: twoJoint,
    reset: twoJoint.reset,
    description: 'Law of cosines at the middle joint, align the base joint, twist toward a pole: exact in one step.',
    defaults: () => ({ ...twoJoint.defaults() }),
    multipleEffectors: false,
    pinnedBase: false,
    translations: false,
  },
  ccd: {
    kind: 'ccd',
    label: 'CCD',
    solver: ccd,
    reset: ccd.reset,
    description: 'Cyclic coordinate descent: turn one joint at a time so the effector vector points at the target.',
    defaults: () => ({ ...ccd.defaults() }),
    multipleEffectors: true,
    pinnedBase: true,
    translations: false,
  },
  gd: {
    kind: 'gd',
    label: 'Gradient descent',
    solver: gd,
    reset: gd.reset,
    description: 'Δθ = −α Jᵀ r, with a fixed α or a backtracking (Armijo) line search.',
    defaults: () => ({ ...gd.defaults() }),
    multipleEffectors: true,
    pinnedBase: true,
    translations: true,
  },
  gn: {
    kind: 'gn',
    label: 'Gauss–Newton',
    solver: gn,
    reset: gn.reset,
    description: 'Δθ = −J⁺ r with the left or right pseudoinverse; blows up near singular poses.',
    defaults: () => ({ ...gn.defaults() }),
    multipleEffectors: true,
    pinnedBase: true,
    translations: true,
  },
  lm: {
    kind: 'lm',
    label: 'Levenberg–Marquardt',
    solver: lm,
    reset: lm.reset,
    description: '(JᵀJ + λDᵀD) Δθ = −Jᵀ r with λ adapted from the gain ratio ρ.',
    defaults: () => ({ ...lm.defaults() }),
    multipleEffectors: true,
    pinnedBase: true,
    translations: true,
  },
};

export function isSolverKind(s: unknown): s is SolverKind {
  return typeof s === 'string' && (SOLVER_KINDS as readonly string[]).includes(s);
}

export class UnknownSolverError extends Error {
  override name = 'UnknownSolverError';
}

/** The entry for a kind; an unknown name throws an error that lists the known ones. */
export function getSolver(kind: string): SolverEntry {
  if (!isSolverKind(kind))
    throw new UnknownSolverError(`unknown solver "${kind}"; the solvers are ${SOLVER_KINDS.join(', ')}`);
  return entries[kind];
}

/** Every entry, in SOLVER_KINDS order. */
export function listSolvers(): SolverEntry[] {
  return SOLVER_KINDS.map((k) => entries[k]);
}

/**
 * Why this solver cannot take this problem, or null if it can: the checks its init
 * would make, asked up front so that a menu can grey an entry out with a reason.
 */
export function unsupportedReason(kind: SolverKind, problem: Problem): string | null {
  const e = entries[kind];
  if (!e.multipleEffectors && problem.effectors.length > 1)
    return `${e.label} solves one effector, not ${problem.effectors.length}`;
  if (!e.pinnedBase && problem.pinnedBase) return `${e.label} needs the base to be an ancestor of the effector`;
  try {
    e.solver.init(problem, new Float64Array(problem.skeleton.dofCount));
  } catch (err) {
    return (err as Error).message;
  }
  return null;
}
