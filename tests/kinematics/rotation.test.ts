import fc from 'fast-check';
import { Euler, Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { checkOutParam } from '../test-utils';
import {
  axisAngleFromEuler,
  EULER_ORDERS,
  eulerAxes,
  eulerFromAxisAngle,
  eulerFromMat3,
  eulerFromMat4,
  eulerFromQuat,
  isEulerOrder,
  mat3FromAxisAngle,
  mat3FromEuler,
  mat3FromMat4,
  mat3FromQuat,
  mat3ToAxisAngle,
  mat4FromAxisAngle,
  mat4FromEuler,
  mat4FromMat3,
  mat4FromQuat,
  mat4FromRotationTranslation,
  mat4ToAxisAngle,
  quatFromAxisAngle,
  quatFromEuler,
  quatFromMat3,
  quatFromMat4,
  quatMultiply,
  quatNormalize,
  quatRotateVec3,
  quatToAxisAngle,
  type EulerOrder,
} from '../../src/kinematics';
import { angle, eulerOrder, unitQuat, vec3 } from './arbitraries';

const q4 = () => new Float64Array(4);
const v3 = () => new Float64Array(3);
const m3 = () => new Float64Array(9);
const m4 = () => new Float64Array(16);
const S = Math.SQRT1_2;
const AXES = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/** Euler angles given in the order's sequence → three's Euler, which takes them by axis. */
function threeEuler(a: number, b: number, c: number, order: EulerOrder): Euler {
  const byAxis = [0, 0, 0];
  const [i, j, k] = eulerAxes(order);
  byAxis[i] = a;
  byAxis[j] = b;
  byAxis[k] = c;
  return new Euler(byAxis[0], byAxis[1], byAxis[2], order);
}

/** Column-major 3×3 → row-major rows, for readable hand-derived expectations. */
const rows = (m: ArrayLike<number>) => [0, 1, 2].map((r) => [m[r], m[3 + r], m[6 + r]]);

/** R_A(a) R_B(b) R_C(c) as a product of the three elementary matrices (a second derivation). */
function eulerProduct(a: number, b: number, c: number, order: EulerOrder): Float64Array {
  const [i, j, k] = eulerAxes(order);
  const mul = (x: Float64Array, y: Float64Array) => {
    const o = m3();
    for (let r = 0; r < 3; r++)
      for (let col = 0; col < 3; col++) {
        let s = 0;
        for (let n = 0; n < 3; n++) s += x[n * 3 + r] * y[col * 3 + n];
        o[col * 3 + r] = s;
      }
    return o;
  };
  // Elementary rotation about a principal axis, written out entry by entry.
  const elem = (ax: number, th: number) => {
    const o = m3(),
      c0 = Math.cos(th),
      s0 = Math.sin(th);
    const p = (ax + 1) % 3,
      q = (ax + 2) % 3;
    o[ax * 3 + ax] = 1;
    o[p * 3 + p] = c0;
    o[q * 3 + q] = c0;
    o[p * 3 + q] = s0; // R[q][p] = sin
    o[q * 3 + p] = -s0; // R[p][q] = −sin
    return o;
  };
  return mul(mul(elem(i, a), elem(j, b)), elem(k, c));
}

/** Angles away from gimbal lock: |b| < π/2 − 0.01, a and c in (−π, π). */
const eulerAngles = fc.tuple(angle(Math.PI - 1e-9), angle(Math.PI / 2 - 0.01), angle(Math.PI - 1e-9));

describe('isEulerOrder', () => {
  it('accepts the six orders and nothing else', () => {
    for (const o of EULER_ORDERS) expect(isEulerOrder(o)).toBe(true);
    for (const o of ['xyz', 'XXY', 'XY', 'XYZW', '']) expect(isEulerOrder(o)).toBe(false);
  });
});

describe('eulerAxes', () => {
  it('lists the axis indices left to right', () => {
    expect(eulerAxes('ZXY')).toEqual([2, 0, 1]);
    expect(eulerAxes('XZY')).toEqual([0, 2, 1]);
  });
});

describe('mat3FromQuat', () => {
  it('gives the hand-derived matrix of 90° about z (x → y, y → −x)', () => {
    expect(rows(mat3FromQuat(m3(), [0, 0, S, S]))).toEqual([
      [expect.closeTo(0, 15), expect.closeTo(-1, 15), 0],
      [expect.closeTo(1, 15), expect.closeTo(0, 15), 0],
      [0, 0, expect.closeTo(1, 15)],
    ]);
  });

  it('gives the same matrix for q and −q, and for a non-unit multiple of q', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 0.01, max: 100, noNaN: true }), (q, s) => {
        const m = mat3FromQuat(m3(), q);
        expect(mat3FromQuat(m3(), [-q[0], -q[1], -q[2], -q[3]])).toBeCloseToArray(m, 1e-15);
        expect(mat3FromQuat(m3(), [s * q[0], s * q[1], s * q[2], s * q[3]])).toBeCloseToArray(m, 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('agrees with three.js Matrix4.makeRotationFromQuaternion', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const e = new Matrix4().makeRotationFromQuaternion(new Quaternion(...q)).elements;
        // three assumes ‖q‖ = 1 exactly; this divides by ‖q‖², hence a few ulps apart.
        expect(mat3FromQuat(m3(), q)).toBeCloseToArray([e[0], e[1], e[2], e[4], e[5], e[6], e[8], e[9], e[10]], 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('falls back to the identity for a zero or NaN quaternion', () => {
    expect(mat3FromQuat(m3(), [0, 0, 0, 0])).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
    expect(mat3FromQuat(m3(), [NaN, 0, 0, 1])).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
  });

  it('follows the out-param contract', () => {
    checkOutParam(mat3FromQuat, m3, [[0.1, 0.2, 0.3, 0.9]]);
  });
});

describe('quatFromMat3', () => {
  it('inverts mat3FromQuat (up to sign) everywhere, including near 180°', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(quatFromMat3(q4(), mat3FromQuat(m3(), q))).toBeSameRotation(q, 1e-15);
      }),
      { seed: 42, numRuns: 300 },
    );
    // Each branch of Shepperd's method: 180° about x, y, z, and a rotation with w largest.
    for (const q of [
      [1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [S, 0, 0, S],
      [0, 0.6, 0.8, 1e-9],
    ]) {
      const n = quatNormalize(q4(), q);
      expect(quatFromMat3(q4(), mat3FromQuat(m3(), n))).toBeSameRotation(n, 1e-15);
    }
  });

  it('agrees with three.js Quaternion.setFromRotationMatrix', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const m = mat3FromQuat(m3(), q);
        const t = new Quaternion().setFromRotationMatrix(
          new Matrix4().set(m[0], m[3], m[6], 0, m[1], m[4], m[7], 0, m[2], m[5], m[8], 0, 0, 0, 0, 1),
        );
        expect(quatFromMat3(q4(), m)).toBeSameRotation([t.x, t.y, t.z, t.w], 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('removes a positive scale per column', () => {
    const q = quatNormalize(q4(), [0.2, -0.4, 0.1, 0.8]);
    const m = mat3FromQuat(m3(), q);
    const scaled = m.map((v, i) => v * [2, 0.5, 7][Math.floor(i / 3)]);
    expect(quatFromMat3(q4(), scaled)).toBeSameRotation(q, 1e-15);
  });

  it('gives the identity for a zero or NaN matrix and a unit quaternion for any other input', () => {
    expect(quatFromMat3(q4(), new Float64Array(9))).toBeCloseToArray([0, 0, 0, 1], 0);
    expect(quatFromMat3(q4(), [NaN, 0, 0, 0, 1, 0, 0, 0, 1])).toBeCloseToArray([0, 0, 0, 1], 0);
    fc.assert(
      fc.property(fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: 9, maxLength: 9 }), (m) => {
        expect(quatFromMat3(q4(), m)).toBeUnitQuaternion(1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('follows the out-param contract', () => {
    checkOutParam(quatFromMat3, q4, [mat3FromQuat(m3(), [0.1, 0.2, 0.3, 0.9])]);
  });
});

describe('mat4FromRotationTranslation', () => {
  it('places R(q) in the upper-left block and p in the last column', () => {
    const q = quatNormalize(q4(), [0.3, 0.1, -0.2, 0.9]);
    const m = mat4FromRotationTranslation(m4(), q, [1, 2, 3]);
    expect(mat3FromMat4(m3(), m)).toBeCloseToArray(mat3FromQuat(m3(), q), 0);
    expect(Array.from(m).slice(12)).toEqual([1, 2, 3, 1]);
    expect([m[3], m[7], m[11]]).toEqual([0, 0, 0]);
  });

  it('agrees with three.js Matrix4.compose with unit scale', () => {
    fc.assert(
      fc.property(unitQuat, vec3(5), (q, p) => {
        const e = new Matrix4().compose(new Vector3(...p), new Quaternion(...q), new Vector3(1, 1, 1)).elements;
        expect(mat4FromRotationTranslation(m4(), q, p)).toBeCloseToArray(e, 1e-14);
      }),
      { seed: 42, numRuns: 100 },
    );
    checkOutParam(mat4FromRotationTranslation, m4, [
      [0.1, 0.2, 0.3, 0.9],
      [1, 2, 3],
    ]);
  });
});

describe('quatFromMat4', () => {
  it('inverts mat4FromRotationTranslation and mat4FromQuat, ignoring translation and scale', () => {
    fc.assert(
      fc.property(unitQuat, vec3(5), (q, p) => {
        expect(quatFromMat4(q4(), mat4FromRotationTranslation(m4(), q, p))).toBeSameRotation(q, 1e-15);
        expect(quatFromMat4(q4(), mat4FromQuat(m4(), q))).toBeSameRotation(q, 1e-15);
        const scaled = new Matrix4().compose(new Vector3(...p), new Quaternion(...q), new Vector3(2, 3, 0.5)).elements;
        expect(quatFromMat4(q4(), scaled)).toBeSameRotation(q, 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
    checkOutParam(quatFromMat4, q4, [mat4FromQuat(m4(), [0.1, 0.2, 0.3, 0.9])]);
  });
});

describe('mat4FromQuat', () => {
  it('is the rotation with no translation', () => {
    const m = mat4FromQuat(m4(), [0, 0, S, S]);
    expect(m).toBeCloseToArray([0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 1e-15);
    checkOutParam(mat4FromQuat, m4, [[0, 0, S, S]]);
  });
});

describe('mat3FromMat4', () => {
  it('round-trips with mat4FromMat3', () => {
    const m = mat3FromQuat(m3(), quatNormalize(q4(), [0.3, 0.1, -0.2, 0.9]));
    const big = mat4FromMat3(m4(), m);
    expect(mat3FromMat4(m3(), big)).toBeCloseToArray(m, 0);
    expect(Array.from(big).slice(12)).toEqual([0, 0, 0, 1]);
    checkOutParam(mat3FromMat4, m3, [big]);
    checkOutParam(mat4FromMat3, m4, [m]);
  });
});

describe('mat3FromAxisAngle', () => {
  it('matches Rodrigues R = I + sin θ [a]× + (1 − cos θ)[a]×² written out', () => {
    fc.assert(
      fc.property(
        vec3().filter((v) => Math.hypot(...v) > 0.1),
        angle(),
        (axis, th) => {
          const n = Math.hypot(...axis);
          const [x, y, z] = axis.map((c) => c / n);
          const K = [0, z, -y, -z, 0, x, y, -x, 0]; // column-major [a]×
          const K2 = m3();
          for (let r = 0; r < 3; r++)
            for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) K2[c * 3 + r] += K[k * 3 + r] * K[c * 3 + k];
          const expected = [1, 0, 0, 0, 1, 0, 0, 0, 1].map(
            (v, i) => v + Math.sin(th) * K[i] + (1 - Math.cos(th)) * K2[i],
          );
          expect(mat3FromAxisAngle(m3(), axis, th)).toBeCloseToArray(expected, 1e-15);
        },
      ),
      { seed: 42, numRuns: 200 },
    );
  });

  it('gives the identity for a zero axis', () => {
    expect(mat3FromAxisAngle(m3(), [0, 0, 0], 1)).toBeCloseToArray([1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
    checkOutParam(mat3FromAxisAngle, m3, [[1, 2, 3], 0.5]);
  });
});

describe('mat3ToAxisAngle', () => {
  it('round-trips with mat3FromAxisAngle for angles in (0, π)', () => {
    fc.assert(
      fc.property(
        vec3().filter((v) => Math.hypot(...v) > 0.1),
        fc.double({ min: 1e-4, max: Math.PI - 1e-4, noNaN: true }),
        (axis, th) => {
          const out = v3();
          const n = Math.hypot(...axis);
          expect(mat3ToAxisAngle(out, mat3FromAxisAngle(m3(), axis, th))).toBeCloseTo(th, 12);
          expect(out).toBeCloseToArray(
            axis.map((c) => c / n),
            1e-11,
          );
        },
      ),
      { seed: 42, numRuns: 200 },
    );
  });

  it('returns the x axis and angle 0 for the identity', () => {
    const out = v3();
    expect(mat3ToAxisAngle(out, [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe(0);
    expect(out).toBeCloseToArray([1, 0, 0], 0);
  });
});

describe('mat4FromAxisAngle', () => {
  it('round-trips with mat4ToAxisAngle', () => {
    const m = mat4FromAxisAngle(m4(), [0, 3, 4], 1.2);
    const out = v3();
    expect(mat4ToAxisAngle(out, m)).toBeCloseTo(1.2, 14);
    expect(out).toBeCloseToArray([0, 0.6, 0.8], 1e-15);
    expect(mat3FromMat4(m3(), m)).toBeCloseToArray(mat3FromAxisAngle(m3(), [0, 3, 4], 1.2), 0);
    checkOutParam(mat4FromAxisAngle, m4, [[0, 3, 4], 1.2]);
  });
});

describe('quatFromEuler', () => {
  it('composes intrinsically left to right: ZXY (90°, 90°, 0) takes x to y and y to z', () => {
    // R_Z(90°) R_X(90°): x is untouched by R_X, then z turns it to y; y → z under R_X, z stays.
    const q = quatFromEuler(q4(), Math.PI / 2, Math.PI / 2, 0, 'ZXY');
    expect(quatRotateVec3(v3(), q, [1, 0, 0])).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(quatRotateVec3(v3(), q, [0, 1, 0])).toBeCloseToArray([0, 0, 1], 1e-15);
  });

  it('equals q_A(a) q_B(b) q_C(c) for all six orders', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), eulerOrder, (a, b, c, order) => {
        const [i, j, k] = eulerAxes(order);
        const q = quatMultiply(
          q4(),
          quatMultiply(q4(), quatFromAxisAngle(q4(), AXES[i], a), quatFromAxisAngle(q4(), AXES[j], b)),
          quatFromAxisAngle(q4(), AXES[k], c),
        );
        expect(quatFromEuler(q4(), a, b, c, order)).toBeCloseToArray(q, 1e-15);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('agrees with three.js Quaternion.setFromEuler in all six orders', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), eulerOrder, (a, b, c, order) => {
        const t = new Quaternion().setFromEuler(threeEuler(a, b, c, order));
        expect(quatFromEuler(q4(), a, b, c, order)).toBeSameRotation([t.x, t.y, t.z, t.w], 1e-15);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('follows the out-param contract', () => {
    checkOutParam(quatFromEuler, q4, [0.1, 0.2, 0.3, 'YZX']);
  });
});

describe('mat3FromEuler', () => {
  it('equals the product of the elementary matrices R_A(a) R_B(b) R_C(c)', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), eulerOrder, (a, b, c, order) => {
        expect(mat3FromEuler(m3(), a, b, c, order)).toBeCloseToArray(eulerProduct(a, b, c, order), 1e-15);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('agrees with three.js Matrix4.makeRotationFromEuler in all six orders', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), eulerOrder, (a, b, c, order) => {
        const e = new Matrix4().makeRotationFromEuler(threeEuler(a, b, c, order)).elements;
        expect(mat3FromEuler(m3(), a, b, c, order)).toBeCloseToArray(
          [e[0], e[1], e[2], e[4], e[5], e[6], e[8], e[9], e[10]],
          1e-15,
        );
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('gives hand-derived matrices for single-axis rotations', () => {
    // R_X(θ) = [1 0 0; 0 c −s; 0 s c]
    const c = Math.cos(0.4),
      s = Math.sin(0.4);
    expect(rows(mat3FromEuler(m3(), 0.4, 0, 0, 'XYZ')).flat()).toBeCloseToArray([1, 0, 0, 0, c, -s, 0, s, c], 1e-16);
    // R_Y(θ) = [c 0 s; 0 1 0; −s 0 c]
    expect(rows(mat3FromEuler(m3(), 0.4, 0, 0, 'YXZ')).flat()).toBeCloseToArray([c, 0, s, 0, 1, 0, -s, 0, c], 1e-16);
    // R_Z(θ) = [c −s 0; s c 0; 0 0 1]
    expect(rows(mat3FromEuler(m3(), 0, 0, 0.4, 'XYZ')).flat()).toBeCloseToArray([c, -s, 0, s, c, 0, 0, 0, 1], 1e-16);
    checkOutParam(mat3FromEuler, m3, [0.1, 0.2, 0.3, 'ZYX']);
  });
});

describe('mat4FromEuler', () => {
  it('is mat3FromEuler in a 4×4', () => {
    const m = mat4FromEuler(m4(), 0.1, -0.7, 2.0, 'YZX');
    expect(mat3FromMat4(m3(), m)).toBeCloseToArray(mat3FromEuler(m3(), 0.1, -0.7, 2.0, 'YZX'), 0);
    expect(Array.from(m).slice(12)).toEqual([0, 0, 0, 1]);
    checkOutParam(mat4FromEuler, m4, [0.1, 0.2, 0.3, 'XZY']);
  });
});

describe('eulerFromMat3', () => {
  it('round-trips with mat3FromEuler away from gimbal lock, in all six orders', () => {
    fc.assert(
      fc.property(eulerAngles, eulerOrder, ([a, b, c], order) => {
        expect(eulerFromMat3(v3(), mat3FromEuler(m3(), a, b, c, order), order)).toBeCloseToArray([a, b, c], 1e-12);
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it('gives angles that rebuild the matrix for any rotation, including at and near gimbal lock', () => {
    const nearLock = fc.tuple(
      angle(),
      fc.constantFrom(
        Math.PI / 2,
        -Math.PI / 2,
        Math.PI / 2 - 1e-9,
        -Math.PI / 2 + 1e-7,
        Math.PI / 2 - 1e-13,
        Math.PI / 2 - 4e-15,
      ),
      angle(),
    );
    fc.assert(
      fc.property(fc.oneof(fc.tuple(angle(), angle(), angle()), nearLock), eulerOrder, ([a, b, c], order) => {
        const m = mat3FromEuler(m3(), a, b, c, order);
        const e = eulerFromMat3(v3(), m, order);
        expect(Math.abs(e[1])).toBeLessThanOrEqual(Math.PI / 2);
        expect(mat3FromEuler(m3(), e[0], e[1], e[2], order)).toBeCloseToArray(m, 1e-13);
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it('at gimbal lock gives c ≈ 0 and puts the whole in-plane rotation in a', () => {
    for (const order of EULER_ORDERS) {
      for (const sign of [1, -1]) {
        const m = mat3FromEuler(m3(), 0.3, (sign * Math.PI) / 2, 0.5, order);
        const e = eulerFromMat3(v3(), m, order);
        expect(e[2]).toBeCloseTo(0, 15);
        expect(e[1]).toBeCloseTo((sign * Math.PI) / 2, 15);
        expect(mat3FromEuler(m3(), e[0], e[1], e[2], order)).toBeCloseToArray(m, 1e-15);
      }
    }
  });

  it('agrees with three.js Euler.setFromRotationMatrix away from gimbal lock', () => {
    fc.assert(
      fc.property(eulerAngles, eulerOrder, ([a, b, c], order) => {
        fc.pre(Math.abs(b) < 1.5); // three switches to its gimbal branch at |sin b| > 0.9999999
        const m = mat3FromEuler(m3(), a, b, c, order);
        const t = new Euler().setFromRotationMatrix(
          new Matrix4().set(m[0], m[3], m[6], 0, m[1], m[4], m[7], 0, m[2], m[5], m[8], 0, 0, 0, 0, 1),
          order,
        );
        const [i, j, k] = eulerAxes(order);
        const byAxis = [t.x, t.y, t.z];
        expect(eulerFromMat3(v3(), m, order)).toBeCloseToArray([byAxis[i], byAxis[j], byAxis[k]], 1e-12);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('gives zeros rather than NaN for a NaN matrix', () => {
    expect(eulerFromMat3(v3(), [NaN, 0, 0, 0, 1, 0, 0, 0, 1], 'XYZ')).toBeCloseToArray([0, 0, 0], 0);
    checkOutParam(eulerFromMat3, v3, [mat3FromEuler(m3(), 0.1, 0.2, 0.3, 'ZXY'), 'ZXY']);
  });
});

describe('eulerFromQuat', () => {
  it('round-trips with quatFromEuler away from gimbal lock, in all six orders', () => {
    fc.assert(
      fc.property(eulerAngles, eulerOrder, ([a, b, c], order) => {
        expect(eulerFromQuat(v3(), quatFromEuler(q4(), a, b, c, order), order)).toBeCloseToArray([a, b, c], 1e-12);
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it('rebuilds any unit quaternion up to sign, q and −q giving the same angles', () => {
    fc.assert(
      fc.property(unitQuat, eulerOrder, (q, order) => {
        const e = eulerFromQuat(v3(), q, order);
        expect(quatFromEuler(q4(), e[0], e[1], e[2], order)).toBeSameRotation(q, 1e-14);
        expect(eulerFromQuat(v3(), [-q[0], -q[1], -q[2], -q[3]], order)).toBeCloseToArray(e, 1e-15);
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it('agrees with three.js Euler.setFromQuaternion away from gimbal lock', () => {
    fc.assert(
      fc.property(eulerAngles, eulerOrder, ([a, b, c], order) => {
        fc.pre(Math.abs(b) < 1.5);
        const q = quatFromEuler(q4(), a, b, c, order);
        const t = new Euler().setFromQuaternion(new Quaternion(q[0], q[1], q[2], q[3]), order);
        const [i, j, k] = eulerAxes(order);
        const byAxis = [t.x, t.y, t.z];
        expect(eulerFromQuat(v3(), q, order)).toBeCloseToArray([byAxis[i], byAxis[j], byAxis[k]], 1e-12);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('accepts non-unit quaternions', () => {
    const q = quatFromEuler(q4(), 0.3, -0.4, 1.2, 'YXZ');
    expect(
      eulerFromQuat(
        v3(),
        q.map((v) => 3 * v),
        'YXZ',
      ),
    ).toBeCloseToArray([0.3, -0.4, 1.2], 1e-14);
    checkOutParam(eulerFromQuat, v3, [q, 'YXZ']);
  });
});

describe('eulerFromMat4', () => {
  it('round-trips with mat4FromEuler', () => {
    fc.assert(
      fc.property(eulerAngles, eulerOrder, ([a, b, c], order) => {
        expect(eulerFromMat4(v3(), mat4FromEuler(m4(), a, b, c, order), order)).toBeCloseToArray([a, b, c], 1e-12);
      }),
      { seed: 42, numRuns: 200 },
    );
    checkOutParam(eulerFromMat4, v3, [mat4FromEuler(m4(), 0.1, 0.2, 0.3, 'ZXY'), 'ZXY']);
  });
});

describe('eulerFromAxisAngle', () => {
  it('round-trips with axisAngleFromEuler', () => {
    fc.assert(
      fc.property(eulerAngles, eulerOrder, ([a, b, c], order) => {
        const axis = v3();
        const th = axisAngleFromEuler(axis, a, b, c, order);
        expect(th).toBeGreaterThanOrEqual(0);
        expect(th).toBeLessThanOrEqual(Math.PI);
        expect(eulerFromAxisAngle(v3(), axis, th, order)).toBeCloseToArray([a, b, c], 1e-11);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('reads a single-axis rotation back as that Euler angle', () => {
    expect(eulerFromAxisAngle(v3(), [0, 1, 0], 0.7, 'ZYX')).toBeCloseToArray([0, 0.7, 0], 1e-15);
    const axis = v3();
    expect(axisAngleFromEuler(axis, 0, 0, -0.7, 'ZYX')).toBeCloseTo(0.7, 15);
    expect(axis).toBeCloseToArray([-1, 0, 0], 1e-15);
    checkOutParam(eulerFromAxisAngle, v3, [[0, 1, 0], 0.7, 'ZYX'], [0], 1e-16);
  });

  it('gives zero angles for a zero axis', () => {
    expect(eulerFromAxisAngle(v3(), [0, 0, 0], 1, 'XYZ')).toBeCloseToArray([0, 0, 0], 0);
    const axis = v3();
    expect(axisAngleFromEuler(axis, 0, 0, 0, 'XYZ')).toBe(0);
    expect(quatToAxisAngle(axis, [0, 0, 0, 1])).toBe(0);
  });
});

describe('axis-angle readers', () => {
  it('leave their inputs untouched and write only the axis', () => {
    const q = [0.1, 0.2, 0.3, 0.9],
      m = mat3FromQuat(m3(), q),
      M = mat4FromQuat(m4(), q);
    const copies = [Array.from(q), Array.from(m), Array.from(M)];
    const axes = [v3(), v3(), v3(), v3()];
    const angles = [
      quatToAxisAngle(axes[0], q),
      mat3ToAxisAngle(axes[1], m),
      mat4ToAxisAngle(axes[2], M),
      axisAngleFromEuler(axes[3], 0.1, 0.2, 0.3, 'XYZ'),
    ];
    expect([Array.from(q), Array.from(m), Array.from(M)]).toEqual(copies);
    expect(angles[1]).toBeCloseTo(angles[0], 15);
    expect(angles[2]).toBeCloseTo(angles[0], 15);
    expect(axes[1]).toBeCloseToArray(axes[0], 1e-15);
    expect(axes[2]).toBeCloseToArray(axes[0], 1e-15);
    expect(quatFromAxisAngle(q4(), axes[3], angles[3])).toBeSameRotation(
      quatFromEuler(q4(), 0.1, 0.2, 0.3, 'XYZ'),
      1e-15,
    );
  });
});
