import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { checkOutParam } from '../test-utils';
import {
  quatAngleBetween,
  quatCanonical,
  quatConjugate,
  quatConjugateMultiply,
  quatCopy,
  quatCreate,
  quatDot,
  quatFromAxisAngle,
  quatFromRotationVector,
  quatFromUnitVectors,
  quatFromValues,
  quatIdentity,
  quatInvert,
  quatLength,
  quatMultiply,
  quatNormalize,
  quatRotateVec3,
  quatSlerp,
  quatToAxisAngle,
  quatToRotationVector,
} from '../../src/kinematics';
import { angle, unitQuat, vec3 } from './arbitraries';

const S = Math.SQRT1_2;
const q4 = () => new Float64Array(4);
const v3 = () => new Float64Array(3);
const qa = [0.1, -0.5, 0.3, 0.8];
const qb = [-0.4, 0.2, 0.7, 0.1];

describe('quatCreate', () => {
  it('makes a Float64Array identity', () => {
    const q = quatCreate();
    expect(q).toBeInstanceOf(Float64Array);
    expect(q).toBeCloseToArray([0, 0, 0, 1], 0);
  });
});

describe('quatFromValues', () => {
  it('stores the values as given, without normalising', () => {
    expect(quatFromValues(1, 2, 3, 4)).toBeCloseToArray([1, 2, 3, 4], 0);
  });
});

describe('quatCopy', () => {
  it('reads the quaternion at an offset of a packed array', () => {
    const packed = [0, 0, 0, 1, 0.5, 0.5, 0.5, 0.5];
    expect(quatCopy(q4(), packed, 4)).toBeCloseToArray([0.5, 0.5, 0.5, 0.5], 0);
    checkOutParam(quatCopy, q4, [qa], [0]);
  });
});

describe('quatIdentity', () => {
  it('writes [0, 0, 0, 1] and returns out', () => {
    const out = [1, 2, 3, 4];
    expect(quatIdentity(out)).toBe(out);
    expect(out).toEqual([0, 0, 0, 1]);
  });
});

