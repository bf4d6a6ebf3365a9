/**
 * A step's `expect`: assertions about its trace at its cursor, so that a solver
 * change cannot quietly break a lesson's story. Each failed assertion is one fault
 * at the assertion's own field (`expect.error`, `expect.at.rho`, …).
 *
 * Comparators: a number means "within tol of it" (tol 1e-9 unless given), a list of
 * numbers the same entry by entry, true/false/text exact equality; a mapping any of
 * below / above (strict), atMost / atLeast, near (+ tol), equals. A bound may also
 * name another value at the cursor, e.g. `x: { near: xRootToLeaf, tol: 1e-12 }`.
 * Checks over the course of the trace (step norms, never rising, oscillation, the
 * order of finishing) are in expect-course.ts.
 */
import type { Comparator, Expect } from './schema';
import type { LessonTrace } from './trace';
import type { Path } from './issues';
import { lookupValue, parseValuePath, showPath } from './values';
import { checkFinishOrder, checkNonIncreasing, checkOscillation, checkStepNorms } from './expect-course';

export interface ExpectFault {
  readonly path: Path;
  readonly message: string;
}

const DEFAULT_TOL = 1e-9;

export function checkExpect(expect: Expect | undefined, trace: LessonTrace, cursor: number): ExpectFault[] {
  if (!expect) return [];
  const faults: ExpectFault[] = [];
  const at = describeCursor(trace, cursor);
  const fail = (path: Path, message: string) => faults.push({ path: ['expect', ...path], message });
  const solveOnly = (key: string) => {
    if (trace.kind === 'solve') return true;
    const article = /^(fk|[aeiou])/.test(trace.kind) ? 'an' : 'a';
    fail([key], `${article} ${trace.kind} trace has no ${key}; it applies to solve steps${trace.kind === 'race' || trace.kind === 'batch' ? ' (a contestant\'s is at.<name>.status, e.g. lm.status)' : ''}`);
    return false;
  };

  if (expect.status !== undefined && solveOnly('status')) {
    const allowed = Array.isArray(expect.status) ? expect.status : [expect.status];
    const status = String(trace.summary.status);
    if (!allowed.includes(status as never)) fail(['status'], `the solve ended ${status}, expected ${allowed.join(' or ')}`);
  }
  if (expect.iterations !== undefined && solveOnly('iterations')) {
    const m = inRange(trace.summary.iterations as number, expect.iterations);
    if (m) fail(['iterations'], `the solve took ${trace.summary.iterations} iterations, ${m}`);
  }
  if (expect.events !== undefined) {
    const m = inRange(trace.events.length, expect.events);
    if (m) fail(['events'], `the trace has ${trace.events.length} events, ${m}`);
  }
  if (expect.event !== undefined) {
    const type = String(trace.events[cursor]?.type);
    if (type !== expect.event) fail(['event'], `the event at the cursor is ${type}, expected ${expect.event} (${at})`);
  }
  if (expect.error !== undefined) {
    const m = compareAt(trace, cursor, ['error'], expect.error);
    if (m) fail(['error'], `${m} (${at})`);
  }
  for (const [name, comparator] of Object.entries(expect.at ?? {})) {
    const path = parseValuePath(name);
    if (!path) { fail(['at', name], `"${name}" is not a value name (e.g. rho, theta[1], p[2])`); continue; }
    const m = compareAt(trace, cursor, path, comparator);
    if (m) fail(['at', name], `${m} (${at})`);
  }
  const trend = (key: 'shrinks' | 'grows', names: readonly string[]) => names.forEach((name, i) => {
    const path = parseValuePath(name);
    if (!path) { fail([key, i], `"${name}" is not a value name`); return; }
    const now = lookupValue(trace, cursor, path);
    if (!now.found) { fail([key, i], now.reason!); return; }
    if (typeof now.value !== 'number') { fail([key, i], `${name} is ${show(now.value)}, not a number`); return; }
    let prev = cursor - 1;
    while (prev >= 0 && !hasNumber(trace, prev, path)) prev--;
    if (prev < 0) { fail([key, i], `no event before the cursor has ${name} to compare with (${at})`); return; }
    const before = lookupValue(trace, prev, path).value as number;
    const ok = key === 'shrinks' ? now.value < before : now.value > before;
    if (!ok) fail([key, i], `${name} went from ${show(before)} (event ${prev}) to ${show(now.value)}, expected it to ${key === 'shrinks' ? 'shrink' : 'grow'} (${at})`);
  });
  trend('shrinks', expect.shrinks ?? []);
  trend('grows', expect.grows ?? []);
  checkNonIncreasing(expect, trace, cursor, fail);
  if (expect.stepNorm !== undefined || expect.maxStepNorm !== undefined) {
    const key = expect.stepNorm !== undefined ? 'stepNorm' : 'maxStepNorm';
    if (solveOnly(key)) checkStepNorms(expect, trace, cursor, at, fail);
  }
  checkOscillation(expect, trace, cursor, at, fail);
  checkFinishOrder(expect, trace, cursor, fail);
  return faults;
}

