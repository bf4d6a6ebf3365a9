/**
 * The comparators of a step's `expect`, shared by the checks at the cursor
 * (expect.ts) and over the course of the trace (expect-course.ts): a number is
 * "within tol of it" (tol 1e-9 unless given), a list the same entry by entry,
 * true/false/text exact equality, a mapping any of below / above / atMost /
 * atLeast / near (+ tol) / equals, and a bound may name another value at the cursor.
 */
import type { Comparator } from './schema';
import type { LessonTrace } from './trace';
import { lookupValue, parseValuePath, showPath } from './values';

const DEFAULT_TOL = 1e-9;

/** A failure message, or undefined when the value at `path` satisfies the comparator. */
export function compareAt(
  trace: LessonTrace,
  cursor: number,
  path: readonly (string | number)[],
  c: Comparator,
): string | undefined {
  const got = lookupValue(trace, cursor, path);
  if (!got.found) return got.reason;
  return compareValue(trace, cursor, showPath(path), got.value, c);
}

/** The same for a value the check computed (‖Δθ‖, …), `name` in messages; a bound may name a value. */
export function compareValue(
  trace: LessonTrace,
  cursor: number,
  name: string,
  v: unknown,
  c: Comparator,
): string | undefined {
  const bound = (b: unknown, what: string): number | number[] | undefined | string => {
    if (typeof b !== 'string') return b as number | number[] | undefined;
    const p = parseValuePath(b);
    const r = p && lookupValue(trace, cursor, p);
    if (!r || !r.found) return `${what}: ${r?.reason ?? `"${b}" is not a value name`}`;
    return r.value as number | number[];
  };
  if (typeof c === 'boolean' || typeof c === 'string' || c === null) {
    return v === c ? undefined : `${name} is ${show(v)}, expected ${show(c)}`;
  }
  if (Array.isArray(c) && c.some((x) => typeof x === 'string' || x === null)) {
    // A list of names (DOFs, joints) is compared exactly, entry by entry.
    const same = Array.isArray(v) && v.length === c.length && c.every((x, i) => v[i] === x);
    return same ? undefined : `${name} is ${show(v)}, expected ${show(c)}`;
  }
  if (typeof c === 'number' || Array.isArray(c)) return near(name, v, c as number | number[], DEFAULT_TOL);
  const num = (x: unknown) => (typeof x === 'number' ? x : undefined);
  const checks: [keyof typeof c, (x: number, b: number) => boolean, string][] = [
    ['below', (x, b) => x < b, 'below'],
    ['above', (x, b) => x > b, 'above'],
    ['atMost', (x, b) => x <= b, 'at most'],
    ['atLeast', (x, b) => x >= b, 'at least'],
  ];
  for (const [key, test, words] of checks) {
    if (c[key] === undefined) continue;
    const b = bound(c[key], key);
    if (typeof b === 'string') return b;
    const x = num(v);
    if (x === undefined) return `${name} is ${show(v)}, not a number`;
    if (typeof b !== 'number' || !test(x, b)) return `${name} is ${show(x)}, expected ${words} ${show(b)}`;
  }
  if (c.near !== undefined) {
    const b = bound(c.near, 'near');
    if (typeof b === 'string') return b;
    const m = near(name, v, b as number | number[], c.tol ?? DEFAULT_TOL);
    if (m) return m;
  }
  if (c.equals !== undefined && v !== c.equals) return `${name} is ${show(v)}, expected ${show(c.equals)}`;
  return undefined;
}

function near(name: string, v: unknown, expected: number | readonly number[], tol: number): string | undefined {
  if (typeof expected === 'number') {
    if (typeof v !== 'number') return `${name} is ${show(v)}, not a number`;
    if (Math.abs(v - expected) <= tol) return undefined;
    // Close misses need more digits than show() gives to tell the two numbers apart.
    const precise = (x: number) =>
      Math.abs(v - expected) < 1e-4 * Math.max(1, Math.abs(expected)) ? String(x) : show(x);
    return `${name} is ${precise(v)}, expected ${precise(expected)} ± ${show(tol)}`;
  }
  if (!Array.isArray(v) || v.length !== expected.length)
    return `${name} is ${show(v)}, expected a list of ${expected.length} numbers`;
  let worst = -1,
    worstErr = 0;
  for (let i = 0; i < expected.length; i++) {
    const e = Math.abs((v[i] as number) - expected[i]);
    if (!(e <= tol) && (worst < 0 || !(e <= worstErr))) {
      worst = i;
      worstErr = e;
    }
  }
  if (worst < 0) return undefined;
  return `${name} is ${show(v)}, expected ${show(expected)} ± ${show(tol)} (entry ${worst} is off by ${show(worstErr)})`;
}

/** Numbers to 6 significant digits, lists in brackets, for messages. */
export function show(v: unknown): string {
  if (typeof v === 'number') {
    if (!Number.isFinite(v)) return String(v);
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-4 || a >= 1e6)
      ? v.toExponential(3).replace(/\.?0+e/, 'e')
      : String(Number(v.toPrecision(6)));
  }
  if (Array.isArray(v)) return `[${v.map(show).join(', ')}]`;
  if (typeof v === 'string') return JSON.stringify(v);
  return String(v);
}