describe('quatMultiply', () => {
  it('composes rotations: q_z(90°) q_x(90°) takes x to y and y to z', () => {
    const qz = quatFromAxisAngle(q4(), [0, 0, 1], Math.PI / 2);
    const qx = quatFromAxisAngle(q4(), [1, 0, 0], Math.PI / 2);
    const q = quatMultiply(q4(), qz, qx);
    // Apply q_x first (x stays x), then q_z (x → y).
    expect(quatRotateVec3(v3(), q, [1, 0, 0])).toBeCloseToArray([0, 1, 0], 1e-15);
    // y → z under q_x, z stays z under q_z.
    expect(quatRotateVec3(v3(), q, [0, 1, 0])).toBeCloseToArray([0, 0, 1], 1e-15);
  });

  it('rotating by a·b equals rotating by b then by a', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, vec3(), (a, b, v) => {
        const ab = quatMultiply(q4(), a, b);
        const direct = quatRotateVec3(v3(), ab, v);
        const twice = quatRotateVec3(v3(), a, quatRotateVec3(v3(), b, v));
        expect(direct).toBeCloseToArray(twice, 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('keeps unit quaternions unit', () => {
    fc.assert(
      fc.property(fc.array(unitQuat, { minLength: 1, maxLength: 50 }), (qs) => {
        const q = quatCreate();
        for (const r of qs) quatMultiply(q, q, r);
        expect(q).toBeUnitQuaternion(1e-13);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('follows the out-param contract, out may alias a or b', () => {
    checkOutParam(quatMultiply, q4, [qa, qb], [0, 1], 1e-16);
  });
});

describe('quatConjugate', () => {
  it('inverts a unit quaternion: q q̄ = I', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(quatMultiply(q4(), q, quatConjugate(q4(), q))).toBeSameRotation([0, 0, 0, 1], 1e-15);
      }),
      { seed: 42, numRuns: 100 },
    );
    checkOutParam(quatConjugate, q4, [qa], [0]);
  });
});

describe('quatInvert', () => {
  it('inverts any non-zero quaternion: q q⁻¹ = (0, 0, 0, 1) exactly, not just up to sign', () => {
    const q = [0.3, -1.2, 2, 0.5];
    expect(quatMultiply(q4(), q, quatInvert(q4(), q))).toBeCloseToArray([0, 0, 0, 1], 1e-15);
    checkOutParam(quatInvert, q4, [q], [0], 1e-16);
  });

  it('gives the identity for a zero or non-finite quaternion', () => {
    expect(quatInvert(q4(), [0, 0, 0, 0])).toBeCloseToArray([0, 0, 0, 1], 0);
    expect(quatInvert(q4(), [NaN, 0, 0, 1])).toBeCloseToArray([0, 0, 0, 1], 0);
  });
});

describe('quatConjugateMultiply', () => {
  it('equals conjugate(a) · b', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, (a, b) => {
        const expected = quatMultiply(q4(), quatConjugate(q4(), a), b);
        expect(quatConjugateMultiply(q4(), a, b)).toBeCloseToArray(expected, 1e-15);
      }),
      { seed: 42, numRuns: 100 },
    );
    checkOutParam(quatConjugateMultiply, q4, [qa, qb], [0, 1], 1e-16);
  });
});

describe('quatDot', () => {
  it('is 1 for a unit quaternion with itself and −1 against its negative', () => {
    const q = quatNormalize(q4(), qa);
    expect(quatDot(q, q)).toBeCloseTo(1, 15);
    expect(quatDot(q, [-q[0], -q[1], -q[2], -q[3]])).toBeCloseTo(-1, 15);
  });
});

describe('quatLength', () => {
  it('is the Euclidean norm of the four components', () => {
    expect(quatLength([1, 2, 2, 4])).toBeCloseTo(5, 15);
  });
});

describe('quatNormalize', () => {
  it('makes any non-zero quaternion unit without changing its rotation', () => {
    fc.assert(
      fc.property(unitQuat, fc.double({ min: 1e-6, max: 1e6, noNaN: true }), (q, s) => {
        const n = quatNormalize(q4(), [s * q[0], s * q[1], s * q[2], s * q[3]]);
        expect(n).toBeUnitQuaternion(1e-15);
        expect(n).toBeCloseToArray(q, 1e-15);
      }),
      { seed: 42, numRuns: 100 },
    );
    checkOutParam(quatNormalize, q4, [qa], [0]);
  });

  it('falls back to the identity for zero, NaN and infinite input', () => {
    expect(quatNormalize(q4(), [0, 0, 0, 0])).toBeCloseToArray([0, 0, 0, 1], 0);
    expect(quatNormalize(q4(), [NaN, 1, 0, 0])).toBeCloseToArray([0, 0, 0, 1], 0);
    expect(quatNormalize(q4(), [Infinity, 1, 0, 0])).toBeCloseToArray([0, 0, 0, 1], 0);
  });
});

describe('quatCanonical', () => {
  it('picks the sign with w ≥ 0 and keeps the rotation', () => {
    expect(quatCanonical(q4(), [0.1, 0.2, 0.3, -0.9])).toBeCloseToArray([-0.1, -0.2, -0.3, 0.9], 0);
    expect(quatCanonical(q4(), [0.1, 0.2, 0.3, 0.9])).toBeCloseToArray([0.1, 0.2, 0.3, 0.9], 0);
    checkOutParam(quatCanonical, q4, [[0.1, 0.2, 0.3, -0.9]], [0]);
  });

  it('makes q and −q identical, also at w = 0', () => {
    fc.assert(
      fc.property(unitQuat, fc.boolean(), (q, zeroW) => {
        const p = zeroW ? quatNormalize(q4(), [q[0], q[1], q[2], 0]) : Float64Array.from(q);
        const neg = [-p[0], -p[1], -p[2], -p[3]];
        expect(quatCanonical(q4(), p)).toBeCloseToArray(quatCanonical(q4(), neg), 0);
      }),
      { seed: 42, numRuns: 100 },
    );
  });
});

describe('quatFromAxisAngle', () => {
  it('gives (sin(θ/2) a, cos(θ/2)) for a hand-checked case', () => {
    expect(quatFromAxisAngle(q4(), [0, 0, 1], Math.PI / 2)).toBeCloseToArray([0, 0, S, S], 1e-15);
    expect(quatFromAxisAngle(q4(), [1, 0, 0], Math.PI)).toBeCloseToArray([1, 0, 0, 0], 1e-15);
  });

  it('normalises a non-unit axis', () => {
    expect(quatFromAxisAngle(q4(), [0, 0, 5], Math.PI / 2)).toBeCloseToArray([0, 0, S, S], 1e-15);
  });

  it('gives the identity for a zero or non-finite axis', () => {
    expect(quatFromAxisAngle(q4(), [0, 0, 0], 1)).toBeCloseToArray([0, 0, 0, 1], 0);
    expect(quatFromAxisAngle(q4(), [Infinity, 0, 0], 1)).toBeCloseToArray([0, 0, 0, 1], 0);
    expect(quatFromAxisAngle(q4(), [NaN, 0, 0], 1)).toBeCloseToArray([0, 0, 0, 1], 0);
  });

  it('follows the out-param contract', () => {
    checkOutParam(quatFromAxisAngle, q4, [[1, 2, 3], 0.7]);
  });
});

describe('quatToAxisAngle', () => {
  it('round-trips with quatFromAxisAngle for angles in (0, π)', () => {
    fc.assert(
      fc.property(
        vec3().filter((v) => Math.hypot(...v) > 0.1),
        fc.double({ min: 1e-6, max: Math.PI - 1e-6, noNaN: true }),
        (a, th) => {
          const q = quatFromAxisAngle(q4(), a, th);
          const axisOut = v3();
          const thOut = quatToAxisAngle(axisOut, q);
          const n = Math.hypot(...a);
          expect(thOut).toBeCloseTo(th, 12);
          expect(axisOut).toBeCloseToArray([a[0] / n, a[1] / n, a[2] / n], 1e-9);
        },
      ),
      { seed: 42, numRuns: 200 },
    );
  });

  it('treats q and −q alike: the angle is in [0, π]', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const a1 = v3(),
          a2 = v3();
        const t1 = quatToAxisAngle(a1, q);
        const t2 = quatToAxisAngle(a2, [-q[0], -q[1], -q[2], -q[3]]);
        expect(t1).toBeGreaterThanOrEqual(0);
        expect(t1).toBeLessThanOrEqual(Math.PI);
        expect(t2).toBeCloseTo(t1, 14);
        expect(a2).toBeCloseToArray(a1, 1e-12);
      }),
      { seed: 42, numRuns: 100 },
    );
  });

  it('ignores the length of a non-unit quaternion', () => {
    const axisOut = v3();
    expect(quatToAxisAngle(axisOut, [0, 0, 3 * S, 3 * S])).toBeCloseTo(Math.PI / 2, 15);
    expect(axisOut).toBeCloseToArray([0, 0, 1], 1e-15);
  });

  it('returns the x axis and angle 0 for the identity, a zero and a NaN quaternion', () => {
    for (const q of [
      [0, 0, 0, 1],
      [0, 0, 0, -1],
      [0, 0, 0, 0],
      [NaN, 0, 0, 1],
    ]) {
      const axisOut = v3();
      expect(quatToAxisAngle(axisOut, q)).toBe(0);
      expect(axisOut).toBeCloseToArray([1, 0, 0], 0);
    }
  });

  it('is accurate at π, where acos(w) would not be', () => {
    const th = Math.PI - 1e-9;
    expect(quatToAxisAngle(v3(), quatFromAxisAngle(q4(), [0, 1, 0], th))).toBeCloseTo(th, 15);
  });
});

