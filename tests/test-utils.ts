/**
 * Matchers for this maths. `toBeCloseToArray(expected, tol)` compares element-wise
 * with an absolute tolerance and reports the worst entry; `toBeSameRotation(q, tol)`
 * treats q and −q as the same rotation; `toBeUnitQuaternion(tol)` checks |‖q‖ − 1|.
 * `checkOutParam` tests a gl-matrix-style function for the out-param contract.
 */
import { expect } from 'vitest';

interface CustomMatchers<R = unknown> {
  toBeCloseToArray(expected: ArrayLike<number>, tol: number): R;
  toBeSameRotation(expected: ArrayLike<number>, tol: number): R;
  toBeUnitQuaternion(tol: number): R;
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
      return {
        pass: false,
        message: () => `expected length ${expected.length}, got ${received.length}: ${fmt(received)}`,
      };
    }
    let worst = -1,
      worstErr = 0;
    for (let i = 0; i < expected.length; i++) {
      const e = Math.abs(received[i] - expected[i]);
      if (!(e <= tol) && (worst < 0 || !(e <= worstErr))) {
        worst = i;
        worstErr = e;
      }
    }
    return {
      pass: worst < 0,
      message: () =>
        worst < 0
          ? `expected ${fmt(received)} not to be within ${tol} of ${fmt(expected)}`
          : `entry ${worst}: ${received[worst]} vs ${expected[worst]} (|Δ| = ${worstErr.toExponential(3)} > ${tol})\n  received ${fmt(received)}\n  expected ${fmt(expected)}`,
    };
  },
  toBeSameRotation(received: ArrayLike<number>, expected: ArrayLike<number>, tol: number) {
    if (received.length !== 4 || expected.length !== 4) {
      return {
        pass: false,
        message: () => `expected two quaternions, got lengths ${received.length} and ${expected.length}`,
      };
    }
    let dot = 0;
    for (let i = 0; i < 4; i++) dot += received[i] * expected[i];
    const s = dot < 0 ? -1 : 1;
    let err = 0;
    for (let i = 0; i < 4; i++) err = Math.max(err, Math.abs(received[i] - s * expected[i]));
    return {
      pass: err <= tol,
      message: () =>
        `expected rotation ${fmt(received)} to equal ${fmt(expected)} up to sign (max |Δ| = ${err.toExponential(3)}, tol ${tol})`,
    };
  },
  toBeUnitQuaternion(received: ArrayLike<number>, tol: number) {
    const len = received.length === 4 ? Math.hypot(received[0], received[1], received[2], received[3]) : NaN;
    const err = Math.abs(len - 1);
    return {
      pass: err <= tol,
      message: () =>
        `expected ${fmt(received)} to be a unit quaternion (‖q‖ = ${len}, |‖q‖ − 1| = ${err.toExponential(3)}, tol ${tol})`,
    };
  },
});

type NumArray = Float64Array | number[];

/**
 * The gl-matrix contract for `fn(out, ...inputs)`: it returns `out`, leaves every
 * array input untouched, and gives the same result when `out` is one of the inputs
 * listed in `aliases` (indices into `inputs`; those inputs must be as long as out).
 * `makeOut` makes a fresh output array; non-array inputs (angles, orders) pass through.
 */
export function checkOutParam(
  fn: (out: NumArray, ...inputs: never[]) => unknown,
  makeOut: () => NumArray,
  inputs: readonly unknown[],
  aliases: readonly number[] = [],
  tol = 0,
): void {
  const call = fn as (out: NumArray, ...inputs: unknown[]) => unknown;
  const copies = inputs.map((a) =>
    ArrayBuffer.isView(a) || Array.isArray(a) ? Array.from(a as ArrayLike<number>) : a,
  );
  const out = makeOut();
  const ret = call(out, ...inputs);
  expect(ret, `${fn.name} returns out`).toBe(out);
  inputs.forEach((a, i) => {
    if (ArrayBuffer.isView(a) || Array.isArray(a))
      expect(Array.from(a as ArrayLike<number>), `${fn.name} leaves input ${i} untouched`).toEqual(copies[i]);
  });
  for (const i of aliases) {
    const src = inputs[i] as ArrayLike<number>;
    const aliased = makeOut();
    if (aliased.length !== src.length) throw new Error(`checkOutParam: input ${i} is not as long as out`);
    for (let k = 0; k < src.length; k++) aliased[k] = src[k];
    const args = inputs.map((a, k) => (k === i ? aliased : a));
    const r = call(aliased, ...args);
    expect(r, `${fn.name} returns out when out aliases input ${i}`).toBe(aliased);
    expect(aliased, `${fn.name} with out aliasing input ${i}`).toBeCloseToArray(out, tol);
  }
}

/** A seeded random number generator (mulberry32) for tests: the one the batch runs use. */
import { mulberry32 as seededRandom } from '../src/analysis/random';
export { seededRandom };
