/**
 * The shape every IK solver has. `init(problem, θ₀, options)` allocates the whole
 * workspace once; `step(state, sink)` performs one iteration in place and, when a
 * sink is given, reports the method's events (finer than an iteration where the
 * method has finer steps). `solve` (no sink, no copies) and `record` (a Trace) are
 * built on these two calls in run.ts, so every solver gets both for free.
 */
import type { Problem } from './problem';
import type { SolveStatus, SolverKind, TraceEvent } from '../trace/trace';

export interface CommonOptions {
  /** Stop after this many iterations (default 100). */
  readonly maxIterations?: number;
  /** Converged when the error ‖f(θ) − x̃‖ falls below this distance (default 1e-6). */
  readonly tolerance?: number;
}

export interface SolverState {
  readonly problem: Problem;
  /** The full pose vector θ, changed in place by step(). */
  readonly theta: Float64Array;
  /** Effector positions f(θ), 3 per effector, kept current by step(). */
  readonly f: Float64Array;
  iteration: number;
  /** ‖f(θ) − x̃‖ (weighted) at the current θ. */
  error: number;
  status: SolveStatus;
}

/** Receives the events of a step; record() copies them into a Trace. */
export type EventSink = (event: TraceEvent) => void;

export interface Solver<O extends CommonOptions = CommonOptions, S extends SolverState = SolverState> {
  readonly kind: SolverKind;
  /** The options after defaults, for the trace and the UI. */
  defaults(options?: O): Required<O>;
  /** Options that have no default and so are absent from defaults() unless given. */
  readonly optionalOptions?: readonly string[];
  init(problem: Problem, theta0: ArrayLike<number>, options?: O): S;
  /** One iteration in place; sets state.status when the solve has ended. */
  step(state: S, sink?: EventSink): void;
}
