/**
 * Where a bone's unit cylinder (along y, centred on the origin) goes to span from one
 * joint to another: every skeleton view (chain, character, race poses) draws bones so.
 */
import { Vector3, type Quaternion } from 'three';

const _y = new Vector3(0, 1, 0);
const _d = new Vector3();

/**
 * The bone from joint `from` to joint `to` of the FK positions `p` (3 a joint): its
 * centre in `centre`, the rotation turning y onto it in `q`, and its length (returned;
 * the cylinder's y scale). A zero-length bone has no direction and leaves `q` as it was.
 */
export function boneFrame(p: ArrayLike<number>, from: number, to: number, centre: Vector3, q: Quaternion): number {
  const a = 3 * from,
    b = 3 * to;
  _d.set(p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]);
  const len = _d.length();
  centre.set((p[a] + p[b]) * 0.5, (p[a + 1] + p[b + 1]) * 0.5, (p[a + 2] + p[b + 2]) * 0.5);
  if (len > 0) q.setFromUnitVectors(_y, _d.divideScalar(len));
  return len;
}
