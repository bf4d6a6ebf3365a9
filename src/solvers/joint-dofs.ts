/**
 * What the geometric solvers (two-joint, CCD) need from one joint's DOFs: its local
 * rotation R and translation t from θ, the world axis of one rotation DOF, and the
 * way back from a rotation to the joint's Euler angles. Nothing here allocates, so
 * CCD's solve() can call it every joint step.
 *
 * These solvers turn rotations only. A joint they turn must list its translation DOFs
 * (if any) before its rotations, as every BVH joint does, so that turning the joint
 * does not move its own origin p_i (see jointRotationInfo).
 */
import type { Skeleton } from '../kinematics/skeleton';
import type { EulerOrder } from '../kinematics/rotation';
import { ProblemError } from './problem';
import { rotateByDof } from '../kinematics/fk';
import { quatRotateVec3At } from '../kinematics/packed';

/** Joint j's local R and t from θ (fk.ts); CCD and motion blending take it from here. */
export { jointLocal } from '../kinematics/fk';

export type RotationKind = 'ball' | 'hinge' | 'dofs';

export interface JointRotationInfo {
  readonly joint: number;
  /**
   * 'ball': three rotations about distinct principal axes (an Euler order): any
   * rotation can be written back with eulerIntoTheta. 'hinge': exactly one rotation.
   * 'dofs': any other set (two rotations, general axes): only per-DOF steps apply.
   */
  readonly kind: RotationKind;
  /** θ indices of the joint's rotation DOFs, in the joint's order. */
  readonly dofs: Int32Array;
  /** The Euler order of a 'ball' joint ('' otherwise). */
  readonly order: EulerOrder | '';
}

/** Classifies joint j's rotation DOFs; throws a ProblemError when a translation follows a rotation. */
export function jointRotationInfo(skeleton: Skeleton, j: number): JointRotationInfo {
  const joint = skeleton.joints[j];
  const rot: number[] = [];
  let seenRotation = false;
  for (const d of joint.dofs) {
    if (d.kind === 'rotation') {
      rot.push(d.index);
      seenRotation = true;
    } else if (seenRotation) {
      throw new ProblemError(
        `joint "${joint.name}": translation DOF ${d.name} follows a rotation, so turning the joint would move its own origin; list translations first`,
      );
    }
  }
  let kind: RotationKind = 'dofs';
  let order: EulerOrder | '' = '';
  if (rot.length === 1) kind = 'hinge';
  else if (rot.length === 3) {
    const p = rot.map((k) => skeleton.dofPrincipal[k]);
    if (p.every((a) => a >= 0) && new Set(p).size === 3) {
      kind = 'ball';
      order = p.map((a) => 'XYZ'[a]).join('') as EulerOrder;
    }
  }
  return { joint: j, kind, dofs: Int32Array.from(rot), order };
}

/**
 * The world axis of rotation DOF k of joint j: a = Q_parent R_1 ⋯ R_{d−1} a_k, the
 * lecture's Euler axes carried to the global frame (a_x = Q_{i−1} e_x, a_y = Q_{i−1} R_x e_y, …).
 * Qp holds the parent's orientation at Qp[qo..qo+3] (identity for a root). out gets the unit axis.
 */
export function dofWorldAxis(
  skeleton: Skeleton,
  theta: ArrayLike<number>,
  k: number,
  Qp: ArrayLike<number>,
  qo: number,
  out: Float64Array,
  oo: number,
): void {
  const { dofStart, dofKind, dofAxis } = skeleton;
  const j = skeleton.dofs[k].joint;
  _q[0] = Qp[qo];
  _q[1] = Qp[qo + 1];
  _q[2] = Qp[qo + 2];
  _q[3] = Qp[qo + 3];
  for (let d = dofStart[j]; d < k; d++) if (dofKind[d] === 0) rotateByDof(_q, 0, skeleton, theta, d);
  // a = q v q̄
  quatRotateVec3At(out, oo, _q, 0, dofAxis, 3 * k);
}
const _q = new Float64Array(4);

const _R = new Float64Array(9);
/** The axis indices (0 = x, 1 = y, 2 = z) of each order, three per order. */
const ORDER_AXES: Record<EulerOrder, Int8Array> = {
  XYZ: Int8Array.of(0, 1, 2),
  XZY: Int8Array.of(0, 2, 1),
  YXZ: Int8Array.of(1, 0, 2),
  YZX: Int8Array.of(1, 2, 0),
  ZXY: Int8Array.of(2, 0, 1),
  ZYX: Int8Array.of(2, 1, 0),
};

