/**
 * A rounded, structured summary of a trace, for snapshot tests of what the solvers record. Raw floats
 * differ in their last bits between machines and refactorings; a summary rounds
 * every number to a fixed number of decimals (default 6), turns −0 into 0, and keeps
 * each event's own scalar quantities (angle, λ, ρ, α, accepted, …) and 3-vectors
 * (axis, effector vector, …) while leaving out θ copies and big matrices (J, r),
 * whose sizes it lists instead.
 */
import type { Trace, TraceEventBase } from '../../src/trace/trace';

/** A trace whose events need only the base fields (a test may build a partial one by hand). */
type SummarisableEvent = Omit<TraceEventBase, 'type'> & { readonly type: string };
type SummarisableTrace = Omit<Trace, 'events'> & { readonly events: readonly SummarisableEvent[] };

export interface SummaryOptions {
  /** Decimals kept in every number (default 6). */
  readonly digits?: number;
}

export interface EventSummary {
  readonly type: string;
  readonly iteration: number;
  readonly error: number;
  readonly endsIteration: boolean;
  /** The event's own fields: rounded numbers, strings, booleans, short vectors; sizes of long arrays as "[n]" or "[r×c]". */
  readonly fields: Record<string, unknown>;
}

export interface TraceSummary {
  readonly solver: string;
  readonly status: string;
  readonly iterations: number;
  readonly eventCount: number;
  /** Number of events of each type, keys sorted. */
  readonly eventTypes: Record<string, number>;
  readonly options: Record<string, unknown>;
  readonly dofNames: string[];
  readonly effectorNames: string[];
  readonly targets: number[][];
  /** The error at the end of each iteration (index 0: the start). */
  readonly errorPerIteration: number[];
  readonly finalError: number;
  readonly finalTheta: number[];
  readonly finalEffectors: number[][];
  readonly events: EventSummary[];
}

const BASE_FIELDS = new Set(['type', 'iteration', 'theta', 'effectors', 'error', 'endsIteration']);

/** x rounded to `digits` decimals, with −0 and non-finite values made printable. */
export function roundTo(x: number, digits: number): number | string {
  if (Number.isNaN(x)) return 'NaN';
  if (!Number.isFinite(x)) return x > 0 ? 'Infinity' : '-Infinity';
  const f = 10 ** digits;
  const r = Math.round(x * f) / f;
  return r === 0 ? 0 : r;
}

const roundNum = (x: number, digits: number) => roundTo(x, digits) as number;

function summarizeValue(v: unknown, digits: number): unknown {
  if (typeof v === 'number') return roundTo(v, digits);
  if (typeof v === 'string' || typeof v === 'boolean' || v === null) return v;
  if (Array.isArray(v)) {
    if (v.length <= 4 && v.every((x) => typeof x === 'number')) return v.map((x) => roundTo(x, digits));
    if (v.length <= 4 && v.every((x) => typeof x === 'string' || typeof x === 'boolean')) return v;
    // A matrix as rows: its shape; a long vector: its length.
    if (v.length > 0 && v.every(Array.isArray)) return `[${v.length}×${(v[0] as unknown[]).length}]`;
    return `[${v.length}]`;
  }
  if (ArrayBuffer.isView(v)) return `[${(v as unknown as ArrayLike<number>).length}]`;
  if (typeof v === 'object' && v !== undefined) {
    const out: Record<string, unknown> = {};
    for (const key of Object.keys(v as object).sort())
      out[key] = summarizeValue((v as Record<string, unknown>)[key], digits);
    return out;
  }
  return String(v);
}

function summarizeEvent(e: SummarisableEvent, digits: number): EventSummary {
  const fields: Record<string, unknown> = {};
  const entries = Object.entries(e) as [string, unknown][];
  for (const [key, v] of entries.sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0))) {
    if (BASE_FIELDS.has(key)) continue;
    if (v === undefined) continue;
    fields[key] = summarizeValue(v, digits);
  }
  return {
    type: e.type,
    iteration: e.iteration,
    error: roundNum(e.error, digits),
    endsIteration: e.endsIteration,
    fields,
  };
}

export function summarizeTrace(trace: SummarisableTrace, options: SummaryOptions = {}): TraceSummary {
  const digits = options.digits ?? 6;
  if (!Number.isInteger(digits) || digits < 0 || digits > 15)
    throw new RangeError(`digits must be a whole number from 0 to 15, got ${digits}`);
  const counts: Record<string, number> = {};
  for (const e of trace.events) counts[e.type] = (counts[e.type] ?? 0) + 1;
  const eventTypes: Record<string, number> = {};
  for (const k of Object.keys(counts).sort()) eventTypes[k] = counts[k];
  // One error per iteration: the last event of each iteration that ends one.
  const perIteration: number[] = [];
  for (const e of trace.events) {
    if (!e.endsIteration) continue;
    perIteration[e.iteration] = roundNum(e.error, digits);
  }
  const last = trace.events[trace.events.length - 1];
  return {
    solver: trace.solver,
    status: trace.status,
    iterations: trace.iterations,
    eventCount: trace.events.length,
    eventTypes,
    options: summarizeValue(trace.options, digits) as Record<string, unknown>,
    dofNames: [...trace.dofNames],
    effectorNames: [...trace.effectorNames],
    targets: trace.targets.map((t) => t.map((x) => roundNum(x, digits))),
    errorPerIteration: Array.from(perIteration, (x) => x ?? null) as number[],
    finalError: last ? roundNum(last.error, digits) : 0,
    finalTheta: last ? last.theta.map((x) => roundNum(x, digits)) : [],
    finalEffectors: last ? last.effectors.map((p) => p.map((x) => roundNum(x, digits))) : [],
    events: trace.events.map((e) => summarizeEvent(e, digits)),
  };
}
