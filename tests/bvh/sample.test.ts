import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  ClipSampler,
  clipBounds,
  decodeClip,
  loadDecodedFrame,
  makeClip,
  poseAtFrame,
  readBvh,
  skeletonSize,
} from '../../src/bvh';
import {
  createFkState,
  fkFromLocal,
  forwardKinematics,
  localFromTheta,
  quatAngleBetween,
  quatSlerp,
} from '../../src/kinematics';

const DATA = new URL('../fixtures/bvh/', import.meta.url);
const walk = readBvh(readFileSync(new URL('games105_walk60.bvh', DATA), 'utf8'));
const run = readBvh(readFileSync(new URL('games105_run_forward.bvh', DATA), 'utf8'));

const quatAt = (R: Float64Array, i: number): Float64Array => R.slice(4 * i, 4 * i + 4);

describe('poseAtFrame', () => {
  it('converts a frame to θ: degrees to radians, positions unchanged', () => {
    const theta = poseAtFrame(walk, 3);
    const C = walk.channelCount;
    for (let c = 0; c < C; c++) {
      const v = walk.motion[3 * C + c];
      expect(theta[c]).toBe(walk.channels[c].kind === 'rotation' ? v * (Math.PI / 180) : v);
    }
  });

  it('clamps the frame to the clip, and gives the rest pose for a clip with no frames', () => {
    expect(poseAtFrame(walk, -5)).toEqual(poseAtFrame(walk, 0));
    expect(poseAtFrame(walk, 1e9)).toEqual(poseAtFrame(walk, walk.frameCount - 1));
    expect(poseAtFrame(walk, Number.NaN)).toEqual(poseAtFrame(walk, 0));
    const empty = makeClip(
      [{ name: 'a', parent: -1, offset: [0, 0, 0], channels: ['Xrotation'] }],
      new Float64Array(0),
      0,
      0.1,
    );
    expect(poseAtFrame(empty, 3, Float64Array.of(7))).toEqual(Float64Array.of(0));
  });
});

describe('ClipSampler.thetaAtTime', () => {
  it("gives exactly the frame's θ at a frame time, and clamps times outside the clip", () => {
    const sampler = new ClipSampler(walk);
    const theta = new Float64Array(walk.skeleton.dofCount);
    for (const k of [0, 1, 57, walk.frameCount - 1]) {
      expect(sampler.thetaAtTime(k * walk.frameTime, theta)).toEqual(poseAtFrame(walk, k));
    }
    expect(sampler.thetaAtTime(-1, theta)).toEqual(poseAtFrame(walk, 0));
    expect(sampler.thetaAtTime(1e6, theta)).toEqual(poseAtFrame(walk, walk.frameCount - 1));
    expect(sampler.thetaAtTime(Number.NaN, theta)).toEqual(poseAtFrame(walk, 0));
  });

  it("slerps each joint's rotation and blends translations linearly", () => {
    const sampler = new ClipSampler(run);
    const { skeleton } = run;
    const theta = new Float64Array(skeleton.dofCount);
    const a = createFkState(skeleton),
      b = createFkState(skeleton),
      mid = createFkState(skeleton);
    const q = new Float64Array(4);
    for (const [k, alpha] of [
      [0, 0.5],
      [10, 0.25],
      [30, 0.9],
    ]) {
      sampler.thetaAtTime((k + alpha) * run.frameTime, theta);
      localFromTheta(skeleton, poseAtFrame(run, k), a);
      localFromTheta(skeleton, poseAtFrame(run, k + 1), b);
      localFromTheta(skeleton, theta, mid);
      for (let i = 0; i < skeleton.jointCount; i++) {
        // R(t) = slerp(R_k, R_k+1, α) for every joint, whatever Euler angles θ holds.
        expect(quatAt(mid.R, i)).toBeSameRotation(quatSlerp(q, quatAt(a.R, i), quatAt(b.R, i), alpha), 1e-12);
      }
      // t = (1 − α) t_k + α t_k+1 for the root.
      for (let c = 0; c < 3; c++) expect(mid.t[c]).toBeCloseTo(a.t[c] + alpha * (b.t[c] - a.t[c]), 12);
    }
  });

  it('turns a one-axis joint along the shorter arc: 170° to −170° passes through 180°', () => {
    const clip = makeClip(
      [{ name: 'a', parent: -1, offset: [0, 0, 0], channels: ['Zrotation'] }],
      Float64Array.of(170, -170),
      2,
      1,
    );
    const theta = new ClipSampler(clip).thetaAtTime(0.5, new Float64Array(1));
    expect(theta[0]).toBeCloseTo(Math.PI, 12);
  });

  it("keeps the angles near frame k0's, not a 2π away", () => {
    const clip = makeClip(
      [{ name: 'a', parent: -1, offset: [0, 0, 0], channels: ['Zrotation', 'Xrotation', 'Yrotation'] }],
      Float64Array.of(350, 10, 5, 352, 12, 6),
      2,
      1,
    );
    const theta = new ClipSampler(clip).thetaAtTime(0.5, new Float64Array(3));
    expect(theta).toBeCloseToArray(
      [351, 11, 5.5].map((d) => (d * Math.PI) / 180),
      2e-3,
    );
  });
});

