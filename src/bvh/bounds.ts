/**
 * The box every node of a clip stays inside: runs FK over every frame and keeps the
 * per-node minimum and maximum of p_i. Used by `kinelab bvh info`, by camera framing,
 * and to scale tolerances to the skeleton's size.
 */
import { createFkState, forwardKinematics } from '../kinematics/fk';
import type { Skeleton } from '../kinematics/skeleton';
import type { BvhClip } from './clip';
import { poseAtFrame } from './sample';

export interface ClipBounds {
  /** Per node: min x, y, z then max x, y, z of p_i over all frames (3 per node each). */
  readonly min: Float64Array;
  readonly max: Float64Array;
  /** The box around every node in every frame. */
  readonly allMin: [number, number, number];
  readonly allMax: [number, number, number];
}

/** Bounds of every node over every frame (over the rest pose if the clip has no frames). */
export function clipBounds(clip: BvhClip): ClipBounds {
  const { skeleton } = clip;
  const n = skeleton.jointCount;
  const min = new Float64Array(3 * n).fill(Infinity);
  const max = new Float64Array(3 * n).fill(-Infinity);
  const state = createFkState(skeleton);
  const theta = new Float64Array(skeleton.dofCount);
  const frames = Math.max(1, clip.frameCount);
  for (let f = 0; f < frames; f++) {
    forwardKinematics(skeleton, poseAtFrame(clip, f, theta), state);
    const p = state.p;
    for (let i = 0; i < 3 * n; i++) {
      const v = p[i];
      if (v < min[i]) min[i] = v;
      if (v > max[i]) max[i] = v;
    }
  }
  const allMin: [number, number, number] = [Infinity, Infinity, Infinity];
  const allMax: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++) {
    for (let a = 0; a < 3; a++) {
      allMin[a] = Math.min(allMin[a], min[3 * i + a]);
      allMax[a] = Math.max(allMax[a], max[3 * i + a]);
    }
  }
  return { min, max, allMin, allMax };
}

/**
 * A length scale for a skeleton: the diagonal of the box around its rest pose (θ = 0),
 * or 1 for a skeleton that is a single point, so that tolerances never become zero.
 */
export function skeletonSize(skeleton: Skeleton): number {
  const state = forwardKinematics(skeleton, new Float64Array(skeleton.dofCount), createFkState(skeleton));
  const lo = [Infinity, Infinity, Infinity],
    hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < skeleton.jointCount; i++) {
    for (let a = 0; a < 3; a++) {
      lo[a] = Math.min(lo[a], state.p[3 * i + a]);
      hi[a] = Math.max(hi[a], state.p[3 * i + a]);
    }
  }
  const d = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  return d > 0 ? d : 1;
}
