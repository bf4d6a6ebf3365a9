/**
 * The parts of a step's `expect` that look at the course of a trace rather than at
 * one event: step norms ‖Δθ‖, a value that never rises, oscillation, and the order in
 * which the contestants of a race or batch finish. expect.ts calls these; each fault
 * is at its own field (`expect.maxStepNorm`, `expect.oscillation.atLeast`, …).
 *
 * Definitions (lessons/README.md gives them to authors):
 *  - the step at event k, Δθ_k: the event's own `dTheta` when it has one (GN, GD, an
 *    LM trial, rejected or not: the step the method computed), else θ_k − θ_{k−1}
 *    (a CCD joint's turn); event 0 has no step;
 *  - oscillation of a value v: over event 0 and the events that end an iteration
 *    (every event for FK, clips and races) up to the cursor, the entries that have v;
 *    a sign change is two successive nonzero entries of opposite sign (zeros are
 *    skipped), for a list two successive nonzero lists with a negative dot product
 *    (the path turns back by more than 90°). `of: change` looks at the successive
 *    differences v_k − v_{k−1} instead: the error's decrease turning into a rise, or
 *    θ's steps reversing;
 *  - a race contestant finishes at the position on the race's axis where its solve
 *    ended (where its `done` turns true); a batch contestant's place is its mean
 *    iterations over its converged solves up to the cursor (none converged: last).
 */
import type { Comparator, Expect } from './schema';
import type { LessonTrace } from './trace';
import type { Path } from './issues';
import { lookupValue, parseValuePath } from './values';
import { compareValue, show } from './expect-compare';

type Fail = (path: Path, message: string) => void;

/** ‖Δθ_k‖ as defined above, or undefined at the start or where θ is missing. */
export function stepNormAt(trace: LessonTrace, k: number): number | undefined {
  if (k <= 0) return undefined;
  const e = trace.events[k];
  const d = e?.dTheta;
  if (Array.isArray(d)) return norm(d as number[]);
  const now = e?.theta,
    before = trace.events[k - 1]?.theta;
  if (!Array.isArray(now) || !Array.isArray(before) || now.length !== before.length) return undefined;
  // Δθ = θ_k − θ_{k−1}; ‖Δθ‖ = √Σ Δθ_i²
  let s = 0;
  for (let i = 0; i < now.length; i++) s += ((now[i] as number) - (before[i] as number)) ** 2;
  return Math.sqrt(s);
}

function norm(v: readonly number[]): number {
  let s = 0;
  for (const x of v) s += x * x;
  return Math.sqrt(s);
}

export function checkStepNorms(expect: Expect, trace: LessonTrace, cursor: number, at: string, fail: Fail): void {
  if (expect.stepNorm !== undefined) {
    const v = stepNormAt(trace, cursor);
    if (v === undefined) fail(['stepNorm'], `no step at the cursor (${at}): move the cursor past the start`);
    else {
      const m = compareValue(trace, cursor, '‖Δθ‖', v, expect.stepNorm as Comparator);
      if (m) fail(['stepNorm'], `${m} (${at})`);
    }
  }
  if (expect.maxStepNorm !== undefined) {
    let max = -1,
      where = -1;
    for (let k = 1; k <= cursor; k++) {
      const v = stepNormAt(trace, k);
      if (v !== undefined && v > max) {
        max = v;
        where = k;
      }
    }
    if (where < 0) fail(['maxStepNorm'], `no step from the start to the cursor (${at})`);
    else {
      const m = compareValue(trace, cursor, 'the largest ‖Δθ‖', max, expect.maxStepNorm as Comparator);
      if (m) fail(['maxStepNorm'], `${m} (at event ${where}; up to ${at})`);
    }
  }
}

export function checkNonIncreasing(expect: Expect, trace: LessonTrace, cursor: number, fail: Fail): void {
  (expect.nonIncreasing ?? []).forEach((entry, i) => {
    const name = typeof entry === 'string' ? entry : entry.value;
    const whole = typeof entry !== 'string' && entry.over === 'solve';
    const key: Path = typeof entry === 'string' ? ['nonIncreasing', i] : ['nonIncreasing', i, 'value'];
    const path = parseValuePath(name);
    if (!path) {
      fail(key, `"${name}" is not a value name`);
      return;
    }
    const last = whole ? trace.events.length - 1 : cursor;
    let prev: number | undefined,
      prevAt = -1,
      count = 0;
    for (let k = 0; k <= last; k++) {
      const v = lookupValue(trace, k, path);
      if (!v.found || typeof v.value !== 'number') continue;
      count++;
      // A rise larger than rounding (relative 1e-12) breaks the claim.
      if (prev !== undefined && v.value > prev + 1e-12 * Math.max(1, Math.abs(prev))) {
        fail(key, `${name} rose from ${show(prev)} (event ${prevAt}) to ${show(v.value)} (event ${k})`);
        return;
      }
      prev = v.value;
      prevAt = k;
    }
    if (count === 0) fail(key, `no event ${whole ? 'of the trace' : 'up to the cursor'} has a number ${name}`);
  });
}

/** The entries oscillation counts over: event 0 and the iteration ends of a solve, every event of other traces. */
function countedEvents(trace: LessonTrace, cursor: number): number[] {
  const out: number[] = [];
  for (let k = 0; k <= cursor; k++) {
    if (trace.kind !== 'solve' || k === 0 || trace.events[k].endsIteration === true) out.push(k);
  }
  return out;
}

