import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readBvh } from '../../src/bvh/read';
import { findJoint } from '../../src/kinematics/skeleton';
import { humanoidSkeleton } from '../../src/motion/humanoid';
import { defaultBase, effectorCandidates, sideOfName } from '../../src/motion/joint-roles';

const lab = readBvh(readFileSync('tests/fixtures/bvh/games105_walk60.bvh', 'utf8')).skeleton;

describe('sideOfName', () => {
  it('reads the side from the usual spellings', () => {
    expect(['LeftHand', 'lWrist', 'L_Hand', 'hand_l', 'mixamorig:LeftHand'].map(sideOfName)).toEqual([
      'left',
      'left',
      'left',
      'left',
      'left',
    ]);
    expect(['RightFoot', 'rAnkle', 'R_Foot', 'foot_r'].map(sideOfName)).toEqual(['right', 'right', 'right', 'right']);
    expect(['Hips', 'RootJoint', 'lowerback_torso', 'Spine'].map(sideOfName)).toEqual([null, null, null, null]);
  });
});

describe('effectorCandidates', () => {
  it('offers hands and feet first, left before right', () => {
    const s = humanoidSkeleton();
    expect(
      effectorCandidates(s)
        .slice(0, 4)
        .map((c) => c.name),
    ).toEqual(['LeftHand', 'RightHand', 'LeftFoot', 'RightFoot']);
    expect(
      effectorCandidates(lab)
        .slice(0, 4)
        .map((c) => c.name),
    ).toEqual(['lWrist', 'rWrist', 'lAnkle', 'rAnkle']);
  });
});

describe('defaultBase', () => {
  it('is the shoulder for a hand and the hip for a foot, on both naming schemes', () => {
    const s = humanoidSkeleton();
    const name = (sk: typeof s, j: number) => sk.joints[j].name;
    expect(name(s, defaultBase(s, findJoint(s, 'LeftHand')))).toBe('LeftArm');
    expect(name(s, defaultBase(s, findJoint(s, 'RightHand_end')))).toBe('RightArm');
    expect(name(s, defaultBase(s, findJoint(s, 'LeftFoot')))).toBe('LeftUpLeg');
    expect(name(s, defaultBase(s, findJoint(s, 'LeftToe')))).toBe('LeftUpLeg');
    expect(name(lab, defaultBase(lab, findJoint(lab, 'lWrist')))).toBe('lShoulder');
    expect(name(lab, defaultBase(lab, findJoint(lab, 'rAnkle')))).toBe('rHip');
    // Anything else moves the whole body from the root.
    expect(name(s, defaultBase(s, findJoint(s, 'Head')))).toBe('Hips');
  });
});
