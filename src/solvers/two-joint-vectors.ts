/**
 * The 3-vector algebra of the two-joint solver, on Float64Array out-parameters (out
 * first): products, the part perpendicular to an axis, the angle about an axis, and
 * Rodrigues' rotation.
 */
import type { Vec3Tuple } from './problem';

// Private to angleAbout, which runs while the caller's temporaries hold values.
const _aa = new Float64Array(3),
  _bb = new Float64Array(3);

export const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const norm = (a: ArrayLike<number>) => Math.hypot(a[0], a[1], a[2]);
export function sub(out: Float64Array, a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}
export function cross(out: Float64Array, a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const x = a[1] * b[2] - a[2] * b[1],
    y = a[2] * b[0] - a[0] * b[2],
    z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}
/** Normalises a in place; returns its former length (0 leaves it zero). */
export function normalize(a: Float64Array): number {
  const l = norm(a);
  if (l > 0) {
    a[0] /= l;
    a[1] /= l;
    a[2] /= l;
  }
  return l;
}
/** out = a − (a·n) n: the part of a perpendicular to the unit vector n. */
export function perp(out: Float64Array, a: ArrayLike<number>, n: ArrayLike<number>): Float64Array {
  const s = dot(a, n);
  out[0] = a[0] - s * n[0];
  out[1] = a[1] - s * n[1];
  out[2] = a[2] - s * n[2];
  return out;
}
/** Some unit vector perpendicular to a (a need not be unit; zero gives +y). */
export function anyPerpendicular(out: Float64Array, a: ArrayLike<number>): Float64Array {
  // Cross with the world axis least aligned with a.
  const ax = Math.abs(a[0]),
    ay = Math.abs(a[1]),
    az = Math.abs(a[2]);
  if (ax <= ay && ax <= az) {
    out[0] = 0;
    out[1] = -a[2];
    out[2] = a[1];
  } else if (ay <= az) {
    out[0] = a[2];
    out[1] = 0;
    out[2] = -a[0];
  } else {
    out[0] = -a[1];
    out[1] = a[0];
    out[2] = 0;
  }
  if (!(normalize(out) > 0)) {
    out[0] = 0;
    out[1] = 1;
    out[2] = 0;
  }
  return out;
}
/** The angle φ ∈ (−π, π] about unit axis n that turns a's part ⊥ n toward b's: atan2(n·(a⊥ × b⊥), a⊥·b⊥). */
export function angleAbout(n: ArrayLike<number>, a: ArrayLike<number>, b: ArrayLike<number>): number {
  perp(_aa, a, n);
  perp(_bb, b, n);
  const c = dot(_aa, _bb);
  cross(_aa, _aa, _bb);
  const s = dot(n, _aa);
  return s === 0 && c === 0 ? 0 : Math.atan2(s, c);
}
/** out = R_n(φ) v (Rodrigues): v cos φ + (n × v) sin φ + n (n·v)(1 − cos φ), n unit. */
export function rotate(out: Float64Array, n: ArrayLike<number>, phi: number, v: ArrayLike<number>): Float64Array {
  const c = Math.cos(phi),
    s = Math.sin(phi),
    k = dot(n, v) * (1 - c);
  const cx = n[1] * v[2] - n[2] * v[1],
    cy = n[2] * v[0] - n[0] * v[2],
    cz = n[0] * v[1] - n[1] * v[0];
  out[0] = v[0] * c + cx * s + n[0] * k;
  out[1] = v[1] * c + cy * s + n[1] * k;
  out[2] = v[2] * c + cz * s + n[2] * k;
  return out;
}
export const wrap = (a: number) => (a > Math.PI ? a - 2 * Math.PI : a <= -Math.PI ? a + 2 * Math.PI : a);
export const tuple = (a: ArrayLike<number>): Vec3Tuple => [a[0], a[1], a[2]];
