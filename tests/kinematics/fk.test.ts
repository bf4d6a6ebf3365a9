import { describe, expect, it } from 'vitest';
import '../test-utils';
import { createFkState, forwardKinematics, fkLeafToRoot, localFromTheta, planarArm, pointToWorld } from '../../src/kinematics';

describe('forwardKinematics', () => {
  it('places a 2-link planar arm by hand-derived trigonometry', () => {
    // l = (1, 0.5); θ = (π/2, −π/2): the first bone points up, the second turns back to +x.
    const arm = planarArm([1, 0.5]);
    const s = forwardKinematics(arm, [Math.PI / 2, -Math.PI / 2], createFkState(arm));
    expect(s.p.subarray(3, 6)).toBeCloseToArray([0, 1, 0], 1e-15);
    expect(s.p.subarray(6, 9)).toBeCloseToArray([0.5, 1, 0], 1e-15);
  });

  it('places a 3-link planar arm: p_end = Σ l_i (cos Σθ, sin Σθ)', () => {
    const l = [1, 2, 0.5];
    const th = [0.3, -0.7, 1.1];
    const arm = planarArm(l);
    const s = forwardKinematics(arm, th, createFkState(arm));
    let x = 0, y = 0, phi = 0;
    for (let i = 0; i < 3; i++) { phi += th[i]; x += l[i] * Math.cos(phi); y += l[i] * Math.sin(phi); }
    expect(s.p.subarray(9, 12)).toBeCloseToArray([x, y, 0], 1e-14);
    // Q_3 is a rotation about z by Σθ.
    expect(s.Q.subarray(12, 16)).toBeSameRotation([0, 0, Math.sin(phi / 2), Math.cos(phi / 2)], 1e-14);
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
});
