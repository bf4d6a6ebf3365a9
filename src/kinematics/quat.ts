/**
 * Unit quaternions [x, y, z, w] stored in Float64Arrays (gl-matrix's layout, in
 * double precision). Functions follow gl-matrix: `out` first, `out` returned, and
 * `out` may alias an input. Hot loops in fk.ts inline these by hand; this module
 * is for everything else.
 */
export type Quat = Float64Array | number[];
export type Vec3 = Float64Array | number[];

export function quatCreate(): Float64Array {
  const q = new Float64Array(4);
  q[3] = 1;
  return q;
}

export function quatIdentity(out: Quat): Quat {
  out[0] = 0; out[1] = 0; out[2] = 0; out[3] = 1;
  return out;
}

export function quatCopy(out: Quat, a: ArrayLike<number>, offset = 0): Quat {
  out[0] = a[offset]; out[1] = a[offset + 1]; out[2] = a[offset + 2]; out[3] = a[offset + 3];
  return out;
}

/** out = a · b (apply b first, then a, when rotating vectors). */
export function quatMultiply(out: Quat, a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = ax * bw + aw * bx + ay * bz - az * by;
  out[1] = ay * bw + aw * by + az * bx - ax * bz;
  out[2] = az * bw + aw * bz + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** out = q̄, the inverse of a unit quaternion (Qᵀ for its matrix). */
export function quatConjugate(out: Quat, q: ArrayLike<number>): Quat {
  out[0] = -q[0]; out[1] = -q[1]; out[2] = -q[2]; out[3] = q[3];
  return out;
}

/** out = āb, the quaternion of Aᵀ B. */
export function quatConjugateMultiply(out: Quat, a: ArrayLike<number>, b: ArrayLike<number>): Quat {
  const ax = -a[0], ay = -a[1], az = -a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = ax * bw + aw * bx + ay * bz - az * by;
  out[1] = ay * bw + aw * by + az * bx - ax * bz;
  out[2] = az * bw + aw * bz + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/**
 * Normalises q. A zero (or non-finite) quaternion has no direction, so it becomes the
 * identity rather than NaN, as three.js's Quaternion.normalize does.
 */
export function quatNormalize(out: Quat, q: ArrayLike<number>): Quat {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const len = Math.sqrt(x * x + y * y + z * z + w * w);
  if (!(len > 0) || !Number.isFinite(len)) return quatIdentity(out);
  const inv = 1 / len;
  out[0] = x * inv; out[1] = y * inv; out[2] = z * inv; out[3] = w * inv;
  return out;
}

/**
 * q = (sin(θ/2) a, cos(θ/2)) for a rotation θ about axis a. A zero axis gives the
 * identity; the axis need not be unit.
 */
export function quatFromAxisAngle(out: Quat, axis: ArrayLike<number>, theta: number): Quat {
  const ax = axis[0], ay = axis[1], az = axis[2];
  const len = Math.sqrt(ax * ax + ay * ay + az * az);
  if (!(len > 0)) return quatIdentity(out);
  const s = Math.sin(theta / 2) / len;
  out[0] = ax * s; out[1] = ay * s; out[2] = az * s; out[3] = Math.cos(theta / 2);
  return out;
}

/**
 * Axis and angle of a unit quaternion, angle in [0, π]. The identity has no axis; it
 * returns the x axis with angle 0.
 */
export function quatToAxisAngle(outAxis: Vec3, q: ArrayLike<number>): number {
  let x = q[0], y = q[1], z = q[2], w = q[3];
  // q and −q are the same rotation; pick w ≥ 0 so that the angle is in [0, π].
  if (w < 0) { x = -x; y = -y; z = -z; w = -w; }
  const s = Math.sqrt(x * x + y * y + z * z);
  if (s < 1e-15) {
    outAxis[0] = 1; outAxis[1] = 0; outAxis[2] = 0;
    return 0;
  }
  outAxis[0] = x / s; outAxis[1] = y / s; outAxis[2] = z / s;
  // θ = 2 atan2(‖v‖, w) is accurate near 0 and π, unlike 2 acos(w).
  return 2 * Math.atan2(s, w);
}

/** out = q v q̄, the vector v rotated by q. */
export function quatRotateVec3(out: Vec3, q: ArrayLike<number>, v: ArrayLike<number>): Vec3 {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  // t = 2 q⃗ × v;  v' = v + w t + q⃗ × t
  const tx = 2 * (qy * vz - qz * vy);
  const ty = 2 * (qz * vx - qx * vz);
  const tz = 2 * (qx * vy - qy * vx);
  out[0] = vx + qw * tx + (qy * tz - qz * ty);
  out[1] = vy + qw * ty + (qz * tx - qx * tz);
  out[2] = vz + qw * tz + (qx * ty - qy * tx);
  return out;
}

/** Spherical linear interpolation along the shorter arc; out may alias a or b. */
export function quatSlerp(out: Quat, a: ArrayLike<number>, b: ArrayLike<number>, t: number): Quat {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  let cos = ax * bx + ay * by + az * bz + aw * bw;
  if (cos < 0) { cos = -cos; bx = -bx; by = -by; bz = -bz; bw = -bw; }
  let k0: number, k1: number;
  if (cos > 1 - 1e-9) {
    // Nearly parallel: the lerp is exact to rounding and avoids dividing by sin Ω ≈ 0.
    k0 = 1 - t; k1 = t;
  } else {
    const omega = Math.acos(cos);
    const sin = Math.sin(omega);
    k0 = Math.sin((1 - t) * omega) / sin;
    k1 = Math.sin(t * omega) / sin;
  }
  out[0] = k0 * ax + k1 * bx; out[1] = k0 * ay + k1 * by;
  out[2] = k0 * az + k1 * bz; out[3] = k0 * aw + k1 * bw;
  return quatNormalize(out, out);
}

/** The angle between two rotations, in [0, π]; q and −q are the same rotation. */
export function quatAngleBetween(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * Math.acos(Math.min(1, d));
}
