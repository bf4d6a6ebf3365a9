/**
 * The numbers a BVH clip may hold, so that everything computed from it stays finite:
 * offsets and position channels within ±MAX_COORDINATE (kinematics/magnitudes.ts), a
 * frame time within [MIN_FRAME_TIME, MAX_FRAME_TIME], rotations any finite number of
 * degrees (cos and sin of a finite angle are finite). The reader refuses anything else
 * at its line and column, makeClip refuses it, and the writer never writes it, so a
 * file kinelab writes is always a file kinelab reads.
 */
import { MAX_COORDINATE } from '../kinematics/magnitudes';

/** 1 µs per frame (a million frames a second): far above any capture rate. */
export const MIN_FRAME_TIME = 1e-6;
/** One frame an hour: time-lapse at most. Keeps fps, duration and playback time finite and readable. */
export const MAX_FRAME_TIME = 3600;

/** What the error says about a coordinate beyond the bound, e.g. "1e308 is beyond ±1e9, …". */
export function coordinateProblem(text: string): string {
  return `${text} is beyond ±${short(MAX_COORDINATE)}, the largest coordinate kinelab accepts`;
}

/** Why a frame time cannot be used, or null if it can. */
export function frameTimeProblem(frameTime: number, text = String(frameTime)): string | null {
  if (frameTime >= MIN_FRAME_TIME && frameTime <= MAX_FRAME_TIME) return null;
  const range = `${short(MIN_FRAME_TIME)} … ${MAX_FRAME_TIME} s`;
  return `the frame time ${text} is outside ${range}, the frame times kinelab accepts`;
}

/** 1e9 rather than 1000000000 or 1e+9. */
function short(v: number): string {
  return v.toExponential().replace('e+', 'e');
}
