import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  createFkState,
  fkLeafToRootSteps,
  fkRootToLeafSteps,
  forwardKinematics,
  planarArm,
  pointToWorld,
  quatMultiply,
  quatRotateVec3,
  serialChain,
} from '../../src/kinematics';
import { posedSkeleton, vec3 } from './arbitraries';

const S = Math.SQRT1_2;

describe('fkRootToLeafSteps', () => {
  it('shows each joint of a 2-link arm with the values it is made from', () => {
    const arm = planarArm([1, 0.5]);
    const steps = fkRootToLeafSteps(arm, [Math.PI / 2, -Math.PI / 2]);
    expect(steps.map((s) => [s.joint, s.name, s.parent])).toEqual([
      [0, 'joint0', -1],
      [1, 'joint1', 0],
      [2, 'end', 1],
    ]);
    // Joint 1: p₁ = p₀ + Q₀ l₁ = (0, 0, 0) + R_z(90°) (1, 0, 0).
    expect(steps[1].Qparent).toBeSameRotation([0, 0, S, S], 1e-15);
    expect(steps[1].t).toEqual([1, 0, 0]);
    expect(steps[1].QparentT).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(steps[1].p).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(steps[1].Q).toBeSameRotation([0, 0, 0, 1], 1e-15);
    expect(steps[2].pParent).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(steps[2].p).toBeCloseToArray([0.5, 1, 0], 1e-15);
    // The root's parent is the world frame.
    expect(steps[0].Qparent).toEqual([0, 0, 0, 1]);
    expect(steps[0].pParent).toEqual([0, 0, 0]);
  });

  it('has Q = Qparent R and p = pParent + QparentT at every step, matching the FK state', () => {
    fc.assert(
      fc.property(posedSkeleton(), ([sk, theta]) => {
        const steps = fkRootToLeafSteps(sk, theta);
        const s = forwardKinematics(sk, theta, createFkState(sk));
        expect(steps).toHaveLength(sk.jointCount);
        for (const st of steps) {
          expect(quatMultiply([0, 0, 0, 0], st.Qparent, st.R)).toBeCloseToArray(st.Q, 1e-15);
          expect(quatRotateVec3([0, 0, 0], st.Qparent, st.t)).toBeCloseToArray(st.QparentT, 1e-15);
          expect(st.p).toBeCloseToArray(
            st.pParent.map((v, k) => v + st.QparentT[k]),
            1e-14,
          );
          expect(st.Q).toBeCloseToArray(s.Q.subarray(4 * st.joint, 4 * st.joint + 4), 0);
          expect(st.p).toBeCloseToArray(s.p.subarray(3 * st.joint, 3 * st.joint + 3), 0);
        }
      }),
      { seed: 42, numRuns: 100 },
    );
  });

  it('restricted to joint k, shows only the path from the root to k', () => {
    const sk = serialChain({ lengths: [1, 1, 1] });
    expect(fkRootToLeafSteps(sk, [0, 0, 0], 2).map((s) => s.joint)).toEqual([0, 1, 2]);
    expect(() => fkRootToLeafSteps(sk, [0, 0, 0], 9)).toThrow('no joint 9: the skeleton has 4 joints');
  });

  it('is plain JSON data', () => {
    const steps = fkRootToLeafSteps(planarArm([1, 2]), [0.1, 0.2]);
    expect(JSON.parse(JSON.stringify(steps))).toEqual(steps);
  });
});

describe('fkLeafToRootSteps', () => {
  it('shows x ← t + R x for a 2-link arm by hand', () => {
    const arm = planarArm([1, 0.5]);
    const steps = fkLeafToRootSteps(arm, [Math.PI / 2, -Math.PI / 2], 1, [0.5, 0, 0]);
    expect(steps.map((s) => s.name)).toEqual(['joint1', 'joint0']);
    // Joint 1: R₁ = R_z(−90°) turns (0.5, 0, 0) to (0, −0.5, 0); t₁ = (1, 0, 0).
    expect(steps[0].xBefore).toEqual([0.5, 0, 0]);
    expect(steps[0].Rx).toBeCloseToArray([0, -0.5, 0], 1e-15);
    expect(steps[0].x).toBeCloseToArray([1, -0.5, 0], 1e-15);
    // Joint 0: R₀ = R_z(90°) turns (1, −0.5, 0) to (0.5, 1, 0); t₀ = 0.
    expect(steps[1].xBefore).toEqual(steps[0].x);
    expect(steps[1].Rx).toBeCloseToArray([0.5, 1, 0], 1e-15);
    expect(steps[1].x).toBeCloseToArray([0.5, 1, 0], 1e-15);
  });

  it('chains its steps and ends at root-to-leaf FK’s answer', () => {
    fc.assert(
      fc.property(posedSkeleton(), fc.nat(), vec3(), ([sk, theta], kPick, x0) => {
        const k = kPick % sk.jointCount;
        const steps = fkLeafToRootSteps(sk, theta, k, x0);
        let depth = 0;
        for (let j = k; j >= 0; j = sk.parents[j]) depth++;
        expect(steps).toHaveLength(depth);
        expect(steps[0].joint).toBe(k);
        expect(steps[0].xBefore).toEqual(x0);
        steps.forEach((st, n) => {
          if (n > 0) expect(st.xBefore).toEqual(steps[n - 1].x);
          expect(st.x).toBeCloseToArray(
            st.Rx.map((v, c) => v + st.t[c]),
            1e-14,
          );
        });
        const s = forwardKinematics(sk, theta, createFkState(sk));
        expect(steps[steps.length - 1].x).toBeCloseToArray(pointToWorld(s, k, x0, [0, 0, 0]), 1e-12);
      }),
      { seed: 42, numRuns: 200 },
    );
  });

  it('refuses a joint that does not exist', () => {
    expect(() => fkLeafToRootSteps(planarArm([1]), [0], 5, [0, 0, 0])).toThrow('no joint 5: the skeleton has 2 joints');
  });
});