/** The three axis indices of an Euler order (for eulerAxesIntoTheta). */
export function orderAxes(order: EulerOrder): Int8Array {
  return ORDER_AXES[order];
}

/**
 * (cos(x/2), sin(x/2)) from (cos x, sin x) without trigonometry, into _half:
 * the half-angle formulas, each branch taken where it does not divide by ~0.
 */
const _half = new Float64Array(2);
function halfAngle(c: number, s: number): void {
  if (c >= 0) {
    // cos(x/2) = √((1 + cos x)/2) ≥ √½, sin(x/2) = sin x / (2 cos(x/2))
    const ch = Math.sqrt(0.5 * (1 + c));
    _half[0] = ch;
    _half[1] = s / (2 * ch);
  } else {
    // sin(x/2) = ±√((1 − cos x)/2) ≥ √½ in size, cos(x/2) = sin x / (2 sin(x/2))
    const sh = (s >= 0 ? 1 : -1) * Math.sqrt(0.5 * (1 - c));
    _half[1] = sh;
    _half[0] = s / (2 * sh);
  }
}

/**
 * Writes the Euler angles (a, b, c) of the unit quaternion q (at q[qo..qo+3]) for
 * order "ABC" into theta[dofs[0..2]], so that R_A(a) R_B(b) R_C(c) = q.
 *
 * The middle angle is b = atan2(s R_ik, √(R_ii² + R_ij²)) ∈ [−π/2, π/2] (accurate even
 * near gimbal lock, unlike asin), a = atan2(−s R_jk, R_kk), and then c is read from
 * q_c = (q_A(a) q_B(b))⁻¹ q rather than from R, so that the three angles rebuild q
 * to rounding even when a is ill-determined (at gimbal lock only a ± c is defined;
 * there a is 0 and c takes the whole angle). s = +1 for a cyclic order, −1 otherwise.
 * Of the equivalent triples, the one nearest the values already in θ is written.
 */
export function eulerIntoTheta(
  q: ArrayLike<number>,
  qo: number,
  order: EulerOrder,
  theta: Float64Array,
  dofs: ArrayLike<number>,
): void {
  const axes = ORDER_AXES[order];
  eulerAxesIntoTheta(q, qo, axes[0], axes[1], axes[2], theta, dofs);
}

/** eulerIntoTheta with the order given as its axis indices i, j, k (no lookups: CCD's hot loop). */
export function eulerAxesIntoTheta(
  q: ArrayLike<number>,
  qo: number,
  i: number,
  j: number,
  k: number,
  theta: Float64Array,
  dofs: ArrayLike<number>,
): void {
  const x = q[qo],
    y = q[qo + 1],
    z = q[qo + 2],
    w = q[qo + 3];
  rowsFromQuat(_R, q, qo);
  const s = eulerSign(i, j);
  const Rii = _R[3 * i + i],
    Rij = _R[3 * i + j];
  // cos b = √(R_ii² + R_ij²) ≥ 0, sin b = s R_ik
  const cosB = Math.sqrt(Rii * Rii + Rij * Rij),
    sinB = s * _R[3 * i + k];
  const b = Math.atan2(sinB, cosB);
  const Rjk = _R[3 * j + k],
    Rkk = _R[3 * k + k];
  // (cos a, sin a) ∝ (R_kk, −s R_jk); a = 0 at gimbal lock, where both vanish.
  const la = Math.sqrt(Rjk * Rjk + Rkk * Rkk);
  const a = la === 0 ? 0 : Math.atan2(-s * Rjk, Rkk);
  halfAngle(la === 0 ? 1 : Rkk / la, la === 0 ? 0 : (-s * Rjk) / la);
  const ca = _half[0],
    sa = _half[1];
  // (cos b, sin b) is a unit pair up to rounding; normalise it before halving.
  const lb = Math.sqrt(cosB * cosB + sinB * sinB);
  halfAngle(cosB / lb, sinB / lb);
  const cb = _half[0],
    sb = _half[1];
  // q_ab = q_A(a) q_B(b) = (cb sa e_i + ca sb e_j + sa sb e_i × e_j, ca cb), with e_i × e_j = s e_k.
  let px = 0,
    py = 0,
    pz = 0;
  const cross = s * sa * sb;
  const vi = cb * sa,
    vj = ca * sb;
  if (i === 0) px = vi;
  else if (i === 1) py = vi;
  else pz = vi;
  if (j === 0) px = vj;
  else if (j === 1) py = vj;
  else pz = vj;
  if (k === 0) px = cross;
  else if (k === 1) py = cross;
  else pz = cross;
  const pw = ca * cb;
  // q_c = q_abᵀ q (conjugate times q); its k-th and w components carry c.
  const cx = -px * w + pw * x - py * z + pz * y;
  const cy = -py * w + pw * y - pz * x + px * z;
  const cz = -pz * w + pw * z - px * y + py * x;
  const cw = pw * w + px * x + py * y + pz * z;
  const ck = k === 0 ? cx : k === 1 ? cy : cz;
  const c = 2 * Math.atan2(ck, cw);
  writeNearestEuler(theta, dofs, a, b, c);
}