function hasNumber(trace: LessonTrace, k: number, path: readonly (string | number)[]): boolean {
  const v = lookupValue(trace, k, path);
  return v.found && typeof v.value === 'number';
}

function inRange(n: number, range: number | { min?: number; max?: number }): string | undefined {
  if (typeof range === 'number') return n === range ? undefined : `expected ${range}`;
  if (range.min !== undefined && n < range.min) return `expected at least ${range.min}`;
  if (range.max !== undefined && n > range.max) return `expected at most ${range.max}`;
  return undefined;
}

function describeCursor(trace: LessonTrace, cursor: number): string {
  const e = trace.events[cursor];
  const it = e && typeof e.iteration === 'number' ? `, iteration ${e.iteration}` : '';
  return `at event ${cursor} of ${trace.events.length - 1}${it}, ${String(e?.type)}`;
}

/** A failure message, or undefined when the value at `path` satisfies the comparator. */
export function compareAt(trace: LessonTrace, cursor: number, path: readonly (string | number)[], c: Comparator): string | undefined {
  const got = lookupValue(trace, cursor, path);
  if (!got.found) return got.reason;
  return compareValue(trace, cursor, showPath(path), got.value, c);
}

/** The same for a value the check computed (‖Δθ‖, …), `name` in messages; a bound may name a value. */
export function compareValue(
  trace: LessonTrace, cursor: number, name: string, v: unknown, c: Comparator,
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
    ['below', (x, b) => x < b, 'below'], ['above', (x, b) => x > b, 'above'],
    ['atMost', (x, b) => x <= b, 'at most'], ['atLeast', (x, b) => x >= b, 'at least'],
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
    const precise = (x: number) => (Math.abs(v - expected) < 1e-4 * Math.max(1, Math.abs(expected)) ? String(x) : show(x));
    return `${name} is ${precise(v)}, expected ${precise(expected)} ± ${show(tol)}`;
  }
  if (!Array.isArray(v) || v.length !== expected.length) return `${name} is ${show(v)}, expected a list of ${expected.length} numbers`;
  let worst = -1, worstErr = 0;
  for (let i = 0; i < expected.length; i++) {
    const e = Math.abs((v[i] as number) - expected[i]);
    if (!(e <= tol) && (worst < 0 || !(e <= worstErr))) { worst = i; worstErr = e; }
  }
  if (worst < 0) return undefined;
  return `${name} is ${show(v)}, expected ${show(expected)} ± ${show(tol)} (entry ${worst} is off by ${show(worstErr)})`;
}

/** Numbers to 6 significant digits, lists in brackets, for messages. */
export function show(v: unknown): string {
  if (typeof v === 'number') {
    if (!Number.isFinite(v)) return String(v);
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-4 || a >= 1e6) ? v.toExponential(3).replace(/\.?0+e/, 'e') : String(Number(v.toPrecision(6)));
  }
  if (Array.isArray(v)) return `[${v.map(show).join(', ')}]`;
  if (typeof v === 'string') return JSON.stringify(v);
  return String(v);
}
