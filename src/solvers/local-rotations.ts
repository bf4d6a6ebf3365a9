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
import type { Evaluator } from './kinematics';
import type { GeometricJacobian } from './jacobian';
import { effectorPositions, residual } from './kinematics';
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
 * FK with the ball joints' rotations R_j taken from q (4 per ball) and every other DOF
 * from θ, recording for each other DOF its world axis and pivot in ev.dofA / ev.dofP as
 * evaluateFk does, and for each ball joint only its pivot (lr.pivot): its axes are the
 * parent frame's, Q_parent e_x, e_y, e_z, which localJacobianGram reads from ev.fk.Q. For joint i:
 *   q ← Q_parent,  p ← p_parent + Q_parent l_i,  then per DOF in order
 *   ball (at its first rotation DOF): q ← q R_j;  other rotation: q ← q R_axis(θ_k);
 *   translation: p ← p + (q axis) θ_k;   Q_i = q, p_i = p.
 * No pinned base (the 'local' option excludes it).
 */
export function evaluateLocalFk(lr: LocalRotations, ev: Evaluator, theta: ArrayLike<number>, qb: Float64Array): void {
  const { jointCount, parents, offsets, dofStart, dofKind, dofAxis } = ev.problem.skeleton;
  const { Q, p } = ev.fk;
  const { dofA, dofP } = ev;
  const { slot, firstDof, pivot, pure } = lr;
  for (let i = 0; i < jointCount; i++) {
    // evaluateFk's twin (q, p in locals, the helpers written out, for speed) with the balls' R_j from qb.
    const par = parents[i];
    let qx = 0,
      qy = 0,
      qz = 0,
      qw = 1,
      px: number,
      py: number,
      pz: number;
    const lx = offsets[3 * i],
      ly = offsets[3 * i + 1],
      lz = offsets[3 * i + 2];
    if (par >= 0) {
      qx = Q[4 * par];
      qy = Q[4 * par + 1];
      qz = Q[4 * par + 2];
      qw = Q[4 * par + 3];
      // p = p_parent + Q_parent l_i  (Q l = l + w u + q⃗ × u, u = 2 q⃗ × l)
      const ux = 2 * (qy * lz - qz * ly),
        uy = 2 * (qz * lx - qx * lz),
        uz = 2 * (qx * ly - qy * lx);
      px = p[3 * par] + lx + qw * ux + (qy * uz - qz * uy);
      py = p[3 * par + 1] + ly + qw * uy + (qz * ux - qx * uz);
      pz = p[3 * par + 2] + lz + qw * uz + (qx * uy - qy * ux);
    } else {
      px = lx;
      py = ly;
      pz = lz;
    }
    const b = slot[i];
    if (b >= 0 && pure[b] === 1) {
      // A joint that is just a ball (the common case): pivot p_j, then q ← q R_j.
      pivot[3 * b] = px;
      pivot[3 * b + 1] = py;
      pivot[3 * b + 2] = pz;
      const o = 4 * b;
      const bx = qb[o],
        by = qb[o + 1],
        bz = qb[o + 2],
        bw = qb[o + 3];
      Q[4 * i] = qw * bx + qx * bw + qy * bz - qz * by;
      Q[4 * i + 1] = qw * by + qy * bw + qz * bx - qx * bz;
      Q[4 * i + 2] = qw * bz + qz * bw + qx * by - qy * bx;
      Q[4 * i + 3] = qw * bw - qx * bx - qy * by - qz * bz;
      p[3 * i] = px;
      p[3 * i + 1] = py;
      p[3 * i + 2] = pz;
      continue;
    }
    for (let k = dofStart[i], end = dofStart[i + 1]; k < end; k++) {
      if (b >= 0 && dofKind[k] === 0) {
        if (k !== firstDof[b]) continue; // the ball's other two angles: R_j is applied once
        // The pivot; the axes Q_parent e_x, e_y, e_z are read from Q_parent by localJacobianGram
        // (only at accepted points, not at every trial).
        pivot[3 * b] = px;
        pivot[3 * b + 1] = py;
        pivot[3 * b + 2] = pz;
        // q ← q R_j
        const o = 4 * b;
        const bx = qb[o],
          by = qb[o + 1],
          bz = qb[o + 2],
          bw = qb[o + 3];
        const nx = qw * bx + qx * bw + qy * bz - qz * by;
        const ny = qw * by + qy * bw + qz * bx - qx * bz;
        const nz = qw * bz + qz * bw + qx * by - qy * bx;
        const nw = qw * bw - qx * bx - qy * by - qz * bz;
        qx = nx;
        qy = ny;
        qz = nz;
        qw = nw;
        continue;
      }
      dofP[3 * k] = px;
      dofP[3 * k + 1] = py;
      dofP[3 * k + 2] = pz;
      const vx = dofAxis[3 * k],
        vy = dofAxis[3 * k + 1],
        vz = dofAxis[3 * k + 2];
      // a_k = q axis_k = v + w u + q⃗ × u, u = 2 q⃗ × v
      const ux = 2 * (qy * vz - qz * vy),
        uy = 2 * (qz * vx - qx * vz),
        uz = 2 * (qx * vy - qy * vx);
      const ax = vx + qw * ux + (qy * uz - qz * uy),
        ay = vy + qw * uy + (qz * ux - qx * uz),
        az = vz + qw * uz + (qx * uy - qy * ux);
      dofA[3 * k] = ax;
      dofA[3 * k + 1] = ay;
      dofA[3 * k + 2] = az;
      const th = theta[k];
      if (dofKind[k] === 0) {
        // q ← q (sin(θ/2) axis, cos(θ/2))
        const h = 0.5 * th,
          sn = Math.sin(h),
          cs = Math.cos(h);
        const bx = vx * sn,
          by = vy * sn,
          bz = vz * sn;
        const nx = qx * cs + qw * bx + qy * bz - qz * by;
        const ny = qy * cs + qw * by + qz * bx - qx * bz;
        const nz = qz * cs + qw * bz + qx * by - qy * bx;
        const nw = qw * cs - qx * bx - qy * by - qz * bz;
        qx = nx;
        qy = ny;
        qz = nz;
        qw = nw;
      } else {
        // p ← p + (q axis) θ
        px += ax * th;
        py += ay * th;
        pz += az * th;
      }
    }
    Q[4 * i] = qx;
    Q[4 * i + 1] = qy;
    Q[4 * i + 2] = qz;
    Q[4 * i + 3] = qw;
    p[3 * i] = px;
    p[3 * i + 1] = py;
    p[3 * i + 2] = pz;
  }
}

