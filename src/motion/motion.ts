/**
 * A motion: a skeleton and one pose vector θ per frame, in the kinematics core's
 * units (radians and metres). This is the shape everything in src/motion works on;
 * bvh-motion.ts converts to and from the BVH module's clip, where degrees live.
 *
 * Frames are stored back to back in one Float64Array (frameCount × dofCount), so a
 * frame is a subarray view and a whole clip is one allocation.
 */
import type { Skeleton } from '../kinematics/skeleton';

export interface Motion {
  /** A display name, e.g. the file name or "Walk (built in)". */
  readonly name: string;
  readonly skeleton: Skeleton;
  readonly frameCount: number;
  /** Seconds per frame. */
  readonly frameTime: number;
  /** θ of every frame, frame k at [k · dofCount, (k + 1) · dofCount). */
  readonly theta: Float64Array;
}

export class MotionError extends Error {
  override name = 'MotionError';
}

/** Checks the sizes and values of a motion's parts and builds it. */
export function createMotion(name: string, skeleton: Skeleton, theta: Float64Array, frameTime: number): Motion {
  const n = skeleton.dofCount;
  if (!(frameTime > 0) || !Number.isFinite(frameTime))
    throw new MotionError(`${name}: frame time must be a positive number of seconds, got ${frameTime}`);
  if (n === 0 ? theta.length !== 0 : theta.length % n !== 0) {
    throw new MotionError(`${name}: ${theta.length} values do not make whole frames of ${n} DOFs`);
  }
  for (let i = 0; i < theta.length; i++) {
    if (!Number.isFinite(theta[i]))
      throw new MotionError(
        `${name}: frame ${Math.floor(i / n)}, DOF "${skeleton.dofs[i % n].name}" is not a finite number`,
      );
  }
  const frameCount = n === 0 ? 1 : theta.length / n;
  return { name, skeleton, frameCount, frameTime, theta };
}

/** A view (not a copy) of frame k's θ; k is clamped into the clip. */
export function frameView(motion: Motion, k: number): Float64Array {
  const n = motion.skeleton.dofCount;
  const f = clampFrame(motion, k);
  return motion.theta.subarray(f * n, (f + 1) * n);
}

/** out ← θ of frame k (clamped into the clip); returns out. */
export function copyFrame(motion: Motion, k: number, out: Float64Array): Float64Array {
  out.set(frameView(motion, k));
  return out;
}

/** The nearest valid frame index: an integer in [0, frameCount − 1]. */
export function clampFrame(motion: Motion, k: number): number {
  if (!Number.isFinite(k)) return 0;
  const f = Math.round(k);
  return f < 0 ? 0 : f >= motion.frameCount ? motion.frameCount - 1 : f;
}

/** Duration of the clip from the first frame to the last, seconds. */
export function motionDuration(motion: Motion): number {
  return (motion.frameCount - 1) * motion.frameTime;
}

/** A motion with its own copy of θ (for edits that must not touch the original). */
export function cloneMotion(motion: Motion, name = motion.name): Motion {
  return { ...motion, name, theta: motion.theta.slice() };
}
