/** Where a clip goes: the box every joint stays in over the clip, for framing the camera. */
import { createFkState, forwardKinematics } from '../../kinematics/fk';
import { skeletonSize } from '../../bvh/bounds';
import { frameView, type Motion } from '../../motion/motion';
import type { MotionBounds } from '../../scene/motion/motion-scene';

export function motionBounds(motion: Motion): MotionBounds {
  const { skeleton, frameCount } = motion;
  const fk = createFkState(skeleton);
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  // Every frame for an ordinary clip; a sample of about 2,000 frames for a huge one.
  const stride = Math.max(1, Math.floor(frameCount / 2000));
  for (let f = 0; f < frameCount; f += stride) {
    forwardKinematics(skeleton, frameView(motion, f), fk);
    for (let i = 0; i < skeleton.jointCount; i++) {
      for (let a = 0; a < 3; a++) {
        const v = fk.p[3 * i + a];
        if (v < min[a]) min[a] = v;
        if (v > max[a]) max[a] = v;
      }
    }
  }
  return { min, max, size: skeletonSize(skeleton) };
}