/** f(θ, q) and r into f and r (evaluateLocalFk, then the effectors and the residual); returns the error ‖r‖. */
export function evaluateLocal(
  lr: LocalRotations,
  ev: Evaluator,
  theta: ArrayLike<number>,
  qb: Float64Array,
  f: Float64Array,
  r: Float64Array,
): number {
  evaluateLocalFk(lr, ev, theta, qb);
  effectorPositions(ev, f);
  return residual(ev.problem, f, r);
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

/**
 * localJacobianGram: J at the last evaluateLocalFk, with g = Jᵀr and G = JJᵀ in the same
 * pass (as geometricJacobianGram, one effector, weight w, no pinned base):
 *   ball joint j, axis a:  J_c = w (Q_parent e_a) × (x − p_j);
 *   other rotation:        J_c = w a_k × (x − p_k);   translation: J_c = w a_k.
 * A ball's three columns are contiguous; R(Q_parent) is formed once for them. Returns ‖g‖∞.
 * Since a_x, a_y, a_z are orthonormal a ball adds |d|²I − ddᵀ to G (d = w (x − p_j)): six
 * products instead of eighteen, and the same as the sum over its columns up to rounding.
 */
export function localJacobianGram(
  lr: LocalRotations,
  jac: GeometricJacobian,
  ev: Evaluator,
  f: ArrayLike<number>,
  r: ArrayLike<number>,
  J: Float64Array,
  g: Float64Array,
  G: Float64Array,
): number {
  const { n } = jac.problem;
  const { colOffset, colWeight, colRotation } = jac;
  const { colFirstBall, parent, pivot, axisCol } = lr;
  const { dofA, dofP } = ev;
  const Q = ev.fk.Q;
  const fx = f[0],
    fy = f[1],
    fz = f[2];
  const r0 = r[0],
    r1 = r[1],
    r2 = r[2];
  let G00 = 0,
    G01 = 0,
    G02 = 0,
    G11 = 0,
    G12 = 0,
    G22 = 0,
    gMax = 0;
  for (let c = 0; c < n; c++) {
    const b = colFirstBall[c];
    if (b >= 0) {
      const par = parent[b];
      let qx = 0,
        qy = 0,
        qz = 0,
        qw = 1;
      if (par >= 0) {
        qx = Q[4 * par];
        qy = Q[4 * par + 1];
        qz = Q[4 * par + 2];
        qw = Q[4 * par + 3];
      }
      // x − p_j, scaled by the weight w (the ball's three columns share it)
      const w = colWeight[c];
      const dx = w * (fx - pivot[3 * b]),
        dy = w * (fy - pivot[3 * b + 1]),
        dz = w * (fz - pivot[3 * b + 2]);
      // a = Q_parent e_x, e_y, e_z: the columns of R(Q_parent)
      const xx = 1 - 2 * (qy * qy + qz * qz),
        xy = 2 * (qx * qy + qw * qz),
        xz = 2 * (qx * qz - qw * qy);
      const yx = 2 * (qx * qy - qw * qz),
        yy = 1 - 2 * (qx * qx + qz * qz),
        yz = 2 * (qy * qz + qw * qx);
      const zx = 2 * (qx * qz + qw * qy),
        zy = 2 * (qy * qz - qw * qx),
        zz = 1 - 2 * (qx * qx + qy * qy);
      // ∂x/∂ω_a = a × (x − p_j), unrolled over the three axes (no branch on the Euler order:
      // each column goes to the DOF about its axis, axisCol)
      const X0 = xy * dz - xz * dy,
        X1 = xz * dx - xx * dz,
        X2 = xx * dy - xy * dx;
      const Y0 = yy * dz - yz * dy,
        Y1 = yz * dx - yx * dz,
        Y2 = yx * dy - yy * dx;
      const Z0 = zy * dz - zz * dy,
        Z1 = zz * dx - zx * dz,
        Z2 = zx * dy - zy * dx;
      const cx = axisCol[3 * b],
        cy = axisCol[3 * b + 1],
        cz = axisCol[3 * b + 2];
      J[cx] = X0;
      J[cx + n] = X1;
      J[cx + 2 * n] = X2;
      J[cy] = Y0;
      J[cy + n] = Y1;
      J[cy + 2 * n] = Y2;
      J[cz] = Z0;
      J[cz + n] = Z1;
      J[cz + 2 * n] = Z2;
      // g_c = J_cᵀ r
      const gx = X0 * r0 + X1 * r1 + X2 * r2,
        gy = Y0 * r0 + Y1 * r1 + Y2 * r2,
        gz = Z0 * r0 + Z1 * r1 + Z2 * r2;
      g[cx] = gx;
      g[cy] = gy;
      g[cz] = gz;
      const ga = Math.max(Math.abs(gx), Math.abs(gy), Math.abs(gz));
      if (ga > gMax) gMax = ga;
      // J Jᵀ gains Σ_a (a × d)(a × d)ᵀ = |d|² I − d dᵀ over the orthonormal a_x, a_y, a_z
      const xx2 = dx * dx,
        yy2 = dy * dy,
        zz2 = dz * dz;
      G00 += yy2 + zz2;
      G11 += xx2 + zz2;
      G22 += xx2 + yy2;
      G01 -= dx * dy;
      G02 -= dx * dz;
      G12 -= dy * dz;
      c += 2; // past the ball's three columns
      continue;
    }
    // geometricJacobianGram's column, written out: its sums (g, G, ‖g‖∞) stay in this loop's locals.
    const o = colOffset[c],
      w = colWeight[c];
    const ax = dofA[o],
      ay = dofA[o + 1],
      az = dofA[o + 2];
    let j0: number, j1: number, j2: number;
    if (colRotation[c] === 1) {
      // ∂x/∂θ = a × (x − p)
      const dx = fx - dofP[o],
        dy = fy - dofP[o + 1],
        dz = fz - dofP[o + 2];
      j0 = w * (ay * dz - az * dy);
      j1 = w * (az * dx - ax * dz);
      j2 = w * (ax * dy - ay * dx);
    } else {
      // ∂x/∂θ = a
      j0 = w * ax;
      j1 = w * ay;
      j2 = w * az;
    }
    J[c] = j0;
    J[c + n] = j1;
    J[c + 2 * n] = j2;
    // g_c = J_cᵀ r
    const gc = j0 * r0 + j1 * r1 + j2 * r2;
    g[c] = gc;
    const ga = Math.abs(gc);
    if (ga > gMax) gMax = ga;
    // J Jᵀ = Σ_c J_c J_cᵀ
    G00 += j0 * j0;
    G01 += j0 * j1;
    G02 += j0 * j2;
    G11 += j1 * j1;
    G12 += j1 * j2;
    G22 += j2 * j2;
  }
  G[0] = G00;
  G[1] = G01;
  G[2] = G02;
  G[3] = G01;
  G[4] = G11;
  G[5] = G12;
  G[6] = G02;
  G[7] = G12;
  G[8] = G22;
  return gMax;
}
