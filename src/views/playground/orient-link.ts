/**
 * The target orientation Q̃ in the playground's link: `orient=x,y,z,w`, a unit
 * quaternion (absent: a position-only target). Written to 1e-5 per component, so a
 * link reads back the orientation it was written from.
 */
import { t } from '../../i18n';

/** The link errors' words, in the page's language. */
const L = () => t().playground.links;

export type Quaternion = [number, number, number, number];

/** How far from 1 the norm of a linked quaternion may be (a hand-typed 0.7071 is 1e-5 off). */
const UNIT_TOLERANCE = 1e-3;

/** Reads `orient`'s value; throws a message saying what is wrong with it. */
export function parseOrient(v: string): Quaternion {
  const parts = v.split(',');
  if (parts.length !== 4) throw new Error(L().orientCount(String(parts.length)));
  const q = parts.map((s) => {
    const x = Number(s);
    if (s.trim() === '' || !Number.isFinite(x)) throw new Error(L().notNumber(s));
    return x;
  });
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (Math.abs(n - 1) > UNIT_TOLERANCE) throw new Error(L().orientNorm(n.toPrecision(4)));
  return quantiseQuaternion(q);
}

/** Normalised, each component to 1e-5, with q and −q (the same rotation) written with w ≥ 0. */
export function quantiseQuaternion(q: ArrayLike<number>): Quaternion {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  const s = (q[3] < 0 ? -1 : 1) / n;
  const r = (x: number) => Math.round(x * s * 1e5) / 1e5 + 0;
  return [r(q[0]), r(q[1]), r(q[2]), r(q[3])];
}
