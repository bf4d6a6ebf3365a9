import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { glMatrix, mat3, quat, vec3 as glVec3 } from 'gl-matrix';
import '../test-utils';
import {
  mat3FromQuatAt,
  mat3MultiplyVec3At,
  quatMultiplyAt,
  quatRotateVec3At,
  quatRotateXAt,
  quatRotateYAt,
  quatRotateZAt,
  quatTransformAt,
  vec3CrossAt,
  vec3DotAt,
  vec3SubtractAt,
} from '../../src/kinematics/packed';
import { angle, unitQuat, vec3 } from './arbitraries';

glMatrix.setMatrixArrayType(Float64Array as unknown as typeof Float32Array);

/** Operands packed after 5 numbers of padding (offsets ≠ 0), 7 apart, as FK's Q and p are. */
function packed(...parts: readonly (readonly number[])[]): { buf: Float64Array; at: number[] } {
  const at: number[] = [];
  let k = 5;
  for (const p of parts) {
    at.push(k);
    k += p.length + 2;
  }
  const buf = new Float64Array(k + 3).fill(Number.NaN);
  parts.forEach((p, i) => buf.set(p, at[i]));
  return { buf, at };
}
const f64 = (a: readonly number[]) => Float64Array.from(a);
// gl-matrix's types say Float32Array; with setMatrixArrayType(Float64Array) its functions take and make Float64Arrays.
const Q = (a: readonly number[]) => f64(a) as unknown as quat;
const V = (a: readonly number[]) => f64(a) as unknown as glVec3;
const M = (a: readonly number[]) => f64(a) as unknown as mat3;
const slice = (a: ArrayLike<number>, o: number, n: number) => Array.from({ length: n }, (_, k) => a[o + k]);

/**
 * Runs `call(out, o, buf, at)` into a fresh out at offset 3, checks it returns out,
 * leaves the operands untouched, matches `expected`, and gives the same result when
 * out is the operand buffer itself at each operand's offset (aliasing).
 */
function checkAt(
  parts: readonly (readonly number[])[],
  size: number,
  expected: readonly number[],
  call: (out: Float64Array, o: number, buf: Float64Array, at: number[]) => unknown,
  digits = 12,
): void {
  const { buf, at } = packed(...parts);
  const before = Array.from(buf);
  const out = new Float64Array(size + 6);
  expect(call(out, 3, buf, at)).toBe(out);
  expect(slice(out, 3, size)).toBeCloseToArray(expected, 10 ** -digits);
  expect(Array.from(out.subarray(0, 3))).toEqual([0, 0, 0]);
  expect(Array.from(buf)).toEqual(before);
  at.forEach((o, i) => {
    if (parts[i].length !== size) return;
    const alias = Float64Array.from(before);
    expect(call(alias, o, alias, at)).toBe(alias);
    expect(slice(alias, o, size)).toBeCloseToArray(expected, 10 ** -digits);
  });
}

describe('quatMultiplyAt', () => {
  it('is gl-matrix quat.multiply at offsets, and out may alias either factor', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const expected = Array.from(quat.multiply(quat.create(), Q(a), Q(b)));
        checkAt([a, b], 4, expected, (out, o, buf, at) => quatMultiplyAt(out, o, buf, at[0], buf, at[1]));
      }),
    );
  });
});

describe('quatRotateXAt, quatRotateYAt, quatRotateZAt', () => {
  const cases = [
    ['X', quatRotateXAt, quat.rotateX],
    ['Y', quatRotateYAt, quat.rotateY],
    ['Z', quatRotateZAt, quat.rotateZ],
  ] as const;
  for (const [name, ours, theirs] of cases) {
    it(`quatRotate${name}At is gl-matrix quat.rotate${name} at offsets, and out may alias the quaternion`, () => {
      fc.assert(
        fc.property(unitQuat, angle(7), (a, rad) => {
          const expected = Array.from(theirs(quat.create(), Q(a), rad));
          checkAt([a], 4, expected, (out, o, buf, at) => ours(out, o, buf, at[0], rad), 15);
        }),
      );
    });
  }
});

describe('quatRotateVec3At', () => {
  it('is gl-matrix vec3.transformQuat at offsets, and out may alias the vector', () => {
    fc.assert(
      fc.property(unitQuat, vec3(2), (q, v) => {
        const expected = Array.from(glVec3.transformQuat(glVec3.create(), V(v), Q(q)));
        checkAt([q, v], 3, expected, (out, o, buf, at) => quatRotateVec3At(out, o, buf, at[0], buf, at[1]));
      }),
    );
  });
});

describe('quatTransformAt', () => {
  it('is t + vec3.transformQuat(v, q) at offsets, and out may alias v or t', () => {
    fc.assert(
      fc.property(unitQuat, vec3(2), vec3(3), (q, v, t) => {
        const r = glVec3.transformQuat(glVec3.create(), V(v), Q(q));
        const expected = Array.from(glVec3.add(glVec3.create(), r, V(t)));
        checkAt([q, v, t], 3, expected, (out, o, buf, at) =>
          quatTransformAt(out, o, buf, at[0], buf, at[1], buf, at[2]),
        );
      }),
    );
  });
});

describe('mat3FromQuatAt', () => {
  it('is gl-matrix mat3.fromQuat (column-major) at offsets', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const expected = Array.from(mat3.fromQuat(mat3.create(), Q(q)));
        checkAt([q], 9, expected, (out, o, buf, at) => mat3FromQuatAt(out, o, buf, at[0]));
      }),
    );
  });
});

describe('mat3MultiplyVec3At', () => {
  it('is gl-matrix vec3.transformMat3 at offsets, and out may alias the vector', () => {
    const matrix = fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 9, maxLength: 9 });
    fc.assert(
      fc.property(matrix, vec3(2), (m, v) => {
        const expected = Array.from(glVec3.transformMat3(glVec3.create(), V(v), M(m)));
        checkAt([m, v], 3, expected, (out, o, buf, at) => mat3MultiplyVec3At(out, o, buf, at[0], buf, at[1]));
      }),
    );
  });
});

describe('vec3CrossAt', () => {
  it('is gl-matrix vec3.cross at offsets, and out may alias either factor', () => {
    fc.assert(
      fc.property(vec3(2), vec3(2), (a, b) => {
        const expected = Array.from(glVec3.cross(glVec3.create(), V(a), V(b)));
        checkAt([a, b], 3, expected, (out, o, buf, at) => vec3CrossAt(out, o, buf, at[0], buf, at[1]));
      }),
    );
  });
});

describe('vec3SubtractAt', () => {
  it('is gl-matrix vec3.subtract at offsets, and out may alias either operand', () => {
    fc.assert(
      fc.property(vec3(2), vec3(2), (a, b) => {
        const expected = Array.from(glVec3.subtract(glVec3.create(), V(a), V(b)));
        checkAt([a, b], 3, expected, (out, o, buf, at) => vec3SubtractAt(out, o, buf, at[0], buf, at[1]), 15);
      }),
    );
  });
});

describe('vec3DotAt', () => {
  it('is gl-matrix vec3.dot at offsets', () => {
    fc.assert(
      fc.property(vec3(2), vec3(2), (a, b) => {
        const { buf, at } = packed(a, b);
        expect(vec3DotAt(buf, at[0], buf, at[1])).toBeCloseTo(glVec3.dot(V(a), V(b)), 14);
      }),
    );
  });
});
