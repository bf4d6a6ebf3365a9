import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  ballJoint,
  createFkState,
  createSkeleton,
  fkFromLocal,
  fkLeafToRoot,
  forwardKinematics,
  freeJoint,
  hingeJoint,
  localFromTheta,
  mat3FromQuat,
  mat4FromRotationTranslation,
  planarArm,
  pointToWorld,
  quatFromAxisAngle,
  quatRotateVec3,
  serialChain,
  worldMatrices,
  type Skeleton,
} from '../../src/kinematics';
import { posedSkeleton, vec3 } from './arbitraries';
import { referenceLocal, referenceWorld, rotationBlock } from './reference-fk';

const S = Math.SQRT1_2;
const v3 = (s: { p: Float64Array }, i: number) => s.p.subarray(3 * i, 3 * i + 3);
const q4 = (a: Float64Array, i: number) => a.subarray(4 * i, 4 * i + 4);
const zRot = (phi: number) => [0, 0, Math.sin(phi / 2), Math.cos(phi / 2)];

/** A shoulder ball (order given), an elbow hinge about z, bones of length 1 along x. */
function arm3d(order: 'ZXY' | 'XYZ' = 'ZXY'): Skeleton {
  return createSkeleton([
    { name: 'shoulder', parent: null, offset: [0, 0, 0], dofs: ballJoint(order) },
    { name: 'elbow', parent: 0, offset: [1, 0, 0], dofs: hingeJoint('Z') },
    { name: 'hand', parent: 1, offset: [1, 0, 0] },
  ]);
}

describe('createFkState', () => {
  it('starts at R = Q = I, t = l, p = 0', () => {
    const arm = planarArm([1, 2]);
    const s = createFkState(arm);
    expect(s.R).toBeCloseToArray([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], 0);
    expect(s.Q).toBeCloseToArray(s.R, 0);
    expect(s.t).toBeCloseToArray([0, 0, 0, 1, 0, 0, 2, 0, 0], 0);
    expect(s.p).toBeCloseToArray(new Float64Array(9), 0);
  });
});

