/**
 * Loading BVH text into a Motion, in a form that can cross a worker boundary: the
 * hierarchy as plain specs and θ as one transferable Float64Array. The worker runs
 * `parseBvhPayload` (off the main thread for big files); the page rebuilds the
 * skeleton from the specs with `motionFromPayload` (cheap: no per-frame work).
 */
import { clipSpecs, makeClip, type BvhJointSpec } from '../bvh/clip';
import { BvhParseError } from '../bvh/errors';
import { readBvh } from '../bvh/read';
import { createMotion, type Motion } from './motion';

export interface MotionPayload {
  readonly name: string;
  readonly specs: BvhJointSpec[];
  readonly frameTime: number;
  /** frames × dofCount, radians and file length units (at least one frame). */
  readonly theta: Float64Array;
}

/** Where a load failed: the file's name, and the line and column when the text is malformed. */
export interface LoadFailure {
  readonly name: string;
  readonly message: string;
  readonly line?: number;
  readonly column?: number;
}

/** "walk.bvh:125:1: frame 6 has 56 values, expected 57" (or "walk.bvh: message"). */
export function describeFailure(f: LoadFailure): string {
  return f.line !== undefined ? `${f.name}:${f.line}:${f.column ?? 1}: ${f.message}` : `${f.name}: ${f.message}`;
}

/** A thrown value as a LoadFailure for a file. */
export function failureOf(name: string, e: unknown): LoadFailure {
  if (e instanceof BvhParseError) return { name, message: e.reason, line: e.line, column: e.column };
  return { name, message: e instanceof Error ? e.message : String(e) };
}

/**
 * Parses BVH text into a payload. θ reuses the parsed motion's buffer when the
 * channels are already in DOF order (the usual case), so a 100 MB file does not hold
 * two copies of its numbers.
 */
export function parseBvhPayload(text: string, name: string): MotionPayload {
  const clip = readBvh(text);
  const { channelToDof, channelScale, channelCount: C, frameCount, skeleton } = clip;
  const n = skeleton.dofCount;
  let identity = true;
  for (let c = 0; c < C; c++)
    if (channelToDof[c] !== c) {
      identity = false;
      break;
    }
  let theta: Float64Array;
  if (frameCount === 0) theta = new Float64Array(n);
  else if (identity) {
    theta = clip.motion;
    // θ[c] = motion[c] · scale[c], in place.
    for (let f = 0, o = 0; f < frameCount; f++, o += C) for (let c = 0; c < C; c++) theta[o + c] *= channelScale[c];
  } else {
    theta = new Float64Array(frameCount * n);
    for (let f = 0; f < frameCount; f++)
      for (let c = 0; c < C; c++) theta[f * n + channelToDof[c]] = clip.motion[f * C + c] * channelScale[c];
  }
  return { name, specs: clipSpecs(clip), frameTime: clip.frameTime, theta };
}

/** The Motion of a payload (the skeleton is rebuilt from the specs). */
export function motionFromPayload(p: MotionPayload): Motion {
  const skeleton = makeClip(p.specs, new Float64Array(0), 0, p.frameTime).skeleton;
  return createMotion(p.name, skeleton, p.theta, p.frameTime);
}
