/**
 * Between the BVH module's clip (file units: degrees, one column per channel in
 * file order) and a Motion (θ per frame in radians and metres, skeleton DOF order):
 *   θ[channelToDof[c]] = motion[f·C + c] · channelScale[c]   and back,
 *   motion[f·C + c] = θ[channelToDof[c]] / channelScale[c].
 * A motion made here (the humanoid's clips) gets channels from its DOFs: each joint's
 * translations, then its rotations, in skeleton order, which is what the BVH reader
 * builds, so writing and re-reading gives the same skeleton and the same θ.
 */
import { makeClip, type BvhClip, type BvhJointSpec, type ChannelName } from '../bvh/clip';
import { fileValue } from '../bvh/units';
import type { Skeleton } from '../kinematics/skeleton';
import { createMotion, MotionError, type Motion } from './motion';

/** The motion of a clip, θ per frame. A clip with no frames gets its rest pose as one frame. */
export function motionFromClip(clip: BvhClip, name: string): Motion {
  const { skeleton, channelCount: C, channelToDof, channelScale, motion, frameCount } = clip;
  const n = skeleton.dofCount;
  const frames = Math.max(1, frameCount);
  const theta = new Float64Array(frames * n);
  for (let f = 0; f < frameCount; f++) {
    const o = f * n,
      m = f * C;
    for (let c = 0; c < C; c++) theta[o + channelToDof[c]] = motion[m + c] * channelScale[c];
  }
  return createMotion(name, skeleton, theta, clip.frameTime);
}

/** The BVH channel of a DOF: a principal axis and its kind, or an error naming the DOF. */
function channelOfDof(skeleton: Skeleton, k: number): ChannelName {
  const d = skeleton.dofs[k];
  if (d.principal < 0)
    throw new MotionError(`DOF "${d.name}" turns about a general axis, which a BVH channel cannot express`);
  return `${'XYZ'[d.principal]}${d.kind === 'rotation' ? 'rotation' : 'position'}` as ChannelName;
}

/** The BVH hierarchy of a skeleton: one channel per DOF, in DOF order. */
export function bvhSpecsOfSkeleton(skeleton: Skeleton): BvhJointSpec[] {
  return skeleton.joints.map((j) => {
    if (j.endSite) {
      if (j.dofs.length > 0) throw new MotionError(`End Site "${j.name}" has DOFs, which BVH cannot store`);
      return { parent: j.parent, offset: j.offset, endSite: true };
    }
    const channels: ChannelName[] = [];
    let seenRotation = false;
    for (const d of j.dofs) {
      if (d.kind === 'rotation') seenRotation = true;
      else if (seenRotation)
        throw new MotionError(
          `joint "${j.name}": translation ${d.name} follows a rotation; a BVH position channel always acts before the rotations`,
        );
      channels.push(channelOfDof(skeleton, d.index));
    }
    return { name: j.name, parent: j.parent, offset: j.offset, channels };
  });
}

/** The clip of a motion (degrees in the file), ready for writeBvh. */
export function clipFromMotion(motion: Motion): BvhClip {
  const { skeleton, frameCount, theta } = motion;
  const n = skeleton.dofCount;
  const specs = bvhSpecsOfSkeleton(skeleton);
  const values = new Float64Array(frameCount * n);
  const probe = makeClip(specs, new Float64Array(0), 0, motion.frameTime);
  const { channelToDof, channelScale, channelCount: C } = probe;
  for (let f = 0; f < frameCount; f++) {
    const o = f * n,
      m = f * C;
    for (let c = 0; c < C; c++) values[m + c] = fileValue(theta[o + channelToDof[c]], channelScale[c]);
  }
  return makeClip(specs, values, frameCount, motion.frameTime);
}
