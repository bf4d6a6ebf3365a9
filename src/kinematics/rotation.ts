/**
 * Conversions between the rotation representations the lecture uses: unit
 * quaternions [x, y, z, w], 3×3 and 4×4 column-major matrices (gl-matrix's layout,
 * m[col·3 + row]), axis-angle, and Euler angles in all six orders.
 *
 * Euler angles are intrinsic and read left to right, as a BVH CHANNELS line does:
 * order 'ZXY' with angles (a, b, c) is R = R_Z(a) R_X(b) R_Y(c). This is also how
 * three.js's Euler order strings read ('XYZ' is R_X R_Y R_Z).
 */
import { mat3, mat4, quat } from 'gl-matrix';
import { quatFromAxisAngle, quatMultiply, quatNormalize, quatToAxisAngle, type Quat, type Vec3 } from './quat';

export type EulerOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
export const EULER_ORDERS: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
export type Mat3 = Float64Array | number[];
export type Mat4 = Float64Array | number[];

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;

export function isEulerOrder(s: string): s is EulerOrder {
  return (EULER_ORDERS as readonly string[]).includes(s);
}

/** The three axis indices (0 = x, 1 = y, 2 = z) of an order, left to right. */
export function eulerAxes(order: EulerOrder): [number, number, number] {
  return [AXIS_INDEX[order[0] as 'X'], AXIS_INDEX[order[1] as 'X'], AXIS_INDEX[order[2] as 'X']];
}

/** out = R as a unit quaternion (Shepperd's method, via gl-matrix). */
export function quatFromMat3(out: Quat, m: ArrayLike<number>): Quat {
  quat.fromMat3(out as quat, m as unknown as mat3);
  return quatNormalize(out, out);
}

/** out = the rotation matrix of a unit quaternion, column-major. */
export function mat3FromQuat(out: Mat3, q: ArrayLike<number>): Mat3 {
  mat3.fromQuat(out as mat3, q as unknown as quat);
  return out;
}

/** out = the 4×4 rigid transform [R(q) p; 0 1], column-major. */
export function mat4FromRotationTranslation(out: Mat4, q: ArrayLike<number>, p: ArrayLike<number>): Mat4 {
  mat4.fromRotationTranslation(out as mat4, q as unknown as quat, p as unknown as [number, number, number]);
  return out;
}

/** The rotation of a rigid 4×4 transform as a unit quaternion. */
export function quatFromMat4(out: Quat, m: ArrayLike<number>): Quat {
  const r = new Float64Array([m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]);
  return quatFromMat3(out, r);
}

/** R = R_axis(θ) as a matrix: Rodrigues' formula R = I + sin θ [a]× + (1 − cos θ)[a]×². */
export function mat3FromAxisAngle(out: Mat3, axis: ArrayLike<number>, theta: number): Mat3 {
  const q = quatFromAxisAngle(new Float64Array(4), axis, theta);
  return mat3FromQuat(out, q);
}

/** Axis (unit) and angle in [0, π] of a rotation matrix. */
export function mat3ToAxisAngle(outAxis: Vec3, m: ArrayLike<number>): number {
  const q = quatFromMat3(new Float64Array(4), m);
  return quatToAxisAngle(outAxis, q);
}

/**
 * q = q_A(a) q_B(b) q_C(c) for order "ABC": intrinsic rotations, the first listed is
 * outermost. Angles in radians, given in the order's own sequence.
 */
export function quatFromEuler(out: Quat, a: number, b: number, c: number, order: EulerOrder): Quat {
  const [i, j, k] = eulerAxes(order);
  const qa = [0, 0, 0, Math.cos(a / 2)]; qa[i] = Math.sin(a / 2);
  const qb = [0, 0, 0, Math.cos(b / 2)]; qb[j] = Math.sin(b / 2);
  const qc = [0, 0, 0, Math.cos(c / 2)]; qc[k] = Math.sin(c / 2);
  quatMultiply(out, qa, qb);
  return quatMultiply(out, out, qc);
}

/** R = R_A(a) R_B(b) R_C(c) as a column-major matrix. */
export function mat3FromEuler(out: Mat3, a: number, b: number, c: number, order: EulerOrder): Mat3 {
  return mat3FromQuat(out, quatFromEuler(new Float64Array(4), a, b, c, order));
}

/**
 * The Euler angles (a, b, c) of R for order "ABC", with the middle angle b in
 * [−π/2, π/2]. At gimbal lock (|b| = π/2) only a ± c is defined; c is set to 0.
 *
 * With (i, j, k) the order's axes and s = +1 for a cyclic order (XYZ, YZX, ZXY),
 * −1 otherwise:  b = asin(s R_ik),  a = atan2(−s R_jk, R_kk),  c = atan2(−s R_ij, R_ii).
 */
export function eulerFromMat3(out: Vec3, m: ArrayLike<number>, order: EulerOrder): Vec3 {
  const [i, j, k] = eulerAxes(order);
  const s = (j - i + 3) % 3 === 1 ? 1 : -1;
  // R[r][c] of a column-major matrix is m[c·3 + r].
  const R = (r: number, c: number) => m[c * 3 + r];
  const sinB = Math.max(-1, Math.min(1, s * R(i, k)));
  const b = Math.asin(sinB);
  if (Math.abs(sinB) < 1 - 1e-12) {
    out[0] = Math.atan2(-s * R(j, k), R(k, k));
    out[1] = b;
    out[2] = Math.atan2(-s * R(i, j), R(i, i));
  } else {
    out[0] = Math.atan2(s * R(k, j), R(j, j));
    out[1] = b;
    out[2] = 0;
  }
  return out;
}

/** The Euler angles of a unit quaternion for an order (see eulerFromMat3). */
export function eulerFromQuat(out: Vec3, q: ArrayLike<number>, order: EulerOrder): Vec3 {
  return eulerFromMat3(out, mat3FromQuat(new Float64Array(9), q), order);
}
