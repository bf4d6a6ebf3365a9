import { describe, expect, it } from 'vitest';
import '../test-utils';
import { createFkState, forwardKinematics } from '../../src/kinematics/fk';
import { humanoidWalk } from '../../src/motion/humanoid-clips';
import { frameView } from '../../src/motion/motion';
import { MotionSampler } from '../../src/motion/sampling';

describe('MotionSampler.sample', () => {
  const walk = humanoidWalk();
  const sampler = new MotionSampler(walk);
  const fk = createFkState(walk.skeleton);

  it('gives FK of the frame itself at a frame time', () => {
    sampler.sample(7 * walk.frameTime);
    forwardKinematics(walk.skeleton, frameView(walk, 7), fk);
    expect(sampler.fk.p).toBeCloseToArray(fk.p, 1e-12);
    expect(sampler.position).toBeCloseTo(7, 12);
  });

  it('lies between two frames halfway between them', () => {
    sampler.sample(7.5 * walk.frameTime);
    const mid = sampler.fk.p.slice();
    forwardKinematics(walk.skeleton, frameView(walk, 7), fk);
    const a = fk.p.slice();
    forwardKinematics(walk.skeleton, frameView(walk, 8), fk);
    // The root translates linearly: exactly the midpoint.
    expect(mid[2]).toBeCloseTo((a[2] + fk.p[2]) / 2, 12);
    for (let i = 0; i < mid.length; i++) expect(Math.abs(mid[i] - (a[i] + fk.p[i]) / 2)).toBeLessThan(0.01);
  });

  it('clamps without looping and wraps with looping', () => {
    expect(sampler.framePosition(-1, false)).toBe(0);
    expect(sampler.framePosition(1e9, false)).toBe(walk.frameCount - 1);
    expect(sampler.framePosition(walk.frameCount * walk.frameTime + 2 * walk.frameTime, true)).toBeCloseTo(2, 9);
    expect(sampler.framePosition(Number.NaN, true)).toBe(0);
  });
});
