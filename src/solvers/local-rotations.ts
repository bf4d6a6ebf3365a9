/**
 * Ball joints stepped on SO(3) instead of through their three Euler angles (LM's option
 * rotations: 'local'). A moving joint whose moving DOFs are exactly its three rotations,
 * about three different principal axes (a ball in any of the six Euler orders), keeps
 * its local rotation R_j as a unit quaternion. Its three Jacobian columns are the
 * rotations about the parent frame's axes at the joint's pivot,
 *   a_x = Q_parent e_x,  a_y = Q_parent e_y,  a_z = Q_parent e_z,   ∂x/∂ω = a × (x − p_j),
 * and a step ω (those three entries of Δθ, in the parent frame) moves it by
 *   R_j ← exp([ω]) R_j,   i.e.  q_j ← exp(ω/2) ⊗ q_j,   exp(ω/2) = (sin(φ/2) ω/φ, cos(φ/2)), φ = ‖ω‖.
 * Why: FK of a trial point then needs one sin/cos pair per ball joint (the exponential)
 * instead of three (one per Euler angle), and the columns no longer depend on the Euler
 * angles (no gimbal lock in the step). Every other DOF stays additive in θ.
 *
 * θ stays the pose vector everyone reads: writeEuler puts each ball joint's Euler
 * angles back into θ from its quaternion (eulerAxesIntoTheta: each angle on the branch
 * nearest the value already there, and of the two triples of one rotation the nearer).
 *
 * Column ↔ axis: the column of the DOF about principal axis a carries ω_a (so a ZXY
 * ball's first column, its Z DOF, is the rotation about Q_parent e_z).
 */
import type { Problem } from './problem';
import { eulerAxesIntoTheta, eulerSign, rowsFromQuat, writeNearestEuler } from './joint-dofs';
import { quatFromEuler, type EulerOrder } from '../kinematics/rotation';

export class LocalRotations {
  /** Per joint: its slot b among the ball joints stepped on SO(3), or −1. */
  readonly slot: Int32Array;
  /** How many ball joints are stepped on SO(3). */
  readonly count: number;
  /** Per ball b: the θ index of its first rotation DOF (where R_j is applied in FK). */
  readonly firstDof: Int32Array;
  /** Per ball b and axis a ∈ {x, y, z}: the θ index and the column of J of the DOF about e_a (3 per ball). */
  readonly axisDof: Int32Array;
  readonly axisCol: Int32Array;
  /** Per ball b: its rotation DOFs in the joint's (Euler) order, and their axis indices (3 per ball). */
  readonly orderDofs: readonly Int32Array[];
  readonly orderAxes: Int8Array;
  /** Per ball b: its Euler order, e.g. 'ZXY'. */
  readonly orders: readonly EulerOrder[];
  /** Per column of J: 1 when it belongs to a ball joint stepped on SO(3). */
  readonly colBall: Uint8Array;
  /** Per column of J: the ball b whose first column (of three, contiguous) it is, or −1. */
  readonly colFirstBall: Int32Array;
  /** Per ball b: the parent joint (−1 for a root), whose frame Q_parent carries the axes. */
  readonly parent: Int32Array;
  /** Per ball b: 1 when the joint has no DOFs but its three rotations (FK skips its DOF loop). */
  readonly pure: Uint8Array;
  /** Per ball b: the pivot p_j (the frame's origin just before R_j), written by evaluateLocalFk (3 per ball). */
  readonly pivot: Float64Array;
  /** R_j as unit quaternions [x, y, z, w], 4 per ball: at the current point and at the trial point (swapped on acceptance). */
  q: Float64Array;
  qTrial: Float64Array;
  /** q at the start point of start generation `generation` (the start cache, see iterative.ts). */
  readonly q0: Float64Array;
  generation = -1;
  /** Whether q has moved since θ's ball entries were last written from it. */
  dirty = false;

