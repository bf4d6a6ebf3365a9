/**
 * The race: several solvers on the same problem, start pose and target, each recorded
 * as a Trace, then aligned on one shared axis so one scrubber moves them all:
 *  - 'iteration': the solver's own iterations (a CCD sweep, a GD/GN step, an LM iteration);
 *  - 'jacobian': Jacobian evaluations;  - 'function': function evaluations f(θ)
 * (counted per event, see evaluations.ts).
 *
 *   const race = runRace(problem, theta0, [{ kind: 'lm', solver: lm, options }, …]);
 *   const at = raceCursor(race, 'function', x);  // event index per entry at x
 */
import type { Problem } from '../solvers/problem';
import { record } from '../solvers/run';
import type { CommonOptions, Solver, SolverState } from '../solvers/solver';
import type { SolveStatus, SolverKind, Trace } from '../trace/trace';
import { countEvaluations, type EvaluationCounts } from './evaluations';
import type { ResetFn } from './basin';

export type AlignMeasure = 'iteration' | 'jacobian' | 'function';
export const ALIGN_MEASURES: readonly AlignMeasure[] = ['iteration', 'jacobian', 'function'];

export interface RaceContestant {
  readonly kind: SolverKind;
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  readonly solver: Solver<any, SolverState>;
  readonly options?: CommonOptions & Record<string, unknown>;
  /** The registry's reset, so batch solves reuse one workspace (optional). */
  readonly reset?: ResetFn;
}

export interface RaceSummary {
  readonly iterations: number;
  readonly functionEvaluations: number;
  readonly jacobianEvaluations: number;
  readonly finalError: number;
  readonly status: SolveStatus;
}

export interface RaceEntry {
  readonly kind: SolverKind;
  readonly trace: Trace;
  readonly counts: EvaluationCounts;
  readonly summary: RaceSummary;
}

export interface Race {
  readonly entries: RaceEntry[];
}

/** Wraps an already recorded trace as a race entry (the worker and tests use this too). */
export function raceEntry(trace: Trace): RaceEntry {
  if (trace.events.length === 0) throw new Error(`raceEntry: the ${trace.solver} trace has no events`);
  const counts = countEvaluations(trace);
  const last = trace.events.length - 1;
  return {
    kind: trace.solver,
    trace,
    counts,
    summary: {
      iterations: trace.iterations,
      functionEvaluations: counts.functionEvaluations[last],
      jacobianEvaluations: counts.jacobianEvaluations[last],
      finalError: trace.events[last].error,
      status: trace.status,
    },
  };
}

/** Records every contestant from the same θ₀ on the same problem (targets as they are now). */
export function runRace(problem: Problem, theta0: ArrayLike<number>, contestants: readonly RaceContestant[]): Race {
  return { entries: contestants.map((c) => raceEntry(record(c.solver, problem, theta0, c.options))) };
}

/** The measure's value after each event of an entry (non-decreasing). */
export function measureOf(entry: RaceEntry, measure: AlignMeasure): Int32Array {
  return measure === 'iteration'
    ? entry.counts.iteration
    : measure === 'jacobian'
      ? entry.counts.jacobianEvaluations
      : entry.counts.functionEvaluations;
}

/** The largest value of the measure over all entries: the scrubber runs 0 … extent. */
export function raceExtent(race: Race, measure: AlignMeasure): number {
  let max = 0;
  for (const e of race.entries) {
    const m = measureOf(e, measure);
    if (m.length) max = Math.max(max, m[m.length - 1]);
  }
  return max;
}

/** The index of the last event with measure ≤ x (0 when none is: the start). */
export function eventAt(entry: RaceEntry, measure: AlignMeasure, x: number): number {
  const m = measureOf(entry, measure);
  // Binary search for the last k with m[k] ≤ x.
  let lo = 0,
    hi = m.length - 1,
    best = 0;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (m[mid] <= x) {
      best = mid;
      lo = mid + 1;
    } else hi = mid - 1;
  }
  return best;
}

/** The event index of every entry at the shared position x. */
export function raceCursor(
  race: Race,
  measure: AlignMeasure,
  x: number,
  out = new Int32Array(race.entries.length),
): Int32Array {
  race.entries.forEach((e, i) => (out[i] = eventAt(e, measure, x)));
  return out;
}

export interface RaceSeries {
  /** 0 … extent. */
  readonly x: number[];
  /** Per entry, the error at each x; null after that entry has finished (its curve ends there). */
  readonly errors: (number | null)[][];
}

/** Error against the measure for every entry on one shared x axis (for one log plot). */
export function raceSeries(race: Race, measure: AlignMeasure): RaceSeries {
  const extent = raceExtent(race, measure);
  const x = Array.from({ length: extent + 1 }, (_, i) => i);
  const errors = race.entries.map((e) => {
    const m = measureOf(e, measure);
    const end = m.length ? m[m.length - 1] : 0;
    return x.map((xi) => (xi > end ? null : e.trace.events[eventAt(e, measure, xi)].error));
  });
  return { x, errors };
}
