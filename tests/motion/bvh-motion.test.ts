import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { readBvh } from '../../src/bvh/read';
import { writeBvh } from '../../src/bvh/write';
import { bvhSpecsOfSkeleton, clipFromMotion, motionFromClip } from '../../src/motion/bvh-motion';
import { builtInMotion } from '../../src/motion/builtins';
import { createMotion } from '../../src/motion/motion';
import { createSkeleton } from '../../src/kinematics/skeleton';

const DATA = 'tests/fixtures/bvh';

describe('motionFromClip', () => {
  it('turns the file values into θ: degrees to radians, positions as they are', () => {
    const clip = readBvh(readFileSync(`${DATA}/games105_walk60.bvh`, 'utf8'));
    const m = motionFromClip(clip, 'walk60');
    expect(m.frameCount).toBe(clip.frameCount);
    expect(m.skeleton).toBe(clip.skeleton);
    // Channel 0 is RootJoint.Xposition, channel 3 RootJoint.Xrotation (degrees in the file).
    expect(m.theta[0]).toBeCloseTo(clip.motion[0], 12);
    expect(m.theta[clip.channelToDof[3]]).toBeCloseTo((clip.motion[3] * Math.PI) / 180, 12);
  });
});

describe('clipFromMotion', () => {
  it('exports a motion that reopens as the same motion (built-in walk)', () => {
    const walk = builtInMotion('walk');
    const back = motionFromClip(readBvh(walk.bvh), 'again');
    expect(back.frameCount).toBe(walk.motion.frameCount);
    expect(back.frameTime).toBe(walk.motion.frameTime);
    expect(back.skeleton.joints.map((j) => [j.name, j.parent, ...j.offset])).toEqual(
      walk.motion.skeleton.joints.map((j) => [j.name, j.parent, ...j.offset]),
    );
    // Degrees → radians → degrees loses at most an ulp or two per value.
    expect(back.theta).toBeCloseToArray(walk.motion.theta, 1e-13);
  });

  it('round-trips every real file in tests/fixtures/bvh through export and re-open', () => {
    for (const file of [
      'games105_walk60.bvh',
      'games105_idle.bvh',
      'games105_run_forward.bvh',
      'fairmotion_sinusoidal.bvh',
    ]) {
      const m = motionFromClip(readBvh(readFileSync(`${DATA}/${file}`, 'utf8')), file);
      const back = motionFromClip(readBvh(writeBvh(clipFromMotion(m))), file);
      expect(back.theta).toBeCloseToArray(m.theta, 1e-12);
      expect(back.skeleton.dofs.map((d) => d.name)).toEqual(m.skeleton.dofs.map((d) => d.name));
    }
  });

  it('round-trips random motions on the humanoid (property)', () => {
    const skeleton = builtInMotion('wave').motion.skeleton;
    const n = skeleton.dofCount;
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 4 }), fc.integer({ min: 0, max: 1e6 }), (frames, seed) => {
        let s = seed;
        const rnd = () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648) * 2 - 1;
        const theta = Float64Array.from({ length: frames * n }, () => 3 * rnd());
        const m = createMotion('random', skeleton, theta, 1 / 24);
        const back = motionFromClip(readBvh(writeBvh(clipFromMotion(m))), 'back');
        expect(back.theta).toBeCloseToArray(theta, 1e-13);
      }),
      { seed: 42, numRuns: 30 },
    );
  });

  it('refuses a DOF about a general axis, which BVH cannot store', () => {
    const s = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: [{ kind: 'rotation', axis: [1, 1, 0] }] },
    ]);
    expect(() => bvhSpecsOfSkeleton(s)).toThrow(/general axis/);
  });
});