describe('quatFromRotationVector', () => {
  it('is the rotation by ‖v‖ about v', () => {
    fc.assert(
      fc.property(vec3(3), (v) => {
        const th = Math.hypot(...v);
        const expected = quatFromAxisAngle(q4(), v, th);
        expect(quatFromRotationVector(q4(), v)).toBeSameRotation(th === 0 ? [0, 0, 0, 1] : expected, 1e-15);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('is smooth through zero: tiny vectors give unit quaternions near the identity, no NaN', () => {
    expect(quatFromRotationVector(q4(), [0, 0, 0])).toBeCloseToArray([0, 0, 0, 1], 0);
    const q = quatFromRotationVector(q4(), [1e-10, -2e-10, 0]);
    expect(q).toBeCloseToArray([5e-11, -1e-10, 0, 1], 1e-20);
    expect(q).toBeUnitQuaternion(1e-16);
  });

  it('round-trips with quatToRotationVector for ‖v‖ < π', () => {
    fc.assert(
      fc.property(vec3(1.8), (v) => {
        expect(quatToRotationVector(v3(), quatFromRotationVector(q4(), v))).toBeCloseToArray(v, 1e-12);
      }),
      { seed: 42, numRuns: 200 },
    );
    checkOutParam(quatFromRotationVector, q4, [[0.1, 0.2, 0.3]]);
    checkOutParam(quatToRotationVector, v3, [qa]);
  });
});

describe('quatRotateVec3', () => {
  it('rotates x by 90° about z to y', () => {
    expect(quatRotateVec3(v3(), [0, 0, S, S], [1, 0, 0])).toBeCloseToArray([0, 1, 0], 1e-15);
  });

  it('keeps lengths', () => {
    fc.assert(
      fc.property(unitQuat, vec3(), (q, v) => {
        expect(Math.hypot(...quatRotateVec3(v3(), q, v))).toBeCloseTo(Math.hypot(...v), 14);
      }),
      { seed: 42, numRuns: 100 },
    );
  });

  it('follows the out-param contract, out may alias v', () => {
    checkOutParam(quatRotateVec3, v3, [quatNormalize(q4(), qa), [1, -2, 3]], [1], 1e-15);
  });
});

describe('quatFromUnitVectors', () => {
  const nonZero = vec3().filter((v) => Math.hypot(...v) > 0.1);
  const unit = (v: ArrayLike<number>) => {
    const n = Math.hypot(v[0], v[1], v[2]);
    return [v[0] / n, v[1] / n, v[2] / n];
  };

  it('turns a into b along the shortest arc', () => {
    fc.assert(
      fc.property(nonZero, nonZero, (a, b) => {
        const q = quatFromUnitVectors(q4(), a, b);
        expect(q).toBeUnitQuaternion(1e-14);
        // Nearly opposite vectors are ill-conditioned: the axis of â × b̂ is only known
        // to ~1e-16/‖â + b̂‖, so the image is exact to 1e-8 in the worst case.
        expect(quatRotateVec3(v3(), q, unit(a))).toBeCloseToArray(unit(b), 1e-8);
        // Shortest arc: the angle is the angle between the vectors, atan2(‖a × b‖, a · b).
        const c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        const between = Math.atan2(Math.hypot(c[0], c[1], c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
        expect(quatToAxisAngle(v3(), q)).toBeCloseTo(between, 8);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('is exact to rounding for vectors that are not nearly opposite', () => {
    fc.assert(
      fc.property(nonZero, nonZero, (a, b) => {
        fc.pre(Math.hypot(...unit(a).map((x, i) => x + unit(b)[i])) > 0.1);
        expect(quatRotateVec3(v3(), quatFromUnitVectors(q4(), a, b), unit(a))).toBeCloseToArray(unit(b), 1e-14);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('keeps its digits for nearly opposite vectors (δ = 1e-6 from antiparallel)', () => {
    const b = unit([1, 1e-6, 0]);
    const q = quatFromUnitVectors(q4(), [-1, 0, 0], b);
    expect(quatRotateVec3(v3(), q, [-1, 0, 0])).toBeCloseToArray(b, 1e-10);
  });

  it('turns a vector into its opposite by π about a perpendicular axis', () => {
    for (const a of [
      [1, 0, 0],
      [0, 2, 0],
      [0, 0, -1],
      [1, 1, 1],
    ]) {
      const q = quatFromUnitVectors(q4(), a, [-a[0], -a[1], -a[2]]);
      expect(quatRotateVec3(v3(), q, a)).toBeCloseToArray([-a[0], -a[1], -a[2]], 1e-15);
      expect(quatToAxisAngle(v3(), q)).toBeCloseTo(Math.PI, 15);
    }
  });

  it('gives the identity for a zero vector', () => {
    expect(quatFromUnitVectors(q4(), [0, 0, 0], [1, 0, 0])).toBeCloseToArray([0, 0, 0, 1], 0);
    checkOutParam(quatFromUnitVectors, q4, [
      [1, 0, 0],
      [0, 1, 0],
    ]);
  });
});

describe('quatSlerp', () => {
  it('goes from a (t = 0) to b (t = 1) at constant angular speed', () => {
    const a = quatFromAxisAngle(q4(), [0, 0, 1], 0.2);
    const b = quatFromAxisAngle(q4(), [0, 0, 1], 1.4);
    expect(quatSlerp(q4(), a, b, 0)).toBeSameRotation(a, 1e-15);
    expect(quatSlerp(q4(), a, b, 1)).toBeSameRotation(b, 1e-15);
    expect(quatSlerp(q4(), a, b, 0.25)).toBeSameRotation(quatFromAxisAngle(q4(), [0, 0, 1], 0.5), 1e-15);
  });

  it('takes the shorter arc when a · b < 0', () => {
    const a = quatFromAxisAngle(q4(), [0, 1, 0], 0.1);
    const b = quatFromAxisAngle(q4(), [0, 1, 0], -0.1);
    const negB = [-b[0], -b[1], -b[2], -b[3]];
    expect(quatSlerp(q4(), a, negB, 0.5)).toBeSameRotation([0, 0, 0, 1], 1e-15);
  });

  it('stays unit and splits the angle in proportion t : 1 − t', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        const q = quatSlerp(q4(), a, b, t);
        expect(q).toBeUnitQuaternion(1e-14);
        const total = quatAngleBetween(a, b);
        expect(quatAngleBetween(a, q)).toBeCloseTo(t * total, 7);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('follows the out-param contract, out may alias a or b', () => {
    checkOutParam(quatSlerp, q4, [quatNormalize(q4(), qa), quatNormalize(q4(), qb), 0.3], [0, 1], 1e-16);
  });
});

describe('quatAngleBetween', () => {
  it('is the angle of āb, the same for −b, in [0, π]', () => {
    fc.assert(
      fc.property(unitQuat, angle(), (a, th) => {
        const b = quatMultiply(q4(), a, quatFromAxisAngle(q4(), [1, 2, 3], th));
        expect(quatAngleBetween(a, b)).toBeCloseTo(Math.abs(th), 12);
        expect(quatAngleBetween(a, [-b[0], -b[1], -b[2], -b[3]])).toBeCloseTo(Math.abs(th), 12);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('resolves tiny angles that 2 acos|a·b| would round to zero', () => {
    const a = quatFromAxisAngle(q4(), [0, 0, 1], 0.3);
    const b = quatFromAxisAngle(q4(), [0, 0, 1], 0.3 + 1e-9);
    expect(quatAngleBetween(a, b)).toBeCloseTo(1e-9, 15);
  });

  it('gives 0 rather than NaN for non-finite input', () => {
    expect(quatAngleBetween([NaN, 0, 0, 1], [0, 0, 0, 1])).toBe(0);
  });
});