describe('forwardKinematics', () => {
  it('places a 2-link planar arm by hand-derived trigonometry', () => {
    // l = (1, 0.5); θ = (π/2, −π/2): the first bone points up, the second turns back to +x.
    const arm = planarArm([1, 0.5]);
    const s = forwardKinematics(arm, [Math.PI / 2, -Math.PI / 2], createFkState(arm));
    expect(v3(s, 1)).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(v3(s, 2)).toBeCloseToArray([0.5, 1, 0], 1e-15);
    expect(q4(s.Q, 2)).toBeSameRotation([0, 0, 0, 1], 1e-15);
  });

  it('places a 2-link arm at 45° + 45°: p₁ = (√½, √½), p₂ = p₁ + (0, 1)', () => {
    const arm = planarArm([1, 1]);
    const s = forwardKinematics(arm, [Math.PI / 4, Math.PI / 4], createFkState(arm));
    expect(v3(s, 1)).toBeCloseToArray([S, S, 0], 1e-15);
    expect(v3(s, 2)).toBeCloseToArray([S, S + 1, 0], 1e-15);
    expect(q4(s.Q, 1)).toBeSameRotation(zRot(Math.PI / 2), 1e-15);
  });

  it('places a 3-link planar arm folded by 90° at each joint: (0,0) (0,1) (−1,1) (−1,0)', () => {
    const arm = planarArm([1, 1, 1]);
    const s = forwardKinematics(arm, [Math.PI / 2, Math.PI / 2, Math.PI / 2], createFkState(arm));
    expect(s.p).toBeCloseToArray([0, 0, 0, 0, 1, 0, -1, 1, 0, -1, 0, 0], 1e-15);
    expect(q4(s.Q, 3)).toBeSameRotation(zRot((3 * Math.PI) / 2), 1e-15);
  });

  it('places a 3-link planar arm: p_end = Σ l_i (cos Σθ, sin Σθ)', () => {
    const l = [1, 2, 0.5];
    const th = [0.3, -0.7, 1.1];
    const arm = planarArm(l);
    const s = forwardKinematics(arm, th, createFkState(arm));
    let x = 0,
      y = 0,
      phi = 0;
    for (let i = 0; i < 3; i++) {
      expect(v3(s, i)).toBeCloseToArray([x, y, 0], 1e-15);
      phi += th[i];
      x += l[i] * Math.cos(phi);
      y += l[i] * Math.sin(phi);
    }
    expect(v3(s, 3)).toBeCloseToArray([x, y, 0], 1e-14);
    // Q_3 is a rotation about z by Σθ.
    expect(q4(s.Q, 3)).toBeSameRotation(zRot(phi), 1e-14);
  });

  it('places a 3D arm with a ZXY ball shoulder by hand', () => {
    const arm = arm3d('ZXY');
    const s = createFkState(arm);
    // Shoulder R = R_Z(90°) R_X(90°): x stays under R_X, then turns to y, so the elbow is at (0, 1, 0).
    // Elbow 90° about z: x → y, R_X takes y → z, R_Z keeps z, so the hand is one up in z.
    forwardKinematics(arm, [Math.PI / 2, Math.PI / 2, 0, Math.PI / 2], s);
    expect(v3(s, 1)).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(v3(s, 2)).toBeCloseToArray([0, 1, 1], 1e-15);
    // Shoulder R_Y(90°) alone turns x to −z.
    forwardKinematics(arm, [0, 0, Math.PI / 2, 0], s);
    expect(v3(s, 1)).toBeCloseToArray([0, 0, -1], 1e-15);
    expect(v3(s, 2)).toBeCloseToArray([0, 0, -2], 1e-15);
  });

  it('composes the ball in its own order: XYZ (90°, 0, 90°) differs from ZXY (90°, 90°, 0)', () => {
    // R_X(90°) R_Z(90°) x = R_X(90°) y = z.
    const arm = arm3d('XYZ');
    const s = forwardKinematics(arm, [Math.PI / 2, 0, Math.PI / 2, 0], createFkState(arm));
    expect(v3(s, 1)).toBeCloseToArray([0, 0, 1], 1e-15);
  });

  it('moves a free root in its parent frame, then rotates what hangs below it', () => {
    const sk = createSkeleton([
      { name: 'root', parent: null, offset: [0, 1, 0], dofs: freeJoint('ZXY') },
      { name: 'child', parent: 0, offset: [1, 0, 0] },
    ]);
    const s = forwardKinematics(sk, [1, 2, 3, Math.PI / 2, 0, 0], createFkState(sk));
    expect(v3(s, 0)).toBeCloseToArray([1, 3, 3], 1e-15);
    expect(v3(s, 1)).toBeCloseToArray([1, 4, 3], 1e-15);
  });

  it('applies a translation DOF after a rotation in the rotated frame (DOFs compose in order)', () => {
    const sk = createSkeleton([
      {
        name: 'a',
        parent: null,
        offset: [0, 0, 5],
        dofs: [
          { kind: 'rotation', axis: 'Z' },
          { kind: 'translation', axis: 'X' },
        ],
      },
    ]);
    const s = forwardKinematics(sk, [Math.PI / 2, 2], createFkState(sk));
    expect(s.t).toBeCloseToArray([0, 2, 5], 1e-15);
  });

  it('rotates about a negative principal axis the other way (−x at θ equals +x at −θ)', () => {
    const neg = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint([-1, 0, 0]) },
      { name: 'b', parent: 0, offset: [0, 1, 0] },
    ]);
    const pos = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint('X') },
      { name: 'b', parent: 0, offset: [0, 1, 0] },
    ]);
    const a = forwardKinematics(neg, [0.7], createFkState(neg));
    const b = forwardKinematics(pos, [-0.7], createFkState(pos));
    expect(a.p).toBeCloseToArray(b.p, 1e-15);
    expect(a.Q).toBeCloseToArray(b.Q, 1e-15);
  });

  it('rotates about a general axis as quatFromAxisAngle does', () => {
    const axis: [number, number, number] = [1, -2, 0.5];
    const sk = createSkeleton([{ name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint(axis) }]);
    const s = forwardKinematics(sk, [1.3], createFkState(sk));
    expect(s.Q).toBeSameRotation(quatFromAxisAngle(new Float64Array(4), axis, 1.3), 1e-15);
  });

  it('satisfies p_c = p_parent + Q_parent t_c, t_c from the DOFs by 4×4 matrices (translation DOFs too)', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const expectedP: number[] = [],
          expectedR: number[] = [],
          gotR: number[] = [];
        for (let c = 0; c < sk.jointCount; c++) {
          const T = referenceLocal(sk, theta, c);
          const tc = [T[12], T[13], T[14]];
          const par = sk.parents[c];
          expectedP.push(
            ...(par < 0 ? tc : Array.from(quatRotateVec3([0, 0, 0], q4(s.Q, par), tc), (v, k) => v + s.p[3 * par + k])),
          );
          // And the local rotation is the matrices' R_i.
          expectedR.push(...rotationBlock(T));
          gotR.push(...mat3FromQuat(new Float64Array(9), q4(s.R, c)));
        }
        expect(s.p).toBeCloseToArray(expectedP, 1e-13);
        expect(gotR).toBeCloseToArray(expectedR, 1e-14);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('agrees with a chain of 4×4 matrices W_i = W_parent T_i', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const W = referenceWorld(sk, theta);
        expect(s.p).toBeCloseToArray(
          W.flatMap((w) => [w[12], w[13], w[14]]),
          1e-12,
        );
        const gotQ = Array.from({ length: sk.jointCount }, (_, i) =>
          Array.from(mat3FromQuat(new Float64Array(9), q4(s.Q, i))),
        ).flat();
        expect(gotQ).toBeCloseToArray(W.flatMap(rotationBlock), 1e-13);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('keeps every Q_i and R_i a unit quaternion', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const s = forwardKinematics(sk, theta, createFkState(sk));
        for (let i = 0; i < sk.jointCount; i++) {
          expect(q4(s.Q, i)).toBeUnitQuaternion(1e-14);
          expect(q4(s.R, i)).toBeUnitQuaternion(1e-14);
        }
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('keeps Q unit down a 2,000-joint chain of ball joints', () => {
    const sk = serialChain({ lengths: new Array(2000).fill(0.01), joint: 'ball', order: 'YZX' });
    const theta = Float64Array.from({ length: sk.dofCount }, (_, k) => Math.sin(k * 1.7) * 2);
    const s = forwardKinematics(sk, theta, createFkState(sk));
    expect(q4(s.Q, 2000)).toBeUnitQuaternion(1e-12);
    expect(s.p.every(Number.isFinite)).toBe(true);
  });

  it('writes into the given state and returns it, reusing its arrays', () => {
    const arm = planarArm([1, 1]);
    const s = createFkState(arm);
    const arrays = [s.R, s.t, s.Q, s.p];
    expect(forwardKinematics(arm, [0.1, 0.2], s)).toBe(s);
    forwardKinematics(arm, [0.3, 0.4], s);
    expect([s.R, s.t, s.Q, s.p]).toEqual(arrays);
    expect(s.R).toBe(arrays[0]);
    expect(v3(s, 2)).toBeCloseToArray([Math.cos(0.3) + Math.cos(0.7), Math.sin(0.3) + Math.sin(0.7), 0], 1e-15);
  });

  it('refuses θ that is too short and a state made for another skeleton', () => {
    const arm = planarArm([1, 1]);
    expect(() => forwardKinematics(arm, [0.1], createFkState(arm))).toThrow('θ has 1 values, the skeleton has 2 DOFs');
    expect(() => forwardKinematics(arm, [0.1, 0.2], createFkState(planarArm([1])))).toThrow(
      'the FK state holds 2 joints, the skeleton has 3',
    );
    expect(() => fkFromLocal(arm, createFkState(planarArm([1])))).toThrow(RangeError);
  });
});

describe('localFromTheta', () => {
  it('decodes each joint to R_i and t_i without touching Q and p', () => {
    const arm = planarArm([1, 2]);
    const s = createFkState(arm);
    localFromTheta(arm, [Math.PI / 2, 0], s);
    expect(q4(s.R, 0)).toBeSameRotation([0, 0, S, S], 1e-15);
    expect(s.t).toBeCloseToArray([0, 0, 0, 1, 0, 0, 2, 0, 0], 0);
    expect(s.p).toBeCloseToArray(new Float64Array(9), 0);
  });
});

describe('fkFromLocal', () => {
  it('composes decoded local transforms: Q_i = Q_parent R_i, p_i = p_parent + Q_parent t_i', () => {
    const arm = planarArm([1, 1]);
    const s = createFkState(arm);
    s.R.set([0, 0, S, S], 0); // 90° at the base
    s.R.set([0, 0, -S, S], 4); // −90° at the elbow
    fkFromLocal(arm, s);
    expect(v3(s, 1)).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(v3(s, 2)).toBeCloseToArray([1, 1, 0], 1e-15);
  });
});

describe('pointToWorld', () => {
  it('maps x₀ = 0 to p_k and x₀ to p_k + Q_k x₀ (out may alias x₀)', () => {
    const arm = planarArm([1, 0.5]);
    const s = forwardKinematics(arm, [Math.PI / 2, -Math.PI / 2], createFkState(arm));
    expect(pointToWorld(s, 1, [0, 0, 0], [0, 0, 0])).toBeCloseToArray([0, 1, 0], 1e-15);
    const x = [0.5, 0.25, 0];
    expect(pointToWorld(s, 1, x, x)).toBe(x);
    expect(x).toBeCloseToArray([0.5, 1.25, 0], 1e-15);
  });
});

describe('fkLeafToRoot', () => {
  it('gives the same point as root-to-leaf, x = p_k + Q_k x₀', () => {
    const arm = planarArm([1, 2, 0.5]);
    const s = createFkState(arm);
    forwardKinematics(arm, [0.3, -0.7, 1.1], s);
    const x0 = [0.1, 0.2, 0.3];
    const a = pointToWorld(s, 2, x0, [0, 0, 0]);
    localFromTheta(arm, [0.3, -0.7, 1.1], s);
    const b = fkLeafToRoot(arm, s, 2, x0, [0, 0, 0]);
    expect(b).toBeCloseToArray(a, 1e-14);
  });

  it('equals root-to-leaf to 1e-12 on random skeletons, joints and points', () => {
    fc.assert(
      fc.property(posedSkeleton(), fc.nat(), vec3(2), ([sk, theta], kPick, x0) => {
        const k = kPick % sk.jointCount;
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const rootToLeaf = pointToWorld(s, k, x0, [0, 0, 0]);
        // A fresh state that has only the local transforms: leaf-to-root must not need Q or p.
        const local = createFkState(sk);
        localFromTheta(sk, theta, local);
        expect(fkLeafToRoot(sk, local, k, x0, new Float64Array(3))).toBeCloseToArray(rootToLeaf, 1e-12);
      }),
      { seed: 42, numRuns: 500 },
    );
  });

  it('reports x after each step, from joint k up to the root', () => {
    const arm = planarArm([1, 0.5]);
    const s = createFkState(arm);
    localFromTheta(arm, [Math.PI / 2, -Math.PI / 2], s);
    const seen: [number, number[]][] = [];
    const out = fkLeafToRoot(arm, s, 1, [0.5, 0, 0], [0, 0, 0], (i, x) => seen.push([i, Array.from(x)]));
    // x ← t₁ + R₁ x: R₁ (0.5, 0, 0) = (0, −0.5, 0), plus (1, 0, 0); then R₀ turns it by 90°.
    expect(seen.map(([i]) => i)).toEqual([1, 0]);
    expect(seen[0][1]).toBeCloseToArray([1, -0.5, 0], 1e-15);
    expect(seen[1][1]).toBeCloseToArray([0.5, 1, 0], 1e-15);
    expect(out).toBeCloseToArray([0.5, 1, 0], 1e-15);
  });

  it('works with out aliasing x₀, and refuses a joint that does not exist', () => {
    const arm = planarArm([1]);
    const s = createFkState(arm);
    localFromTheta(arm, [Math.PI / 2], s);
    const x = [1, 0, 0];
    expect(fkLeafToRoot(arm, s, 1, x, x)).toBe(x);
    expect(x).toBeCloseToArray([0, 2, 0], 1e-15);
    expect(() => fkLeafToRoot(arm, s, 2, [0, 0, 0], [0, 0, 0])).toThrow('no joint 2: the skeleton has 2 joints');
    expect(() => fkLeafToRoot(arm, s, -1, [0, 0, 0], [0, 0, 0])).toThrow(RangeError);
  });
});

describe('worldMatrices', () => {
  it('writes [Q_i p_i; 0 1] per joint, column-major', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const out = new Float64Array(16 * sk.jointCount);
        expect(worldMatrices(sk, s, out)).toBe(out);
        for (let i = 0; i < sk.jointCount; i++) {
          expect(out.subarray(16 * i, 16 * i + 16)).toBeCloseToArray(
            mat4FromRotationTranslation(new Float64Array(16), q4(s.Q, i), v3(s, i)),
            1e-15,
          );
        }
      }),
      { seed: 42, numRuns: 100 },
    );
  });

  it('refuses an output that is too short', () => {
    const arm = planarArm([1]);
    expect(() => worldMatrices(arm, createFkState(arm), new Float64Array(16))).toThrow(
      'out holds 1 matrices, the skeleton has 2 joints',
    );
  });
});
