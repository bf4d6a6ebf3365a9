/**
 * A Trace is what a solver did, recorded as plain JSON-serialisable data: an ordered
 * list of events, each with copies of everything a view or a lesson draws. Playback
 * is a cursor over this list (see player.ts) and never re-solves.
 *
 * Events are finer than iterations where the method has finer steps: one per joint
 * for CCD, per trial for LM, per evaluation for a line search, per phase for the
 * two-joint method. Every event carries θ, the effector positions and the error.
 */

export type SolverKind = 'two-joint' | 'ccd' | 'gd' | 'gn' | 'lm';

/** How a solve ended. 'running' only appears on events before the last. */
export type SolveStatus = 'running' | 'converged' | 'stalled' | 'diverged' | 'max-iterations' | 'unreachable';

/** What every event has; `type` says which method-specific fields follow. */
export interface TraceEventBase {
  /** e.g. 'start', 'ccd-joint', 'gd-iteration', 'line-search', 'gn-iteration', 'lm-trial', 'two-joint-phase', 'end'. */
  readonly type: string;
  /** The iteration this event belongs to: 0 for the start, 1 for the first iteration, … */
  readonly iteration: number;
  /** θ after this event (a copy), radians and metres. */
  readonly theta: number[];
  /** World positions of the effectors after this event, one [x, y, z] each. */
  readonly effectors: [number, number, number][];
  /** ‖f(θ) − x̃‖ over all effectors after this event (the weighted residual norm). */
  readonly error: number;
  /** Whether this event is the last of its iteration (the 'iteration' granularity stops here). */
  readonly endsIteration: boolean;
}

/** Any further fields are the method's own quantities (J, r, λ, ρ, Δθ, axis, angle, …). */
export type TraceEvent = TraceEventBase & { readonly [field: string]: unknown };

export interface Trace {
  readonly version: 1;
  readonly solver: SolverKind;
  /** The options the solver ran with, after defaults were applied. */
  readonly options: Readonly<Record<string, unknown>>;
  /** Names of the moving DOFs (columns of J), and of the effectors (rows, 3 each). */
  readonly dofNames: string[];
  readonly effectorNames: string[];
  readonly targets: [number, number, number][];
  readonly events: TraceEvent[];
  readonly status: SolveStatus;
  readonly iterations: number;
}
