import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  createFkState,
  fkFromLocal,
  forwardKinematics,
  mat3FromQuat,
  orientationsFromRotations,
  planarArm,
  quatCreate,
  quatMultiply,
  relativeRotation,
  rotationsFromOrientations,
} from '../../src/kinematics';
import { posedSkeleton, skeleton, unitQuat } from './arbitraries';

const q4 = (a: ArrayLike<number>, i: number) => Array.from({ length: 4 }, (_, k) => a[4 * i + k]);

/** Random unit orientations, one per joint of a random skeleton. */
const orientedSkeleton = skeleton().chain((sk) =>
  fc.tuple(
    fc.constant(sk),
    fc
      .array(unitQuat, { minLength: sk.jointCount, maxLength: sk.jointCount })
      .map((qs) => Float64Array.from(qs.flat())),
  ),
);

describe('rotationsFromOrientations', () => {
  it('recovers the local rotations FK started from: R_i = Q_parentᵀ Q_i', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const R = rotationsFromOrientations(sk, s.Q, new Float64Array(4 * sk.jointCount));
        // Same sign too: Q̄_parent (Q_parent R_i) = R_i exactly in quaternion algebra.
        expect(R).toBeCloseToArray(s.R, 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('round-trips orientations → rotations → orientations', () => {
    fc.assert(
      fc.property(orientedSkeleton, ([sk, Q]) => {
        const R = rotationsFromOrientations(sk, Q, new Float64Array(Q.length));
        expect(orientationsFromRotations(sk, R, new Float64Array(Q.length))).toBeCloseToArray(Q, 1e-14);
        // FK's own composition agrees with orientationsFromRotations.
        const s = createFkState(sk);
        s.R.set(R);
        fkFromLocal(sk, s);
        expect(s.Q).toBeCloseToArray(Q, 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('works in place (outR = Q), children before parents', () => {
    fc.assert(
      fc.property(orientedSkeleton, ([sk, Q]) => {
        const expected = rotationsFromOrientations(sk, Q, new Float64Array(Q.length));
        const inPlace = Float64Array.from(Q);
        expect(rotationsFromOrientations(sk, inPlace, inPlace)).toBe(inPlace);
        expect(inPlace).toBeCloseToArray(expected, 0);
      }),
      { seed: 42, numRuns: 100 },
    );
  });

  it('gives the hand-derived hinge angles of a planar arm', () => {
    const arm = planarArm([1, 1, 1]);
    const th = [0.4, -1.1, 0.6];
    const s = forwardKinematics(arm, th, createFkState(arm));
    const R = rotationsFromOrientations(arm, s.Q, new Float64Array(16));
    th.forEach((t, i) => expect(q4(R, i)).toBeSameRotation([0, 0, Math.sin(t / 2), Math.cos(t / 2)], 1e-15));
  });

  it('refuses arrays too short for the skeleton', () => {
    const arm = planarArm([1]);
    expect(() => rotationsFromOrientations(arm, new Float64Array(4), new Float64Array(8))).toThrow(
      'Q holds 1 quaternions, the skeleton has 2 joints',
    );
    expect(() => orientationsFromRotations(arm, new Float64Array(8), new Float64Array(4))).toThrow(
      'outQ holds 1 quaternions, the skeleton has 2 joints',
    );
  });
});

describe('orientationsFromRotations', () => {
  it('works in place (outQ = R), parents before children', () => {
    fc.assert(
      fc.property(orientedSkeleton, ([sk, R]) => {
        const expected = orientationsFromRotations(sk, R, new Float64Array(R.length));
        const inPlace = Float64Array.from(R);
        expect(orientationsFromRotations(sk, inPlace, inPlace)).toBe(inPlace);
        expect(inPlace).toBeCloseToArray(expected, 0);
      }),
      { seed: 42, numRuns: 100 },
    );
  });
});

describe('relativeRotation', () => {
  it('satisfies Q_j R_i^j = Q_i, and is R_i for the parent, Q_i for the world and I for itself', () => {
    fc.assert(
      fc.property(orientedSkeleton, fc.nat(), fc.nat(), ([sk, Q], a, b) => {
        const i = a % sk.jointCount,
          j = b % sk.jointCount;
        const Rij = relativeRotation(Q, i, j, [0, 0, 0, 0]);
        expect(quatMultiply([0, 0, 0, 0], q4(Q, j), Rij)).toBeCloseToArray(q4(Q, i), 1e-15);
        expect(relativeRotation(Q, i, -1, [0, 0, 0, 0])).toEqual(q4(Q, i));
        expect(relativeRotation(Q, i, i, [0, 0, 0, 0])).toBeCloseToArray([0, 0, 0, 1], 1e-15);
        const R = rotationsFromOrientations(sk, Q, new Float64Array(Q.length));
        if (sk.parents[i] >= 0)
          expect(relativeRotation(Q, i, sk.parents[i], [0, 0, 0, 0])).toBeCloseToArray(q4(R, i), 0);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('is the product of the local rotations between an ancestor j and i: R_i^j = R_{j+1} ⋯ R_i', () => {
    fc.assert(
      fc.property(posedSkeleton(), fc.nat(), fc.nat(), ([sk, theta], a, b) => {
        const i = a % sk.jointCount;
        const path: number[] = [];
        for (let k = i; k >= 0; k = sk.parents[k]) path.unshift(k);
        const j = path[b % path.length];
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const product = quatCreate();
        for (const k of path.slice(path.indexOf(j) + 1)) quatMultiply(product, product, q4(s.R, k));
        expect(relativeRotation(s.Q, i, j, [0, 0, 0, 0])).toBeSameRotation(product, 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('matches the lecture’s matrix form Q_jᵀ Q_i', () => {
    fc.assert(
      fc.property(orientedSkeleton, fc.nat(), fc.nat(), ([sk, Q], a, b) => {
        const i = a % sk.jointCount,
          j = b % sk.jointCount;
        const Mi = mat3FromQuat(new Float64Array(9), q4(Q, i)),
          Mj = mat3FromQuat(new Float64Array(9), q4(Q, j));
        const expected = new Float64Array(9);
        // (Q_jᵀ Q_i)_rc = Σ_k (Q_j)_kr (Q_i)_kc, column-major m[c·3 + r].
        for (let r = 0; r < 3; r++)
          for (let c = 0; c < 3; c++) for (let k = 0; k < 3; k++) expected[c * 3 + r] += Mj[r * 3 + k] * Mi[c * 3 + k];
        expect(mat3FromQuat(new Float64Array(9), relativeRotation(Q, i, j, [0, 0, 0, 0]))).toBeCloseToArray(
          expected,
          1e-14,
        );
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('gives the rotation about z by θ₁ + θ₂ between the end (joint 3) and joint 0 of a planar arm', () => {
    const arm = planarArm([1, 1, 1]);
    const th = [0.4, -1.1, 0.6];
    const s = forwardKinematics(arm, th, createFkState(arm));
    const phi = th[1] + th[2];
    expect(relativeRotation(s.Q, 3, 0, [0, 0, 0, 0])).toBeSameRotation(
      [0, 0, Math.sin(phi / 2), Math.cos(phi / 2)],
      1e-15,
    );
  });
});
