/**
 * The independent check: three.js's own BVHLoader and scene graph are a second FK
 * implementation that no one here wrote. For every frame of every file in
 * tests/fixtures/bvh, every bone's world position from three's AnimationMixer and
 * updateMatrixWorld must match our forwardKinematics within 1e-5 of the skeleton's
 * size (three stores keyframes as float32, so it cannot agree to more).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { poseAtFrame, readBvh, skeletonSize } from '../../src/bvh';
import { createFkState, forwardKinematics } from '../../src/kinematics';

const DATA = new URL('../fixtures/bvh/', import.meta.url);
const files = readdirSync(DATA)
  .filter((f) => f.endsWith('.bvh'))
  .sort();

describe('readBvh + forwardKinematics against three.js', () => {
  it('finds the sample files', () => {
    expect(files.length).toBeGreaterThanOrEqual(4);
  });

  it.each(files)('agrees with BVHLoader + AnimationMixer on every bone of every frame of %s', (file) => {
    const text = readFileSync(new URL(file, DATA), 'utf8');
    const clip = readBvh(text);
    const { skeleton } = clip;
    const three = new BVHLoader().parse(text);
    const bones = three.skeleton.bones;
    // Same nodes in the same (file) order: joints and End Sites.
    expect(bones.length).toBe(skeleton.jointCount);
    bones.forEach((bone, i) => {
      if (!skeleton.joints[i].endSite) expect(bone.name).toBe(skeleton.joints[i].name);
    });

    const root = bones[0];
    const mixer = new AnimationMixer(root);
    const action = mixer.clipAction(three.clip);
    // Play once and hold the last frame: with the default LoopRepeat, t = duration wraps to frame 0.
    action.setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();

    const tol = 1e-5 * skeletonSize(skeleton);
    const state = createFkState(skeleton);
    const theta = new Float64Array(skeleton.dofCount);
    const v = new Vector3();
    let worst = 0,
      worstAt = '';
    for (let k = 0; k < clip.frameCount; k++) {
      mixer.setTime(k * clip.frameTime);
      root.updateMatrixWorld(true);
      forwardKinematics(skeleton, poseAtFrame(clip, k, theta), state);
      for (let i = 0; i < bones.length; i++) {
        bones[i].getWorldPosition(v);
        const err = Math.max(
          Math.abs(v.x - state.p[3 * i]),
          Math.abs(v.y - state.p[3 * i + 1]),
          Math.abs(v.z - state.p[3 * i + 2]),
        );
        if (err > worst) {
          worst = err;
          worstAt = `frame ${k}, ${skeleton.joints[i].name}`;
        }
      }
    }
    expect(
      worst,
      `worst |Δp| ${worst.toExponential(2)} at ${worstAt}, tolerance ${tol.toExponential(2)}`,
    ).toBeLessThanOrEqual(tol);
    // The check can fail: the clip really moves (so agreement is not about a still pose).
    expect(clip.frameCount).toBeGreaterThan(10);
  });
});
