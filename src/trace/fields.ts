/**
 * Reading a trace event's method-specific fields (TraceEvent's open record of
 * `unknown`: J, r, Δθ, axis, …). A trace may come from a file or an older
 * recorder, so views check a field's shape before they draw it.
 */

/** Whether a field is an array of numbers (any length; NaN and ±∞ count: the caller decides what to show). */
export const isNums = (v: unknown): v is number[] => Array.isArray(v) && v.every((x) => typeof x === 'number');
