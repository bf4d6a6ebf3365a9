/** What a lesson's scene reads from a BVH clip (built-in or loaded), apart from scene.ts so builtins.ts can use it. */
import type { Skeleton } from '../kinematics/skeleton';

/** A BVH clip as a scene needs it: its skeleton, frame count and the pose θ (radians) at a frame. */
export interface BvhScene {
  readonly skeleton: Skeleton;
  readonly frameCount: number;
  /** Seconds per frame, when the loader knows it (the clip trace then gives each frame's time). */
  readonly frameTime?: number;
  pose(frame: number): Float64Array;
}

/** Loads a BVH scene by the path the lesson gives. Supplied by the caller (files in the CLI, fetch in the page). */
export type BvhLoader = (file: string) => BvhScene;
