/**
 * Conversions between the rotation representations the lecture uses: unit
 * quaternions [x, y, z, w], 3×3 and 4×4 column-major matrices (gl-matrix's and
 * three.js's layout, m[col·3 + row] and m[col·4 + row]), axis-angle, and Euler
 * angles in all six orders. Every pair converts both ways, directly or through the
 * quaternion.
 *
 * Euler angles are intrinsic and read left to right, as a BVH CHANNELS line does:
 * order 'ZXY' with angles (a, b, c) is R = R_Z(a) R_X(b) R_Y(c), i.e. rotate about z,
 * then about the new x, then about the newest y. The angles are given in the order's
 * own sequence (a belongs to the first letter). three.js's Euler order strings read
 * the same way ('XYZ' is R_X R_Y R_Z), but three's Euler(x, y, z, order) takes the
 * angles by axis, not by position: order 'ZXY' with (a, b, c) is three's
 * Euler(b, c, a, 'ZXY').
 *
 * Conversions follow gl-matrix (`out` first, `out` returned) and allocate nothing:
 * they use module-scope temporaries and call no user code, so they are safe to nest.
 * Degenerate inputs have documented results, never NaN from finite input.
 */
import { quatFromAxisAngle, quatMultiply, quatToAxisAngle, type Quat, type Vec3 } from './quat';
import {
  mat3FromMat4,
  mat3FromQuat,
  mat4FromQuat,
  quatFromMat3,
  quatFromMat4,
  type Mat3,
  type Mat4,
} from './rotation-matrix';

export * from './rotation-matrix';

export type EulerOrder = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX';
export const EULER_ORDERS: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

const AXIS_INDEX = { X: 0, Y: 1, Z: 2 } as const;

/**
 * Below this cos b (the cosine of the middle Euler angle) eulerFromMat3 treats the
 * rotation as in gimbal lock: only a ± c is defined, a takes it and c ≈ 0. Above it,
 * even very close to the lock, the general formulas still rebuild R to rounding
 * (a may be poorly determined there, but c is computed from a to make up for it);
 * the branch itself costs an error of at most cos b, hence so small a threshold.
 */
export const GIMBAL_EPS = 1e-14;

export function isEulerOrder(s: string): s is EulerOrder {
  return (EULER_ORDERS as readonly string[]).includes(s);
}

/** The three axis indices (0 = x, 1 = y, 2 = z) of an order, left to right. */
export function eulerAxes(order: EulerOrder): [number, number, number] {
  return [AXIS_INDEX[order[0] as 'X'], AXIS_INDEX[order[1] as 'X'], AXIS_INDEX[order[2] as 'X']];
}

const _q = new Float64Array(4);
const _qa = new Float64Array(4);
const _qb = new Float64Array(4);
const _m3 = new Float64Array(9);

// ---- Axis-angle ----------------------------------------------------------------

/**
 * R = R_axis(θ) as a matrix, Rodrigues' formula R = I + sin θ [a]× + (1 − cos θ)[a]×²
 * (computed through the quaternion). The axis need not be unit; a zero axis gives I.
 */
export function mat3FromAxisAngle(out: Mat3, axis: ArrayLike<number>, theta: number): Mat3 {
  return mat3FromQuat(out, quatFromAxisAngle(_q, axis, theta));
}

/** Axis (unit) and angle in [0, π] of a rotation matrix; the identity gives the x axis and 0. */
export function mat3ToAxisAngle(outAxis: Vec3, m: ArrayLike<number>): number {
  return quatToAxisAngle(outAxis, quatFromMat3(_q, m));
}

/** The 4×4 rotation [R_axis(θ) 0; 0 1] (see mat3FromAxisAngle). */
export function mat4FromAxisAngle(out: Mat4, axis: ArrayLike<number>, theta: number): Mat4 {
  return mat4FromQuat(out, quatFromAxisAngle(_q, axis, theta));
}

/** Axis and angle of the rotation of a 4×4 transform (see quatFromMat4). */
export function mat4ToAxisAngle(outAxis: Vec3, m: ArrayLike<number>): number {
  return quatToAxisAngle(outAxis, quatFromMat4(_q, m));
}

// ---- Euler angles --------------------------------------------------------------

/**
 * q = q_A(a) q_B(b) q_C(c) for order "ABC": intrinsic rotations, the first listed is
 * outermost. Angles in radians, given in the order's own sequence.
 */
export function quatFromEuler(out: Quat, a: number, b: number, c: number, order: EulerOrder): Quat {
  const i = AXIS_INDEX[order[0] as 'X'],
    j = AXIS_INDEX[order[1] as 'X'],
    k = AXIS_INDEX[order[2] as 'X'];
  _qa[0] = 0;
  _qa[1] = 0;
  _qa[2] = 0;
  _qa[i] = Math.sin(a / 2);
  _qa[3] = Math.cos(a / 2);
  _qb[0] = 0;
  _qb[1] = 0;
  _qb[2] = 0;
  _qb[j] = Math.sin(b / 2);
  _qb[3] = Math.cos(b / 2);
  // q_A q_B, then (q_A q_B) q_C with q_C's components read in place.
  quatMultiply(_q, _qa, _qb);
  _qa[0] = 0;
  _qa[1] = 0;
  _qa[2] = 0;
  _qa[k] = Math.sin(c / 2);
  _qa[3] = Math.cos(c / 2);
  return quatMultiply(out, _q, _qa);
}