  constructor(problem: Problem) {
    const { skeleton, dofs, n } = problem;
    const { jointCount, dofStart, dofKind, dofPrincipal } = skeleton;
    const colOf = new Int32Array(skeleton.dofCount).fill(-1);
    for (let c = 0; c < n; c++) colOf[dofs[c]] = c;
    this.slot = new Int32Array(jointCount).fill(-1);
    const first: number[] = [],
      parent: number[] = [],
      pure: number[] = [],
      axisDof: number[] = [],
      axisCol: number[] = [],
      orderAxes: number[] = [];
    const orderDofs: Int32Array[] = [];
    for (let j = 0; j < jointCount; j++) {
      // The joint's rotation DOFs; they must be exactly its moving DOFs.
      const rot: number[] = [];
      let moving = 0;
      for (let k = dofStart[j]; k < dofStart[j + 1]; k++) {
        if (colOf[k] >= 0) moving++;
        if (dofKind[k] === 0) rot.push(k);
      }
      if (rot.length !== 3 || moving !== 3 || !rot.every((k) => colOf[k] >= 0)) continue;
      // Contiguous (R_j is applied at the first of them) and about three different principal axes.
      if (rot[2] - rot[0] !== 2) continue;
      const axes: number[] = rot.map((k) => dofPrincipal[k]);
      if (axes.some((a) => a < 0) || new Set(axes).size !== 3) continue;
      const b = first.length;
      this.slot[j] = b;
      first.push(rot[0]);
      parent.push(skeleton.parents[j]);
      pure.push(dofStart[j + 1] - dofStart[j] === 3 ? 1 : 0);
      orderAxes.push(...axes);
      orderDofs.push(Int32Array.from(rot));
      for (let a = 0; a < 3; a++) {
        const k = rot[axes.indexOf(a)];
        axisDof.push(k);
        axisCol.push(colOf[k]);
      }
    }
    this.count = first.length;
    this.firstDof = Int32Array.from(first);
    this.axisDof = Int32Array.from(axisDof);
    this.axisCol = Int32Array.from(axisCol);
    this.orderAxes = Int8Array.from(orderAxes);
    this.orderDofs = orderDofs;
    this.orders = orderDofs.map(
      (_, b) =>
        orderAxes
          .slice(3 * b, 3 * b + 3)
          .map((a) => 'XYZ'[a])
          .join('') as EulerOrder,
    );
    this.parent = Int32Array.from(parent);
    this.pure = Uint8Array.from(pure);
    this.pivot = new Float64Array(3 * this.count);
    this.colBall = new Uint8Array(n);
    for (const c of axisCol) this.colBall[c] = 1;
    // The three DOFs are contiguous in θ and all move, so their columns are contiguous too.
    this.colFirstBall = new Int32Array(n).fill(-1);
    for (let b = 0; b < this.count; b++) this.colFirstBall[colOf[first[b]]] = b;
    this.q = new Float64Array(4 * this.count);
    this.qTrial = new Float64Array(4 * this.count);
    this.q0 = new Float64Array(4 * this.count);
  }
}

const _q = new Float64Array(4);

/** q_b = q_A(a) q_B(b) q_C(c) from θ's Euler angles, for every ball joint (at each fresh start; allocates nothing). */
export function quatsFromTheta(lr: LocalRotations, theta: ArrayLike<number>, q: Float64Array): void {
  for (let b = 0; b < lr.count; b++) {
    const d = lr.orderDofs[b];
    quatFromEuler(_q, theta[d[0]], theta[d[1]], theta[d[2]], lr.orders[b]);
    q[4 * b] = _q[0];
    q[4 * b + 1] = _q[1];
    q[4 * b + 2] = _q[2];
    q[4 * b + 3] = _q[3];
  }
}

/**
 * Below this cos b (the middle Euler angle's cosine) writeEuler hands a joint to
 * eulerAxesIntoTheta, which stays exact at gimbal lock; above it the direct formulas
 * lose at most ~1e-16 / cos b ≤ 1e-13 in a and c, and cost half as much.
 */
const DIRECT_COS_B = 1e-3;
const _R = new Float64Array(9);

/**
 * Writes every ball joint's Euler angles into θ from q. For order "ABC" with axes
 * (i, j, k), s = +1 for a cyclic order and −1 otherwise, and R = R(q) (R_rc its entries):
 *   b = atan2(s R_ik, √(R_ii² + R_ij²)),   a = atan2(−s R_jk, R_kk),   c = atan2(−s R_ij, R_ii),
 * and of the two triples of one rotation, (a, b, c) and (a + π, π − b, c + π), each
 * angle moved by whole turns to the value θ already holds, the nearer triple is kept
 * (as eulerAxesIntoTheta does, which takes over near gimbal lock: cos b < DIRECT_COS_B).
 */
