import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import { readBvh } from '../../src/bvh/read';
import { createFkState, forwardKinematics } from '../../src/kinematics/fk';
import { findJoint } from '../../src/kinematics/skeleton';
import { lm } from '../../src/solvers/lm';
import { motionFromClip } from '../../src/motion/bvh-motion';
import { humanoidWave } from '../../src/motion/humanoid-clips';
import { frameView } from '../../src/motion/motion';
import { ClipTargetSolver, solveClipTargets, targetOnFrame } from '../../src/motion/clip-targets';
import { LAB_PRESETS, PresetError, resolvePreset } from '../../src/motion/lab-presets';
import { humanoidSkeleton } from '../../src/motion/humanoid';

const walk60 = motionFromClip(readBvh(readFileSync('tests/fixtures/bvh/games105_walk60.bvh', 'utf8')), 'walk60');

describe('targetOnFrame', () => {
  it('mixes world, root-relative and clip-relative axes', () => {
    const s = walk60.skeleton;
    const fk = forwardKinematics(s, frameView(walk60, 30), createFkState(s));
    const hand = findJoint(s, 'lWrist');
    const t = targetOnFrame(
      { joint: hand, modes: ['root', 'world', 'clip'], values: [0.1, 1.4, 0.05] },
      fk,
      0,
      [0, 0, 0],
    );
    expect(t).toBeCloseToArray([fk.p[0] + 0.1, 1.4, fk.p[3 * hand + 2] + 0.05], 1e-15);
  });
});

describe('solveClipTargets', () => {
  it('holds the lab part 2 target on every frame of walk60 and leaves the rest of the body to the clip', () => {
    const setup = resolvePreset(walk60.skeleton, 'hand-height-while-walking');
    const result = solveClipTargets(walk60, setup, { solver: lm });
    expect(result.worstError).toBeLessThan(1e-6);
    const s = walk60.skeleton;
    const fk = createFkState(s);
    const hand = findJoint(s, 'lWrist');
    const moving = new Set(['lShoulder', 'lElbow', 'lWrist'].map((x) => findJoint(s, x)));
    for (const f of [0, 60, 181]) {
      const row = frameView(result.motion, f),
        clip = frameView(walk60, f);
      forwardKinematics(s, row, fk);
      expect([fk.p[3 * hand], fk.p[3 * hand + 1], fk.p[3 * hand + 2]]).toBeCloseToArray(
        [clip[0] + 0.1, 1.4, clip[2] + 0.3],
        1e-6,
      );
      for (const d of s.dofs) if (!moving.has(d.joint)) expect(row[d.index]).toBe(clip[d.index]);
    }
  });

  it('keeps the planted left toe where the clip has it on each frame while the hand reaches (lab part 1, hard)', () => {
    const wave = humanoidWave();
    const setup = resolvePreset(wave.skeleton, 'reach-foot-planted');
    const result = solveClipTargets(wave, setup, { solver: lm });
    const s = wave.skeleton;
    const fk = createFkState(s);
    const toe = findJoint(s, 'LeftToe_end'),
      hand = findJoint(s, 'LeftHand_end');
    expect(result.worstError).toBeLessThan(1e-6);
    for (let f = 0; f < wave.frameCount; f += 7) {
      forwardKinematics(s, frameView(wave, f), fk);
      const toeClip = Array.from(fk.p.subarray(3 * toe, 3 * toe + 3));
      forwardKinematics(s, frameView(result.motion, f), fk);
      expect(Array.from(fk.p.subarray(3 * toe, 3 * toe + 3))).toBeCloseToArray(toeClip, 1e-9);
      expect(Array.from(fk.p.subarray(3 * hand, 3 * hand + 3))).toBeCloseToArray([0.5, 0.5, 0.5], 1e-6);
    }
  });

  it('solves both hands jointly (lab bonus) and warm starts save iterations', () => {
    const wave = humanoidWave();
    const setup = resolvePreset(wave.skeleton, 'both-hands');
    const warm = solveClipTargets(wave, setup, { solver: lm });
    const cold = solveClipTargets(wave, { ...setup, warmStart: false }, { solver: lm });
    expect(warm.worstError).toBeLessThan(1e-6);
    const sum = (a: Int32Array) => a.reduce((x, y) => x + y, 0);
    expect(sum(warm.iterations)).toBeLessThan(sum(cold.iterations));
  });
});

describe('ClipTargetSolver.solveFrame', () => {
  it('never hands back a non-finite pose, even for a target out of reach', () => {
    const s = walk60.skeleton;
    const solver = new ClipTargetSolver(
      s,
      {
        base: findJoint(s, 'lShoulder'),
        targets: [{ joint: findJoint(s, 'lWrist'), modes: ['world', 'world', 'world'], values: [50, 50, 50] }],
      },
      { solver: lm },
    );
    const out = new Float64Array(s.dofCount);
    const r = solver.solveFrame(frameView(walk60, 0), out);
    expect(out.every(Number.isFinite)).toBe(true);
    expect(r.error).toBeGreaterThan(1);
  });
});

describe('resolvePreset', () => {
  it('finds every preset on the lab skeleton and on the humanoid', () => {
    for (const p of LAB_PRESETS) {
      expect(() => resolvePreset(walk60.skeleton, p.id)).not.toThrow();
      expect(() => resolvePreset(humanoidSkeleton(), p.id)).not.toThrow();
    }
  });

  it('names the joint a character lacks', () => {
    const fair = motionFromClip(readBvh(readFileSync('tests/fixtures/bvh/fairmotion_sinusoidal.bvh', 'utf8')), 'f');
    expect(() => resolvePreset(fair.skeleton, 'reach-waist-fixed')).toThrow(PresetError);
    expect(() => resolvePreset(fair.skeleton, 'reach-waist-fixed')).toThrow(/"RootJoint" or "Hips"/);
  });
});