/** R of the unit quaternion q (at q[qo..qo+3]) into R, row-major: R[3r + c] = R_rc. */
export function rowsFromQuat(R: Float64Array, q: ArrayLike<number>, qo: number): void {
  const x = q[qo],
    y = q[qo + 1],
    z = q[qo + 2],
    w = q[qo + 3];
  R[0] = 1 - 2 * (y * y + z * z);
  R[1] = 2 * (x * y - z * w);
  R[2] = 2 * (x * z + y * w);
  R[3] = 2 * (x * y + z * w);
  R[4] = 1 - 2 * (x * x + z * z);
  R[5] = 2 * (y * z - x * w);
  R[6] = 2 * (x * z - y * w);
  R[7] = 2 * (y * z + x * w);
  R[8] = 1 - 2 * (x * x + y * y);
}

/** s of an Euler order with axes i, j: +1 for a cyclic order (XYZ, YZX, ZXY), −1 otherwise. */
export function eulerSign(i: number, j: number): number {
  return (j - i + 3) % 3 === 1 ? 1 : -1;
}

/**
 * Writes into θ[dofs[0..2]] the Euler triple of one rotation nearest the values already
 * there. Every rotation has two triples, (a, b, c) and (a + π, π − b, c + π), and each
 * angle may move by 2π. Keeping the nearest means a solve does not jump to a far
 * representation (animation curves stay continuous, and limits, usually around the rest
 * pose, clamp the representation the joint is in).
 */
export function writeNearestEuler(theta: Float64Array, dofs: ArrayLike<number>, a: number, b: number, c: number): void {
  const a0 = theta[dofs[0]],
    b0 = theta[dofs[1]],
    c0 = theta[dofs[2]];
  const a1 = near(a, a0),
    b1 = near(b, b0),
    c1 = near(c, c0);
  const a2 = near(a + Math.PI, a0),
    b2 = near(Math.PI - b, b0),
    c2 = near(c + Math.PI, c0);
  const d1 = (a1 - a0) ** 2 + (b1 - b0) ** 2 + (c1 - c0) ** 2;
  const d2 = (a2 - a0) ** 2 + (b2 - b0) ** 2 + (c2 - c0) ** 2;
  if (d2 < d1) {
    theta[dofs[0]] = a2;
    theta[dofs[1]] = b2;
    theta[dofs[2]] = c2;
  } else {
    theta[dofs[0]] = a1;
    theta[dofs[1]] = b1;
    theta[dofs[2]] = c1;
  }
}

const TWO_PI = 2 * Math.PI;

/** x + 2πk for the whole k that brings it nearest `ref` (x itself when ref is not finite). */
function near(x: number, ref: number): number {
  if (!Number.isFinite(ref)) return x;
  return x + TWO_PI * Math.round((ref - x) / TWO_PI);
}

/** θ_k ← clamp(θ_k, min_k, max_k) for the given DOFs; returns whether any value moved. */
export function clampDofs(skeleton: Skeleton, theta: Float64Array, dofs: ArrayLike<number>): boolean {
  let moved = false;
  for (let d = 0; d < dofs.length; d++) {
    const k = dofs[d];
    const v = theta[k];
    const c = v < skeleton.dofMin[k] ? skeleton.dofMin[k] : v > skeleton.dofMax[k] ? skeleton.dofMax[k] : v;
    if (c !== v) {
      theta[k] = c;
      moved = true;
    }
  }
  return moved;
}
