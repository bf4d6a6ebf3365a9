/**
 * The project's own characters and clips, for lessons that need no file: the
 * humanoid of src/motion at θ = 0 (the T-pose), and its walk and wave written as BVH
 * text by src/bvh's writer and read back by its reader, so a lesson plays exactly
 * what a student gets from the motion view's download. Each is made once.
 */
import type { Skeleton } from '../kinematics/skeleton';
import { poseAtFrame, readBvh } from '../bvh';
import { builtInMotion } from '../motion/builtins';
import { humanoidSkeleton } from '../motion/humanoid';
import type { BUILTIN_CHARACTERS, BUILTIN_CLIPS } from './schema';
import type { BvhScene } from './bvh-scene';

export type BuiltInCharacter = (typeof BUILTIN_CHARACTERS)[number];
export type BuiltInClip = (typeof BUILTIN_CLIPS)[number];

const clips = new Map<BuiltInClip, BvhScene & { readonly bvh: string }>();

export function builtInCharacter(name: BuiltInCharacter): Skeleton {
  // One character so far; the switch keeps a new one from being silently the humanoid.
  switch (name) {
    case 'humanoid':
      return humanoidSkeleton();
  }
}

/** A built-in clip as a BVH scene, with the BVH text it was read from. */
export function builtInClip(name: BuiltInClip): BvhScene & { readonly bvh: string } {
  let scene = clips.get(name);
  if (!scene) {
    const { bvh } = builtInMotion(name);
    const clip = readBvh(bvh);
    scene = {
      skeleton: clip.skeleton,
      frameCount: clip.frameCount,
      frameTime: clip.frameTime,
      pose: (frame) => poseAtFrame(clip, frame),
      bvh,
    };
    clips.set(name, scene);
  }
  return scene;
}