type Sample = number | readonly number[];

function isSample(v: unknown): v is Sample {
  const finite = (x: unknown) => typeof x === 'number' && Number.isFinite(x);
  return finite(v) || (Array.isArray(v) && v.length > 0 && v.every(finite));
}

function minus(a: Sample, b: Sample): Sample | undefined {
  if (typeof a === 'number' && typeof b === 'number') return a - b;
  if (typeof a === 'number' || typeof b === 'number' || a.length !== b.length) return undefined;
  return a.map((x, i) => x - b[i]);
}

/** a · b for lists, a b for numbers; 0 for a zero entry, which a sign change skips. */
function product(a: Sample, b: Sample): number {
  if (typeof a === 'number' || typeof b === 'number') return (a as number) * (b as number);
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i] * b[i];
  return s;
}

const isZero = (v: Sample) => (typeof v === 'number' ? v === 0 : v.every((x) => x === 0));

/** The number of sign changes of the value (or of its changes) over countedEvents, or a message. */
export function signChanges(trace: LessonTrace, cursor: number, name: string, of: 'value' | 'change'): number | string {
  const path = parseValuePath(name);
  if (!path) return `"${name}" is not a value name`;
  let samples: Sample[] = [];
  for (const k of countedEvents(trace, cursor)) {
    const v = lookupValue(trace, k, path);
    if (v.found && isSample(v.value)) samples.push(v.value);
  }
  if (samples.length === 0) return `no event up to the cursor has ${name} as a number or a list of numbers`;
  if (of === 'change') {
    const diffs: Sample[] = [];
    for (let i = 1; i < samples.length; i++) {
      const d = minus(samples[i], samples[i - 1]);
      if (d === undefined) return `${name} changes length between events, so its changes cannot be compared`;
      diffs.push(d);
    }
    samples = diffs;
  }
  const nonzero = samples.filter((s) => !isZero(s));
  let changes = 0;
  for (let i = 1; i < nonzero.length; i++) {
    if (typeof nonzero[i] !== typeof nonzero[i - 1]) return `${name} is a number at some events and a list at others`;
    if (product(nonzero[i], nonzero[i - 1]) < 0) changes++;
  }
  return changes;
}

export function checkOscillation(expect: Expect, trace: LessonTrace, cursor: number, at: string, fail: Fail): void {
  const o = expect.oscillation;
  if (!o) return;
  if (o.atLeast === undefined && o.atMost === undefined) {
    fail(['oscillation'], 'say how many sign changes: atLeast, atMost or both');
    return;
  }
  const n = signChanges(trace, cursor, o.value, o.of);
  if (typeof n === 'string') {
    fail(['oscillation', 'value'], n);
    return;
  }
  const what = o.of === 'change' ? `the changes of ${o.value}` : o.value;
  const found = `${what} changed sign ${n} times up to the cursor`;
  if (o.atLeast !== undefined && n < o.atLeast) {
    fail(['oscillation', 'atLeast'], `${found}, expected at least ${o.atLeast} (${at})`);
  }
  if (o.atMost !== undefined && n > o.atMost) {
    fail(['oscillation', 'atMost'], `${found}, expected at most ${o.atMost} (${at})`);
  }
}

/** Where each contestant finishes: a race position on its axis, or a batch's mean iterations. */
function finishOf(trace: LessonTrace, cursor: number, name: string): number {
  if (trace.kind === 'batch') {
    const c = trace.events[cursor]?.[name] as { converged?: number; meanIterations?: number } | undefined;
    return c && c.converged ? (c.meanIterations ?? Infinity) : Infinity;
  }
  for (let x = 0; x < trace.events.length; x++) {
    if ((trace.events[x][name] as { done?: boolean } | undefined)?.done) return x;
  }
  return Infinity;
}

export function checkFinishOrder(expect: Expect, trace: LessonTrace, cursor: number, fail: Fail): void {
  const order = expect.finishOrder;
  if (!order) return;
  if (trace.kind !== 'race' && trace.kind !== 'batch') {
    fail(['finishOrder'], `a ${trace.kind} trace has no contestants; finishOrder applies to race and batch steps`);
    return;
  }
  const names = trace.summary.contestants as string[];
  const groups = order.map((g) => (typeof g === 'string' ? [g] : g));
  for (let i = 0; i < groups.length; i++) {
    const unknown = groups[i].find((n) => !names.includes(n));
    if (unknown !== undefined) {
      fail(['finishOrder', i], `"${unknown}" is not a contestant (they are ${names.join(', ')})`);
      return;
    }
  }
  const unit = trace.kind === 'batch' ? 'mean iterations' : `${String(trace.summary.align)} position`;
  const place = (n: string) => `${n} (${unit} ${show(finishOf(trace, cursor, n))})`;
  for (let i = 1; i < groups.length; i++) {
    for (const a of groups[i - 1]) {
      for (const b of groups[i]) {
        if (!(finishOf(trace, cursor, a) < finishOf(trace, cursor, b))) {
          fail(['finishOrder', i], `${place(b)} did not finish after ${place(a)}`);
          return;
        }
      }
    }
  }
}