/** R = R_A(a) R_B(b) R_C(c) as a column-major matrix. */
export function mat3FromEuler(out: Mat3, a: number, b: number, c: number, order: EulerOrder): Mat3 {
  return mat3FromQuat(out, quatFromEuler(_q, a, b, c, order));
}

/** [R_A(a) R_B(b) R_C(c) 0; 0 1] as a column-major 4×4 matrix. */
export function mat4FromEuler(out: Mat4, a: number, b: number, c: number, order: EulerOrder): Mat4 {
  return mat4FromQuat(out, quatFromEuler(_q, a, b, c, order));
}

/**
 * The Euler angles (a, b, c) of R for order "ABC", with a, c in [−π, π] and the
 * middle angle b in [−π/2, π/2]. With (i, j, k) the order's axes and s = +1 for a
 * cyclic order (XYZ, YZX, ZXY), −1 otherwise:
 *   b = atan2(s R_ik, √(R_ii² + R_ij²)),   a = atan2(−s R_jk, R_kk),
 *   c = atan2(s M_ji, M_jj)  with  M = R_A(a)ᵀ R = R_B(b) R_C(c),
 * so that c is computed from a and the pair stays consistent near gimbal lock.
 * At gimbal lock (cos b < GIMBAL_EPS) only a ± c is defined: a = atan2(s R_kj, R_jj)
 * takes all of it, as three.js does, and c comes out 0 up to rounding. In every case
 * the angles rebuild R to rounding.
 */
export function eulerFromMat3(out: Vec3, m: ArrayLike<number>, order: EulerOrder): Vec3 {
  const i = AXIS_INDEX[order[0] as 'X'],
    j = AXIS_INDEX[order[1] as 'X'],
    k = AXIS_INDEX[order[2] as 'X'];
  const s = (j - i + 3) % 3 === 1 ? 1 : -1;
  // R_rc of a column-major matrix is m[c·3 + r].
  const Rii = m[i * 3 + i],
    Rij = m[j * 3 + i],
    Rik = m[k * 3 + i];
  const Rji = m[i * 3 + j],
    Rjj = m[j * 3 + j],
    Rjk = m[k * 3 + j];
  const Rki = m[i * 3 + k],
    Rkj = m[j * 3 + k],
    Rkk = m[k * 3 + k];
  const cosB = Math.sqrt(Rii * Rii + Rij * Rij);
  // b = atan2(sin b, cos b) is accurate everywhere, unlike asin near ±π/2.
  const b = Math.atan2(s * Rik, cosB);
  // Away from gimbal lock a comes from column k; at it, column k is (0, 0, ±1) and
  // a takes the whole in-plane rotation a ± c from column j, leaving c ≈ 0.
  const a = cosB > GIMBAL_EPS ? Math.atan2(-s * Rjk, Rkk) : Math.atan2(s * Rkj, Rjj);
  const ca = Math.cos(a),
    sa = Math.sin(a);
  // Row j of M = R_A(a)ᵀ R is cos a · (row j of R) + s sin a · (row k of R), and row j
  // of R_B(b) R_C(c) is row j of R_C(c) = (s sin c at column i, cos c at column j).
  const c = Math.atan2(s * (ca * Rji + s * sa * Rki), ca * Rjj + s * sa * Rkj);
  // A NaN or infinite entry would spread; the identity's angles are the fallback.
  if (!Number.isFinite(a + b + c)) {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
    return out;
  }
  out[0] = a;
  out[1] = b;
  out[2] = c;
  return out;
}

/** The Euler angles of a quaternion (any non-zero length) for an order (see eulerFromMat3). */
export function eulerFromQuat(out: Vec3, q: ArrayLike<number>, order: EulerOrder): Vec3 {
  return eulerFromMat3(out, mat3FromQuat(_m3, q), order);
}

/** The Euler angles of the rotation of a 4×4 transform (see eulerFromMat3). */
export function eulerFromMat4(out: Vec3, m: ArrayLike<number>, order: EulerOrder): Vec3 {
  return eulerFromMat3(out, mat3FromMat4(_m3, m), order);
}

/** The Euler angles of R_axis(θ) (see eulerFromMat3). */
export function eulerFromAxisAngle(out: Vec3, axis: ArrayLike<number>, theta: number, order: EulerOrder): Vec3 {
  return eulerFromQuat(out, quatFromAxisAngle(_q, axis, theta), order);
}

/** Axis (into outAxis) and angle in [0, π] of R_A(a) R_B(b) R_C(c). */
export function axisAngleFromEuler(outAxis: Vec3, a: number, b: number, c: number, order: EulerOrder): number {
  return quatToAxisAngle(outAxis, quatFromEuler(_q, a, b, c, order));
}
