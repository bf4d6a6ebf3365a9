/**
 * three.js's scene graph as an independent FK: an Object3D per joint (and one per DOF
 * under it), position and quaternion set from the skeleton, updateMatrixWorld, then
 * the world transforms compared with ours. No code is shared with src/kinematics.
 */
import fc from 'fast-check';
import { Object3D, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import { createFkState, fkFromLocal, forwardKinematics, worldMatrices, type Skeleton } from '../../src/kinematics';
import { posedSkeleton, skeleton, unitQuat, vec3 } from './arbitraries';

/** Joint i's frame is the last of a chain: offset object, then one object per DOF. */
function sceneFromTheta(sk: Skeleton, theta: ArrayLike<number>): { scene: Object3D; frames: Object3D[] } {
  const scene = new Object3D();
  const frames: Object3D[] = [];
  for (const j of sk.joints) {
    let frame = new Object3D();
    frame.position.set(j.offset[0], j.offset[1], j.offset[2]);
    (j.parent < 0 ? scene : frames[j.parent]).add(frame);
    for (const d of j.dofs) {
      const child = new Object3D();
      const th = theta[d.index];
      const axis = new Vector3(d.axis[0], d.axis[1], d.axis[2]);
      if (d.kind === 'rotation') child.quaternion.setFromAxisAngle(axis, th);
      else child.position.copy(axis.multiplyScalar(th));
      frame.add(child);
      frame = child;
    }
    frames.push(frame);
  }
  scene.updateMatrixWorld(true);
  return { scene, frames };
}

function expectSameWorld(sk: Skeleton, frames: Object3D[], s: { Q: Float64Array; p: Float64Array }, tol: number): void {
  const p = new Vector3(),
    q = new Quaternion();
  for (let i = 0; i < sk.jointCount; i++) {
    frames[i].getWorldPosition(p);
    frames[i].getWorldQuaternion(q);
    expect(s.p.subarray(3 * i, 3 * i + 3)).toBeCloseToArray([p.x, p.y, p.z], tol);
    expect(s.Q.subarray(4 * i, 4 * i + 4)).toBeSameRotation([q.x, q.y, q.z, q.w], tol);
  }
}

describe('forwardKinematics', () => {
  it('agrees with three.js Object3D hierarchies on random skeletons (every joint type)', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const { frames } = sceneFromTheta(sk, theta);
        expectSameWorld(sk, frames, s, 1e-12);
      }),
      { seed: 42, numRuns: 200 },
    );
  });
});

describe('fkFromLocal', () => {
  it('agrees with three.js when each joint is one Object3D with position t_i and quaternion R_i', () => {
    const posed = skeleton(10).chain((sk) =>
      fc.tuple(
        fc.constant(sk),
        fc.array(unitQuat, { minLength: sk.jointCount, maxLength: sk.jointCount }),
        fc.array(vec3(2), { minLength: sk.jointCount, maxLength: sk.jointCount }),
      ),
    );
    fc.assert(
      fc.property(posed, ([sk, Rs, ts]) => {
        const s = createFkState(sk);
        const frames: Object3D[] = [];
        const scene = new Object3D();
        sk.joints.forEach((j, i) => {
          s.R.set(Rs[i], 4 * i);
          s.t.set(ts[i], 3 * i);
          const o = new Object3D();
          o.position.set(...ts[i]);
          o.quaternion.set(...Rs[i]);
          (j.parent < 0 ? scene : frames[j.parent]).add(o);
          frames.push(o);
        });
        scene.updateMatrixWorld(true);
        fkFromLocal(sk, s);
        expectSameWorld(sk, frames, s, 1e-12);
      }),
      { seed: 42, numRuns: 200 },
    );
  });
});

describe('worldMatrices', () => {
  it('equals three.js matrixWorld.elements', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const s = forwardKinematics(sk, theta, createFkState(sk));
        const { frames } = sceneFromTheta(sk, theta);
        const M = worldMatrices(sk, s, new Float64Array(16 * sk.jointCount));
        frames.forEach((f, i) =>
          expect(M.subarray(16 * i, 16 * i + 16)).toBeCloseToArray(f.matrixWorld.elements, 1e-12),
        );
      }),
      { seed: 42, numRuns: 100 },
    );
  });
});
