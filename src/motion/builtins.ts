/**
 * The built-in motions, each as a Motion, a BvhClip and BVH text written by the
 * project's own writer (src/bvh). The motion view opens the walk first, so a
 * newcomer sees a character moving without any external file.
 */
import type { BvhClip } from '../bvh/clip';
import { writeBvh } from '../bvh/write';
import { clipFromMotion } from './bvh-motion';
import { humanoidWalk, humanoidWave } from './humanoid-clips';
import type { Motion } from './motion';

export type BuiltInId = 'walk' | 'wave';

export interface BuiltInMotion {
  readonly id: BuiltInId;
  readonly title: string;
  /** A file name for downloads, e.g. "kinelab-walk.bvh". */
  readonly fileName: string;
  readonly motion: Motion;
  readonly clip: BvhClip;
  readonly bvh: string;
}

export const BUILT_IN_IDS: readonly BuiltInId[] = ['walk', 'wave'];

/** One built-in motion, made afresh (its θ is the caller's to edit). */
export function builtInMotion(id: BuiltInId): BuiltInMotion {
  const motion = id === 'walk' ? humanoidWalk() : humanoidWave();
  const clip = clipFromMotion(motion);
  return { id, title: motion.name, fileName: `kinelab-${id}.bvh`, motion, clip, bvh: writeBvh(clip) };
}