export function writeEuler(lr: LocalRotations, q: Float64Array, theta: Float64Array): void {
  const ax = lr.orderAxes;
  for (let bb = 0; bb < lr.count; bb++) {
    const i = ax[3 * bb],
      j = ax[3 * bb + 1],
      k = ax[3 * bb + 2];
    const dofs = lr.orderDofs[bb];
    const o = 4 * bb;
    const s = eulerSign(i, j);
    const R = _R;
    rowsFromQuat(R, q, o);
    const Rii = R[4 * i],
      Rij = R[3 * i + j];
    const cosB = Math.sqrt(Rii * Rii + Rij * Rij);
    if (!(cosB >= DIRECT_COS_B)) {
      eulerAxesIntoTheta(q, o, i, j, k, theta, dofs);
      continue;
    }
    const b = Math.atan2(s * R[3 * i + k], cosB);
    const a = Math.atan2(-s * R[3 * j + k], R[4 * k]);
    const c = Math.atan2(-s * Rij, Rii);
    writeNearestEuler(theta, dofs, a, b, c);
  }
}

/**
 * The trial rotation of ball b: qTrial_b = exp(ω/2) ⊗ q_b, ω = (wx, wy, wz) its step
 * in the parent frame. Returns 4‖q⃗_trial‖² = (2 sin(φ_t/2))² (φ_t the trial rotation's
 * angle), the ball's share of ‖θ_trial‖² in the small-step test, measured as a chord.
 */
export function stepRotation(lr: LocalRotations, b: number, wx: number, wy: number, wz: number): number {
  const { q, qTrial } = lr;
  // φ = ‖ω‖; exp(ω/2) = (sin(φ/2)/φ · ω, cos(φ/2)), with sin(φ/2)/φ → ½ as φ → 0 (error φ²/48)
  const phi = Math.sqrt(wx * wx + wy * wy + wz * wz);
  const h = 0.5 * phi;
  const k = phi > 1e-8 ? Math.sin(h) / phi : 0.5;
  const c = phi > 1e-8 ? Math.cos(h) : 1;
  const ex = wx * k,
    ey = wy * k,
    ez = wz * k;
  const o = 4 * b;
  const bx = q[o],
    by = q[o + 1],
    bz = q[o + 2],
    bw = q[o + 3];
  // exp(ω/2) ⊗ q_b: ω is in the parent frame, so it multiplies from the left. Not
  // renormalised (measured: a fifth of this step's time in a micro-benchmark): exp(ω/2) is unit to
  // rounding, so ‖q‖ moves by ~1e-16 a step, at most ~1e-14 over a solve (q is rebuilt
  // from θ₀ at every start), far below what FK or the Euler write-back would notice.
  const x = c * bx + ex * bw + (ey * bz - ez * by);
  const y = c * by + ey * bw + (ez * bx - ex * bz);
  const z = c * bz + ez * bw + (ex * by - ey * bx);
  const w = c * bw - (ex * bx + ey * by + ez * bz);
  qTrial[o] = x;
  qTrial[o + 1] = y;
  qTrial[o + 2] = z;
  qTrial[o + 3] = w;
  return 4 * (x * x + y * y + z * z);
}

/** The balls' share of ‖θ‖² at the current point, as stepRotations measures it for a trial. */
export function rotationsNorm2(lr: LocalRotations): number {
  const { q } = lr;
  let t2 = 0;
  for (let b = 0; b < lr.count; b++) {
    const o = 4 * b;
    t2 += 4 * (q[o] * q[o] + q[o + 1] * q[o + 1] + q[o + 2] * q[o + 2]);
  }
  return t2;
}

/** Makes the trial rotations current (the buffers swap: nothing is copied). */
export function acceptRotations(lr: LocalRotations): void {
  const t = lr.q;
  lr.q = lr.qTrial;
  lr.qTrial = t;
  lr.dirty = true;
}
