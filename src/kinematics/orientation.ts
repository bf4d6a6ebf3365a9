/**
 * From orientations back to rotations. FK turns local rotations R_i into global
 * orientations Q_i = Q_parent R_i; these functions undo that and compare frames.
 */
import type { Skeleton } from './skeleton';

/** R_i = Q_parentᵀ Q_i for every joint (R_i = Q_i at a root), 4 per joint in outR. */
export function rotationsFromOrientations(skeleton: Skeleton, Q: ArrayLike<number>, outR: Float64Array): Float64Array {
  const { parents, jointCount: n } = skeleton;
  for (let i = 0; i < n; i++) relativeRotationInto(Q, i, parents[i], outR, 4 * i);
  return outR;
}

/**
 * R_i^j = Q_jᵀ Q_i: the rotation of joint i's frame seen from joint j's frame.
 * j < 0 means the world frame (R_i^world = Q_i).
 */
export function relativeRotation(Q: ArrayLike<number>, i: number, j: number, out: Float64Array | number[]): Float64Array | number[] {
  relativeRotationInto(Q, i, j, out, 0);
  return out;
}

function relativeRotationInto(Q: ArrayLike<number>, i: number, j: number, out: Float64Array | number[], o: number): void {
  const bx = Q[4 * i], by = Q[4 * i + 1], bz = Q[4 * i + 2], bw = Q[4 * i + 3];
  if (j < 0) {
    out[o] = bx; out[o + 1] = by; out[o + 2] = bz; out[o + 3] = bw;
    return;
  }
  // Q_jᵀ is the conjugate (−x, −y, −z, w) of a unit quaternion.
  const ax = -Q[4 * j], ay = -Q[4 * j + 1], az = -Q[4 * j + 2], aw = Q[4 * j + 3];
  out[o] = ax * bw + aw * bx + ay * bz - az * by;
  out[o + 1] = ay * bw + aw * by + az * bx - ax * bz;
  out[o + 2] = az * bw + aw * bz + ax * by - ay * bx;
  out[o + 3] = aw * bw - ax * bx - ay * by - az * bz;
}
