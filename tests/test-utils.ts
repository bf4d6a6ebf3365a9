/**
 * Matchers for this maths. `toBeCloseToArray(expected, tol)` compares element-wise
 * with an absolute tolerance and reports the worst entry; `toBeSameRotation(q, tol)`
 * treats q and −q as the same rotation.
 */
import { expect } from 'vitest';

interface CustomMatchers<R = unknown> {
  toBeCloseToArray(expected: ArrayLike<number>, tol: number): R;
  toBeSameRotation(expected: ArrayLike<number>, tol: number): R;
}

declare module 'vitest' {
  // eslint-disable-next-line @typescript-eslint/no-empty-object-type, @typescript-eslint/no-explicit-any
  interface Matchers<T = any> extends CustomMatchers<T> {}
}

function fmt(a: ArrayLike<number>): string {
  return `[${Array.from(a, (v) => (Number.isFinite(v) ? v.toPrecision(12) : String(v))).join(', ')}]`;
}

expect.extend({
  toBeCloseToArray(received: ArrayLike<number>, expected: ArrayLike<number>, tol: number) {
    if (received.length !== expected.length) {
      return { pass: false, message: () => `expected length ${expected.length}, got ${received.length}: ${fmt(received)}` };
    }
    let worst = -1, worstErr = 0;
    for (let i = 0; i < expected.length; i++) {
      const e = Math.abs(received[i] - expected[i]);
      if (!(e <= tol) && (worst < 0 || !(e <= worstErr))) { worst = i; worstErr = e; }
    }
    return {
      pass: worst < 0,
      message: () => worst < 0
        ? `expected ${fmt(received)} not to be within ${tol} of ${fmt(expected)}`
        : `entry ${worst}: ${received[worst]} vs ${expected[worst]} (|Δ| = ${worstErr.toExponential(3)} > ${tol})\n  received ${fmt(received)}\n  expected ${fmt(expected)}`,
    };
  },
  toBeSameRotation(received: ArrayLike<number>, expected: ArrayLike<number>, tol: number) {
    let dot = 0;
    for (let i = 0; i < 4; i++) dot += received[i] * expected[i];
    const s = dot < 0 ? -1 : 1;
    let err = 0;
    for (let i = 0; i < 4; i++) err = Math.max(err, Math.abs(received[i] - s * expected[i]));
    return {
      pass: err <= tol,
      message: () => `expected rotation ${fmt(received)} to equal ${fmt(expected)} up to sign (max |Δ| = ${err.toExponential(3)}, tol ${tol})`,
    };
  },
});

/** A seeded random number generator (mulberry32) for tests and benchmarks. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
