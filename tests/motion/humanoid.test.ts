import { describe, expect, it } from 'vitest';
import '../test-utils';
import { createFkState, forwardKinematics } from '../../src/kinematics/fk';
import { findJoint, restPose } from '../../src/kinematics/skeleton';
import { HUMANOID_SIZES, humanoidSkeleton } from '../../src/motion/humanoid';
import { humanoidWalk, humanoidWave } from '../../src/motion/humanoid-clips';
import { frameView } from '../../src/motion/motion';

describe('humanoidSkeleton', () => {
  it('has 22 joints with channels and 5 End Sites, named as mocap files name them', () => {
    const s = humanoidSkeleton();
    expect(s.jointCount).toBe(27);
    expect(s.joints.filter((j) => j.endSite).map((j) => j.name)).toEqual([
      'Head_end',
      'LeftHand_end',
      'RightHand_end',
      'LeftToe_end',
      'RightToe_end',
    ]);
    for (const name of [
      'Hips',
      'Spine',
      'Chest',
      'Neck',
      'Head',
      'LeftShoulder',
      'LeftArm',
      'LeftForeArm',
      'LeftHand',
      'LeftUpLeg',
      'LeftLeg',
      'LeftFoot',
      'LeftToe',
      'RightToe',
    ]) {
      expect(findJoint(s, name)).toBeGreaterThanOrEqual(0);
    }
    // A 6-DOF root and a 3-DOF ball everywhere else: 6 + 21 · 3.
    expect(s.dofCount).toBe(69);
    expect(s.dofs.slice(0, 6).map((d) => d.name)).toEqual([
      'Hips.Xposition',
      'Hips.Yposition',
      'Hips.Zposition',
      'Hips.Zrotation',
      'Hips.Xrotation',
      'Hips.Yrotation',
    ]);
  });

  it('stands in a T-pose at θ = 0, Y up, left on +X, toes on the floor at standing height', () => {
    const s = humanoidSkeleton();
    const theta = restPose(s);
    theta[1] = HUMANOID_SIZES.standingHeight;
    const fk = forwardKinematics(s, theta, createFkState(s));
    const at = (name: string) => Array.from(fk.p.subarray(3 * findJoint(s, name), 3 * findJoint(s, name) + 3));
    expect(at('LeftToe')[1]).toBeCloseTo(0, 12);
    expect(at('RightToe')[1]).toBeCloseTo(0, 12);
    expect(at('LeftHand')[0]).toBeGreaterThan(0.6);
    expect(at('RightHand')[0]).toBeLessThan(-0.6);
    expect(at('LeftHand')[1]).toBeCloseTo(at('LeftArm')[1], 12);
    // A person about 1.7 m tall.
    expect(at('Head_end')[1]).toBeGreaterThan(1.6);
    expect(at('Head_end')[1]).toBeLessThan(1.8);
  });
});

describe('humanoidWalk', () => {
  const walk = humanoidWalk();
  const s = walk.skeleton;
  const fk = createFkState(s);
  const toe = (f: number, name: string) => {
    forwardKinematics(s, frameView(walk, f), fk);
    const j = findJoint(s, name);
    return Array.from(fk.p.subarray(3 * j, 3 * j + 3));
  };

  it('walks forward along +Z at stride / period, two cycles at 30 frames a second', () => {
    expect(walk.frameCount).toBe(66);
    expect(walk.frameTime).toBeCloseTo(1 / 30, 12);
    const z0 = walk.theta[2],
      z1 = frameView(walk, 33)[2];
    expect(z1 - z0).toBeCloseTo(1.1, 12);
  });

  it('keeps a supporting foot planted: the toe joint does not slide during the stance', () => {
    // The left foot supports from u = 0 to 0.6 of each 33-frame cycle (frames 0–19).
    const first = toe(0, 'LeftToe');
    for (let f = 1; f <= 19; f++) expect(toe(f, 'LeftToe')).toBeCloseToArray(first, 1e-9);
    expect(first[1]).toBeCloseTo(0, 9);
    // Right foot: stance from u = 0.5, frames 17–36.
    const right = toe(17, 'RightToe');
    for (let f = 18; f <= 36; f++) expect(toe(f, 'RightToe')).toBeCloseToArray(right, 1e-9);
  });

  it('loops: one cycle later every value repeats except the root moving forward', () => {
    const a = frameView(walk, 5),
      b = frameView(walk, 38);
    const shifted = Array.from(a);
    shifted[2] += 1.1;
    expect(b).toBeCloseToArray(shifted, 1e-12);
  });

  it('lifts the swinging foot and swings the arms against the legs', () => {
    let lift = 0;
    for (let f = 20; f < 33; f++) lift = Math.max(lift, toe(f, 'LeftToe')[1]);
    expect(lift).toBeGreaterThan(0.05);
    // Frame 0: left leg forward, so the left hand is behind the hips and the right hand ahead.
    forwardKinematics(s, frameView(walk, 0), fk);
    const hipsZ = fk.p[2];
    expect(fk.p[3 * findJoint(s, 'LeftHand') + 2]).toBeLessThan(hipsZ - 0.1);
    expect(fk.p[3 * findJoint(s, 'RightHand') + 2]).toBeGreaterThan(hipsZ + 0.1);
  });

  it('never produces a non-finite value', () => {
    expect(walk.theta.every(Number.isFinite)).toBe(true);
  });
});

describe('humanoidWave', () => {
  it('raises the right hand above the head and moves it while the feet stay put', () => {
    const wave = humanoidWave();
    const s = wave.skeleton;
    const fk = createFkState(s);
    const hand = findJoint(s, 'RightHand'),
      head = findJoint(s, 'Head'),
      lt = findJoint(s, 'LeftToe');
    const xs: number[] = [];
    forwardKinematics(s, frameView(wave, 0), fk);
    const toe0 = Array.from(fk.p.subarray(3 * lt, 3 * lt + 3));
    for (let f = 0; f < wave.frameCount; f++) {
      forwardKinematics(s, frameView(wave, f), fk);
      expect(fk.p[3 * hand + 1]).toBeGreaterThan(fk.p[3 * head + 1]);
      xs.push(fk.p[3 * hand]);
      expect(Array.from(fk.p.subarray(3 * lt, 3 * lt + 3))).toBeCloseToArray(toe0, 1e-9);
    }
    expect(Math.max(...xs) - Math.min(...xs)).toBeGreaterThan(0.1);
  });
});