describe('ClipSampler.localAtTime', () => {
  it('matches thetaAtTime decoded, and frame transforms at frame times', () => {
    const sampler = new ClipSampler(walk);
    const { skeleton } = walk;
    const fromTheta = createFkState(skeleton),
      local = createFkState(skeleton);
    const theta = new Float64Array(skeleton.dofCount);
    for (const time of [0, 0.3 * walk.frameTime, 1.234, 2.5]) {
      localFromTheta(skeleton, sampler.thetaAtTime(time, theta), fromTheta);
      sampler.localAtTime(time, local);
      for (let i = 0; i < skeleton.jointCount; i++)
        expect(quatAt(local.R, i)).toBeSameRotation(quatAt(fromTheta.R, i), 1e-12);
      expect(local.t).toBeCloseToArray(fromTheta.t, 1e-12);
    }
  });

  it('moves at constant angular speed between two frames', () => {
    const sampler = new ClipSampler(run);
    const s0 = sampler.localAtTime(5 * run.frameTime, createFkState(run.skeleton));
    const s1 = sampler.localAtTime(6 * run.frameTime, createFkState(run.skeleton));
    const s = createFkState(run.skeleton);
    sampler.localAtTime(5.3 * run.frameTime, s);
    for (let i = 0; i < run.skeleton.jointCount; i++) {
      const total = quatAngleBetween(quatAt(s0.R, i), quatAt(s1.R, i));
      expect(quatAngleBetween(quatAt(s0.R, i), quatAt(s.R, i))).toBeCloseTo(0.3 * total, 9);
    }
  });
});

describe('decodeClip', () => {
  it('decodes every frame once so that fkFromLocal gives the same positions as forwardKinematics', () => {
    const decoded = decodeClip(walk);
    const { skeleton } = walk;
    const a = createFkState(skeleton),
      b = createFkState(skeleton);
    for (const k of [0, 90, walk.frameCount - 1]) {
      fkFromLocal(skeleton, loadDecodedFrame(decoded, k, a));
      forwardKinematics(skeleton, poseAtFrame(walk, k), b);
      expect(a.p).toBeCloseToArray(b.p, 1e-14);
    }
  });
});

describe('clipBounds', () => {
  it('holds every node of every frame, touching it on each side', () => {
    const { min, max, allMin, allMax } = clipBounds(run);
    const s = createFkState(run.skeleton);
    const touch = new Array(6 * run.skeleton.jointCount).fill(false);
    for (let k = 0; k < run.frameCount; k++) {
      forwardKinematics(run.skeleton, poseAtFrame(run, k), s);
      for (let j = 0; j < s.p.length; j++) {
        expect(s.p[j]).toBeGreaterThanOrEqual(min[j]);
        expect(s.p[j]).toBeLessThanOrEqual(max[j]);
        if (s.p[j] === min[j]) touch[j] = true;
        if (s.p[j] === max[j]) touch[s.p.length + j] = true;
        expect(s.p[j]).toBeGreaterThanOrEqual(allMin[j % 3]);
      }
    }
    expect(touch.every(Boolean)).toBe(true);
    expect(allMax[1]).toBeGreaterThan(1.4);
  });
});

describe('skeletonSize', () => {
  it('is the rest-pose box diagonal, and 1 for a single point', () => {
    const size = skeletonSize(walk.skeleton);
    expect(size).toBeGreaterThan(1.5);
    expect(size).toBeLessThan(2.5);
    const dot = makeClip([{ name: 'a', parent: -1, offset: [3, 4, 5] }], new Float64Array(0), 0, 1);
    expect(skeletonSize(dot.skeleton)).toBe(1);
  });
});
