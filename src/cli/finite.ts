/**
 * The last line of defence of every number a command prints: the inputs are bounded
 * (bvh/limits.ts, kinematics/magnitudes.ts) so that the results stay finite, and this
 * check turns a result that is not finite anyway into a RunError that says where,
 * instead of NaN, Infinity or null in the JSON or CSV.
 */
import { RunError } from './errors';

/** The index of the first value of `values` that is not finite, or −1. */
export function firstNonFinite(values: ArrayLike<number>, from = 0, to = values.length): number {
  for (let i = from; i < to; i++) if (!Number.isFinite(values[i])) return i;
  return -1;
}

/** Throws a RunError naming `where` unless every value is finite. */
export function requireFinite(where: string, values: ArrayLike<number>, from = 0, to = values.length): void {
  const i = firstNonFinite(values, from, to);
  if (i >= 0) throw nonFiniteError(where, values[i]);
}

export function nonFiniteError(where: string, value: number): RunError {
  return new RunError(
    `${where}: the result ${value} is not a finite number, so nothing more is printed` +
      " (an input within kinelab's bounds should never lead here; please report it)",
  );
}
