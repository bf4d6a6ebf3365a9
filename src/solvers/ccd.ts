/**
 * Cyclic coordinate descent, as the lecture teaches it: visit the joints one at a
 * time, and turn each so that the effector vector e = x − p_i points at the target
 * vector t = x̃ − p_i (x̃ the target):
 *   axis a = (e × t) / |e × t|,  angle φ = atan2(|e × t|, e · t).
 * A ball joint (three Euler rotations) takes that rotation whole: its new local
 * rotation R' = Q_parentᵀ R_a(φ) Q_i is written back as Euler angles in its order,
 * and each angle is clamped to its limits ("projected onto the joint's DOFs"). A
 * hinge, or any other set of rotation DOFs, turns about each DOF's own world axis a
 * by the angle that best aligns the vectors' parts perpendicular to a,
 *   φ = atan2(a · (e⊥ × t⊥), e⊥ · t⊥),
 * clamped to the DOF's limits (`ball: 'per-dof'` treats ball joints this way too).
 * Each step never raises the error: when clamping a ball's Euler angles would, the
 * step is undone and done per DOF instead, where clamping can only stop short.
 *
 * Several effectors: a joint moving more than one of them turns per DOF by the angle
 * that minimises Σ w² |R e_k − t_k|², φ = atan2(Σ w² a·(e⊥×t⊥), Σ w² e⊥·t⊥).
 *
 * Orders: 'leaf-to-root' (the lecture's) or 'root-to-leaf'. One event per joint (per
 * DOF for per-DOF steps) with the effector and target vectors, axis, angle and the
 * error before and after.
 *
 * Cost: O(N) per sweep, not the O(N²) of a scene-graph CCD that updates every
 * descendant after each joint (three.js's CCDIKSolver). Turning joint i by Δ moves the
 * effector to x' = p_i + Δ (x − p_i) and nothing above i, so leaf-to-root only needs
 * the path's FK once per sweep; root-to-leaf redoes each joint's Q and p from its
 * parent as it reaches it. The effector is recomputed exactly after every sweep.
 *
 * A base that is not an ancestor (a planted foot): the path runs up from the base to
 * the common ancestor and down to the effector. Turning joint i on the way up by Δ
 * keeps the base, and so i's own subtree, where it is and turns the rest of the body,
 * the effector with it, about p_i by Δ⁻¹ (the re-rooted tree of reroot.ts). So such a
 * joint takes Δ = R_a(φ)⁻¹ for the effector to turn by R_a(φ): the same e, t, axis
 * and angle, the opposite turn of the joint. After a sweep the root follows: FK, the
 * pin correction and the root's free DOFs written back (reroot.ts), so θ alone
 * reproduces the pose with the base where it started.
 *
 * CCD turns rotations only (translation DOFs of the problem stay).
 */
import type { CommonOptions, EventSink, Solver, SolverState } from './solver';
import { assertTargets, ProblemError, type Problem, type Vec3Tuple } from './problem';
import { snapshot } from './run';
import { pathJoints, type ChainLinks, type Reachability } from './reachability';
import { clampDofs, dofWorldAxis, eulerAxesIntoTheta, jointLocal, orderAxes, type RotationKind } from './joint-dofs';
import { createFkState, forwardKinematics, type FkState } from '../kinematics/fk';
import { applyPin, createPin, followRoot, resetPin, type Pin } from './reroot';
import { pathLinks, shortOutcome, STALL_REASON, StallWatch } from './outcome';
import { checkMaxIterations } from './work-bounds';
import type { EulerOrder } from '../kinematics/rotation';

export type CcdOrder = 'leaf-to-root' | 'root-to-leaf';

export interface CcdOptions extends CommonOptions {
  /** Sweep order (default 'leaf-to-root'). */
  readonly order?: CcdOrder;
  /** Ball joints: the lecture's whole rotation (default) or one Euler DOF at a time. */
  readonly ball?: 'axis-angle' | 'per-dof';
  /** Stalled when a sweep lowers the error by less than this fraction of it (default 1e-12). */
  readonly minImprovement?: number;
}

export interface CcdState extends SolverState {
  readonly fk: FkState;
  readonly options: Required<CcdOptions>;
  /** Joints on the paths from the base to the effectors, in skeleton (topological) order. */
  readonly path: Int32Array;
  /** 1 for a path joint that is a pivot (has moving rotation DOFs). */
  readonly pivot: Uint8Array;
  /** Per joint: how it turns ('ball' whole, or per DOF) and its moving rotation DOFs. */
  readonly kind: (RotationKind | null)[];
  readonly order: (EulerOrder | '')[];
  /** A ball joint's Euler axes (0 = x, 1 = y, 2 = z), three per joint. */
  readonly axes: Int8Array;
  readonly rotDofs: (Int32Array | null)[];
  /** affects[j · m + k] = 1 when joint j moves effector k. */
  readonly affects: Uint8Array;
  /** Per joint: +1 when turning it turns the effectors it moves with it, −1 when the other way (on the way up from a pinned base). */
  readonly sense: Int8Array;
  /** Per path entry: 1 for a joint below the common ancestor on an effector's side (a pinned base's path), else 0. */
  readonly down: Uint8Array;
  /** The pinned base's world transform and the root that follows it (null when the base is an ancestor). */
  readonly pin: Pin | null;
  /** The stall test shared by the solvers (outcome.ts). */
  readonly stall: StallWatch;
  /** Why the solve ended, when the stall test ended it ('' otherwise). */
  reason: string;
  /** Per effector: classification of its target, made when a solve ends short of it (null before). */
  reach: Reachability[] | null;
  /** After an unreachable solve: the reachable point nearest each target (null otherwise). */
  nearest: Vec3Tuple[] | null;
  /** θ₀ of the last init/reset and the FK it gave, so that reset() from the same θ₀ only copies. */
  readonly theta0: Float64Array;
  readonly fk0: FkState;
  /** θ₀ clamped into the limits: the start point, where the reach test measures the paths. */
  readonly start: Float64Array;
  /** The chains' links for reachability at θ₀ (CCD never changes a link's length), made when first needed. */
  links: ChainLinks[] | null;
}

const EPS = 1e-14;
// Workspace shared by the steps (one solve runs at a time; nothing here is re-entrant).
const _e = new Float64Array(3), _t = new Float64Array(3), _a = new Float64Array(3);
const _q = new Float64Array(4), _d = new Float64Array(4), _old = new Float64Array(4);
const _save = new Float64Array(3);
const IDENTITY = new Float64Array([0, 0, 0, 1]);

/**
 * Q_j = Q_parent R_j and p_j = p_parent + Q_parent t_j for one joint (world frame for a
 * root), from the stored local R_j and t_j: they are kept current from θ (by FK at init
 * and reset, and by refreshRotation whenever a step changes a joint's θ), so no
 * trigonometry is redone here.
 */
function fkJoint(s: CcdState, j: number): void {
  const { R, t, Q, p } = s.fk;
  const par = s.problem.skeleton.parents[j];
  const bx = R[4 * j], by = R[4 * j + 1], bz = R[4 * j + 2], bw = R[4 * j + 3];
  const vx = t[3 * j], vy = t[3 * j + 1], vz = t[3 * j + 2];
  if (par < 0) {
    Q[4 * j] = bx; Q[4 * j + 1] = by; Q[4 * j + 2] = bz; Q[4 * j + 3] = bw;
    p[3 * j] = vx; p[3 * j + 1] = vy; p[3 * j + 2] = vz;
    return;
  }
  const ax = Q[4 * par], ay = Q[4 * par + 1], az = Q[4 * par + 2], aw = Q[4 * par + 3];
  Q[4 * j] = ax * bw + aw * bx + ay * bz - az * by;
  Q[4 * j + 1] = ay * bw + aw * by + az * bx - ax * bz;
  Q[4 * j + 2] = az * bw + aw * bz + ax * by - ay * bx;
  Q[4 * j + 3] = aw * bw - ax * bx - ay * by - az * bz;
  const ux = 2 * (ay * vz - az * vy), uy = 2 * (az * vx - ax * vz), uz = 2 * (ax * vy - ay * vx);
  p[3 * j] = p[3 * par] + vx + aw * ux + (ay * uz - az * uy);
  p[3 * j + 1] = p[3 * par + 1] + vy + aw * uy + (az * ux - ax * uz);
  p[3 * j + 2] = p[3 * par + 2] + vz + aw * uz + (ax * uy - ay * ux);
}

/** Joint j's local R (and t) from θ after its θ changed, then its Q. */
function refreshRotation(s: CcdState, j: number): void {
  jointLocal(s.problem.skeleton, s.theta, j, s.fk.R, 4 * j, s.fk.t, 3 * j);
  composeRotation(s, j);
}

/** Q_j = Q_parent R_j from the stored R_j (p_j does not move: translations precede rotations). */
function composeRotation(s: CcdState, j: number): void {
  const { R, Q } = s.fk;
  const par = s.problem.skeleton.parents[j];
  const A = par < 0 ? IDENTITY : Q, o = par < 0 ? 0 : 4 * par;
  const ax = A[o], ay = A[o + 1], az = A[o + 2], aw = A[o + 3];
  const bx = R[4 * j], by = R[4 * j + 1], bz = R[4 * j + 2], bw = R[4 * j + 3];
  Q[4 * j] = ax * bw + aw * bx + ay * bz - az * by;
  Q[4 * j + 1] = ay * bw + aw * by + az * bx - ax * bz;
  Q[4 * j + 2] = az * bw + aw * bz + ax * by - ay * bx;
  Q[4 * j + 3] = aw * bw - ax * bx - ay * by - az * bz;
}

/** f_k = p_k + Q_k x₀ for every effector, from the current Q and p; then the error. */
function effectorsFromFk(s: CcdState): void {
  const { Q, p } = s.fk;
  const effs = s.problem.effectors;
  for (let k = 0; k < effs.length; k++) {
    const e = effs[k], j = e.joint;
    const qx = Q[4 * j], qy = Q[4 * j + 1], qz = Q[4 * j + 2], qw = Q[4 * j + 3];
    const vx = e.point[0], vy = e.point[1], vz = e.point[2];
    const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
    s.f[3 * k] = p[3 * j] + vx + qw * ux + (qy * uz - qz * uy);
    s.f[3 * k + 1] = p[3 * j + 1] + vy + qw * uy + (qz * ux - qx * uz);
    s.f[3 * k + 2] = p[3 * j + 2] + vz + qw * uz + (qx * uy - qy * ux);
  }
  s.error = errorOf(s);
}

/** ‖f(θ) − x̃‖ with each effector's rows weighted by w: √(Σ w² |x_k − x̃_k|²). */
function errorOf(s: CcdState): number {
  const effs = s.problem.effectors;
  let sum = 0;
  for (let k = 0; k < effs.length; k++) {
    const t = effs[k].target, w = effs[k].weight;
    const dx = s.f[3 * k] - t[0], dy = s.f[3 * k + 1] - t[1], dz = s.f[3 * k + 2] - t[2];
    sum += w * w * (dx * dx + dy * dy + dz * dz);
  }
  return Math.sqrt(sum);
}

/**
 * x_k ← p_j + Δ (x_k − p_j) for every effector joint j moves, Δ = _d (unit quaternion).
 */
function moveEffectors(s: CcdState, j: number): void {
  const { p } = s.fk;
  const m = s.problem.effectors.length;
  const px = p[3 * j], py = p[3 * j + 1], pz = p[3 * j + 2];
  const qx = _d[0], qy = _d[1], qz = _d[2], qw = _d[3];
  for (let k = 0; k < m; k++) {
    if (!s.affects[j * m + k]) continue;
    const vx = s.f[3 * k] - px, vy = s.f[3 * k + 1] - py, vz = s.f[3 * k + 2] - pz;
    const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
    s.f[3 * k] = px + vx + qw * ux + (qy * uz - qz * uy);
    s.f[3 * k + 1] = py + vy + qw * uy + (qz * ux - qx * uz);
    s.f[3 * k + 2] = pz + vz + qw * uz + (qx * uy - qy * ux);
  }
}

/** Δ = Q_j' Q_jᵀ: the world rotation a change of joint j's θ made (Q_j' in fk.Q, Q_j in _old). */
function deltaFromOld(s: CcdState, j: number): void {
  const { Q } = s.fk;
  const ax = Q[4 * j], ay = Q[4 * j + 1], az = Q[4 * j + 2], aw = Q[4 * j + 3];
  const bx = -_old[0], by = -_old[1], bz = -_old[2], bw = _old[3];
  _d[0] = ax * bw + aw * bx + ay * bz - az * by;
  _d[1] = ay * bw + aw * by + az * bx - ax * bz;
  _d[2] = az * bw + aw * bz + ax * by - ay * bx;
  _d[3] = aw * bw - ax * bx - ay * by - az * bz;
}

const v3 = (a: ArrayLike<number>, o = 0): Vec3Tuple => [a[o], a[o + 1], a[o + 2]];

/** The effector and target vectors of the first effector joint j moves, e = x − p_j, t = x̃ − p_j (for events). */
function vectors(s: CcdState, j: number): [Vec3Tuple, Vec3Tuple] {
  const m = s.problem.effectors.length;
  let k = 0;
  while (k < m - 1 && !s.affects[j * m + k]) k++;
  const { p } = s.fk;
  const target = s.problem.effectors[k].target;
  return [
    [s.f[3 * k] - p[3 * j], s.f[3 * k + 1] - p[3 * j + 1], s.f[3 * k + 2] - p[3 * j + 2]],
    [target[0] - p[3 * j], target[1] - p[3 * j + 1], target[2] - p[3 * j + 2]],
  ];
}

/**
 * After turning joint j on the way up from a pinned base: j's subtree (the base with it)
 * stays put, so Q_j keeps its old value (_old), and the effectors turn by the inverse of
 * the change FK gave j, Δ = Q_j' Q_jᵀ (in _d): _d ← Δ⁻¹.
 */
function keepSubtree(s: CcdState, j: number): void {
  const { Q } = s.fk;
  Q[4 * j] = _old[0]; Q[4 * j + 1] = _old[1]; Q[4 * j + 2] = _old[2]; Q[4 * j + 3] = _old[3];
  _d[0] = -_d[0]; _d[1] = -_d[1]; _d[2] = -_d[2];
}

/**
 * keepSubtree for one DOF's turn, whose effector rotation is already in _d: Q_j keeps its
 * old value and the parent, outside j's subtree, turns with the effectors,
 *   Q_parent ← Δ Q_parent,
 * so that the joint's next DOF finds its world axis where it now is.
 */
function keepSubtreePerDof(s: CcdState, j: number, par: number): void {
  const { Q } = s.fk;
  Q[4 * j] = _old[0]; Q[4 * j + 1] = _old[1]; Q[4 * j + 2] = _old[2]; Q[4 * j + 3] = _old[3];
  const ax = _d[0], ay = _d[1], az = _d[2], aw = _d[3];
  const o = 4 * par;
  const bx = Q[o], by = Q[o + 1], bz = Q[o + 2], bw = Q[o + 3];
  Q[o] = ax * bw + aw * bx + ay * bz - az * by;
  Q[o + 1] = ay * bw + aw * by + az * bx - ax * bz;
  Q[o + 2] = az * bw + aw * bz + ax * by - ay * bx;
  Q[o + 3] = aw * bw - ax * bx - ay * by - az * bz;
}

/**
 * The lecture's CCD step for a ball joint moving one effector: R' = Q_parentᵀ R_a(φ) Q_j
 * with a = e × t / |e × t|, φ = atan2(|e × t|, e · t). Returns false (θ unchanged) when
 * the limits would make the step raise the error, so that the caller goes per DOF.
 */
function ballStep(s: CcdState, j: number, k: number, last: boolean, sink?: EventSink): boolean {
  const up = s.sense[j] < 0;
  const { Q, R, p } = s.fk;
  const target = s.problem.effectors[k].target;
  const px = p[3 * j], py = p[3 * j + 1], pz = p[3 * j + 2];
  const ex = s.f[3 * k] - px, ey = s.f[3 * k + 1] - py, ez = s.f[3 * k + 2] - pz;
  const tx = target[0] - px, ty = target[1] - py, tz = target[2] - pz;
  // e × t = a |e||t| sin φ,  e · t = |e||t| cos φ
  let ax = ey * tz - ez * ty, ay = ez * tx - ex * tz, az = ex * ty - ey * tx;
  const sn = Math.sqrt(ax * ax + ay * ay + az * az), cs = ex * tx + ey * ty + ez * tz;
  const le = Math.sqrt(ex * ex + ey * ey + ez * ez), lt = Math.sqrt(tx * tx + ty * ty + tz * tz);
  // With a sink every step keeps s.error current; without, it is only exact at a sweep's start and end.
  const before = s.error;
  // Δ = (sin(φ/2) a, cos(φ/2)) is, without trigonometry, the normalised (e × t, |e||t| + e · t).
  let dx = ax, dy = ay, dz = az, dw = le * lt + cs;
  if (!(le > EPS && lt > EPS) || (sn === 0 && cs > 0)) {
    // No direction to turn toward (e or t is zero), or already aligned.
    if (sink) emit(s, sink, j, -1, 'axis-angle', [ex, ey, ez], [tx, ty, tz], [1, 0, 0], 0, 0, false, before, last);
    return true;
  }
  if (!(sn > EPS * le * lt) && cs < 0) {
    // e and t point opposite ways: any axis perpendicular to e turns it by π (Δ = (a, 0)).
    const m = Math.min(Math.abs(ex), Math.abs(ey), Math.abs(ez));
    if (m === Math.abs(ex)) { ax = 0; ay = -ez; az = ey; } else if (m === Math.abs(ey)) { ax = ez; ay = 0; az = -ex; } else { ax = -ey; ay = ex; az = 0; }
    dx = ax; dy = ay; dz = az; dw = 0;
  }
  const ld = Math.sqrt(dx * dx + dy * dy + dz * dz + dw * dw);
  dx /= ld; dy /= ld; dz /= ld; dw /= ld;
  const dofs = s.rotDofs[j]!;
  for (let d = 0; d < 3; d++) _save[d] = s.theta[dofs[d]];
  _old[0] = Q[4 * j]; _old[1] = Q[4 * j + 1]; _old[2] = Q[4 * j + 2]; _old[3] = Q[4 * j + 3];
  // _q = R' = Q_parentᵀ Δ Q_j, with Δ⁻¹ = (−x, −y, −z, w) on the way up from a pinned base.
  const bx = _old[0], by = _old[1], bz = _old[2], bw = _old[3];
  const jx = up ? -dx : dx, jy = up ? -dy : dy, jz = up ? -dz : dz;
  const rx = jx * bw + dw * bx + jy * bz - jz * by;
  const ry = jy * bw + dw * by + jz * bx - jx * bz;
  const rz = jz * bw + dw * bz + jx * by - jy * bx;
  const rw = dw * bw - jx * bx - jy * by - jz * bz;
  const par = s.problem.skeleton.parents[j];
  if (par >= 0) {
    const cx = -Q[4 * par], cy = -Q[4 * par + 1], cz = -Q[4 * par + 2], cw = Q[4 * par + 3];
    _q[0] = cx * rw + cw * rx + cy * rz - cz * ry;
    _q[1] = cy * rw + cw * ry + cz * rx - cx * rz;
    _q[2] = cz * rw + cw * rz + cx * ry - cy * rx;
    _q[3] = cw * rw - cx * rx - cy * ry - cz * rz;
  } else { _q[0] = rx; _q[1] = ry; _q[2] = rz; _q[3] = rw; }
  const o = 3 * j;
  eulerAxesIntoTheta(_q, 0, s.axes[o], s.axes[o + 1], s.axes[o + 2], s.theta, dofs);
  const clamped = s.problem.limits && clampDofs(s.problem.skeleton, s.theta, dofs);
  // The error before this step, needed to undo a clamped step that would raise it.
  const errorBefore = sink ? before : clamped ? errorOf(s) : 0;
  if (clamped) refreshRotation(s, j);
  else {
    // The Euler angles rebuild R' to rounding, so R' itself is the local rotation:
    // no need to redo R from θ with six more sines and cosines.
    const lq = Math.sqrt(_q[0] * _q[0] + _q[1] * _q[1] + _q[2] * _q[2] + _q[3] * _q[3]);
    R[4 * j] = _q[0] / lq; R[4 * j + 1] = _q[1] / lq; R[4 * j + 2] = _q[2] / lq; R[4 * j + 3] = _q[3] / lq;
    composeRotation(s, j);
  }
  deltaFromOld(s, j);
  if (up) keepSubtree(s, j);
  // Keep the effector for a possible undo (this joint moves only effector k).
  const fx = s.f[3 * k], fy = s.f[3 * k + 1], fz = s.f[3 * k + 2];
  moveEffectors(s, j);
  // Only a clamped step, or one being recorded, needs the error now.
  const after = clamped || sink ? errorOf(s) : 0;
  if (clamped && after > errorBefore) {
    for (let d = 0; d < 3; d++) s.theta[dofs[d]] = _save[d];
    Q[4 * j] = _old[0]; Q[4 * j + 1] = _old[1]; Q[4 * j + 2] = _old[2]; Q[4 * j + 3] = _old[3];
    jointLocal(s.problem.skeleton, s.theta, j, s.fk.R, 4 * j, s.fk.t, 3 * j);
    s.f[3 * k] = fx; s.f[3 * k + 1] = fy; s.f[3 * k + 2] = fz;
    return false;
  }
  if (clamped || sink) s.error = after;
  if (sink) {
    // The angle asked for, φ = atan2(|e × t|, e · t), and the angle of Δ = Q_j' Q_jᵀ actually turned.
    const phi = Math.atan2(sn, cs);
    const turned = 2 * Math.atan2(Math.sqrt(_d[0] * _d[0] + _d[1] * _d[1] + _d[2] * _d[2]), Math.abs(_d[3]));
    const l = Math.sqrt(ax * ax + ay * ay + az * az);
    emit(s, sink, j, -1, 'axis-angle', [ex, ey, ez], [tx, ty, tz], [ax / l, ay / l, az / l], turned, phi, clamped, before, last);
  }
  return true;
}

/**
 * One DOF's CCD step: φ = atan2(Σ w² a·(e⊥ × t⊥), Σ w² e⊥·t⊥) about its world axis a,
 * over the effectors joint j moves; θ_k ← clamp(θ_k + φ).
 */
function dofStep(s: CcdState, j: number, k: number, last: boolean, sink?: EventSink): void {
  const { skeleton, effectors } = s.problem;
  const { Q, p } = s.fk;
  const par = skeleton.parents[j];
  dofWorldAxis(skeleton, s.theta, k, par < 0 ? IDENTITY : Q, par < 0 ? 0 : 4 * par, _a, 0);
  const ax = _a[0], ay = _a[1], az = _a[2];
  const px = p[3 * j], py = p[3 * j + 1], pz = p[3 * j + 2];
  const m = effectors.length;
  let S = 0, C = 0;
  for (let q = 0; q < m; q++) {
    if (!s.affects[j * m + q]) continue;
    const target = effectors[q].target, w2 = effectors[q].weight * effectors[q].weight;
    let ex = s.f[3 * q] - px, ey = s.f[3 * q + 1] - py, ez = s.f[3 * q + 2] - pz;
    let tx = target[0] - px, ty = target[1] - py, tz = target[2] - pz;
    // e⊥ = e − (e·a) a,  t⊥ = t − (t·a) a
    const ea = ex * ax + ey * ay + ez * az, ta = tx * ax + ty * ay + tz * az;
    ex -= ea * ax; ey -= ea * ay; ez -= ea * az;
    tx -= ta * ax; ty -= ta * ay; tz -= ta * az;
    C += w2 * (ex * tx + ey * ty + ez * tz);
    S += w2 * (ax * (ey * tz - ez * ty) + ay * (ez * tx - ex * tz) + az * (ex * ty - ey * tx));
  }
  const phi = S === 0 && C === 0 ? 0 : Math.atan2(S, C);
  const before = s.error;
  let ev: [Vec3Tuple, Vec3Tuple] | null = null;
  if (sink) ev = vectors(s, j);
  const old = s.theta[k];
  const sense = s.sense[j];
  // On the way up from a pinned base the joint turns by −φ for the effector to turn by φ.
  let v = old + sense * phi;
  let clamped = false;
  if (s.problem.limits && (v < skeleton.dofMin[k] || v > skeleton.dofMax[k])) {
    v = v < skeleton.dofMin[k] ? skeleton.dofMin[k] : skeleton.dofMax[k];
    clamped = true;
  }
  // The angle the effectors turn by about a.
  const turned = sense * (v - old);
  if (turned !== 0) {
    s.theta[k] = v;
    // Δ = (sin(φ/2) a, cos(φ/2)) for the angle actually turned; Q_j ← Δ Q_j.
    const h = Math.sin(0.5 * turned);
    _d[0] = ax * h; _d[1] = ay * h; _d[2] = az * h; _d[3] = Math.cos(0.5 * turned);
    if (sense < 0) { _old[0] = Q[4 * j]; _old[1] = Q[4 * j + 1]; _old[2] = Q[4 * j + 2]; _old[3] = Q[4 * j + 3]; }
    refreshRotation(s, j);
    if (sense < 0) keepSubtreePerDof(s, j, par);
    moveEffectors(s, j);
    if (sink) s.error = errorOf(s);
  }
  if (sink) emit(s, sink, j, k, 'per-dof', ev![0], ev![1], [ax, ay, az], turned, phi, clamped, before, last);
}

function emit(
  s: CcdState, sink: EventSink, j: number, k: number, mode: 'axis-angle' | 'per-dof',
  e: Vec3Tuple, t: Vec3Tuple, axis: Vec3Tuple, angle: number, requested: number, clamped: boolean, errorBefore: number, last: boolean,
): void {
  const { skeleton } = s.problem;
  // A turn on the way up from a pinned base moved the root: let it follow, so the event's θ shows the pose.
  if (s.pin && s.sense[j] < 0) repin(s, s.pin);
  sink(snapshot(s, 'ccd-joint', {
    endsIteration: last, joint: skeleton.joints[j].name, dof: k >= 0 ? skeleton.dofs[k].name : null, mode,
    pivot: v3(s.fk.p, 3 * j), effectorVector: e, targetVector: t, axis, angle, requested, clamped,
    errorBefore, errorAfter: s.error,
  }));
}

/** Turns joint j: whole for a ball moving one effector (unless per-DOF is asked), else DOF by DOF. */
function turn(s: CcdState, j: number, lastJoint: boolean, sink?: EventSink): void {
  const dofs = s.rotDofs[j]!;
  const m = s.problem.effectors.length;
  if (s.kind[j] === 'ball' && s.options.ball === 'axis-angle') {
    let count = 0, k = 0;
    for (let q = 0; q < m; q++) if (s.affects[j * m + q]) { count++; k = q; }
    if (count === 1 && ballStep(s, j, k, lastJoint, sink)) return;
  }
  for (let d = 0; d < dofs.length; d++) dofStep(s, j, dofs[d], lastJoint && d === dofs.length - 1, sink);
}

function sweep(s: CcdState, sink?: EventSink): void {
  if (s.pin) { sweepPinned(s, s.pin, sink); return; }
  const { path, pivot } = s;
  let lastPivot = -1;
  if (s.options.order === 'root-to-leaf') {
    for (let i = path.length - 1; i >= 0; i--) if (pivot[i]) { lastPivot = i; break; }
    // Each joint's Q and p are redone from its (already turned) parent when reached.
    for (let i = 0; i < path.length; i++) {
      const j = path[i];
      fkJoint(s, j);
      if (pivot[i]) turn(s, j, i === lastPivot, sink);
    }
  } else {
    for (let i = 0; i < path.length; i++) if (pivot[i]) { lastPivot = i; break; }
    // Turning a joint moves only its descendants, which this order has already visited.
    for (let i = path.length - 1; i >= 0; i--) if (pivot[i]) turn(s, path[i], i === lastPivot, sink);
    for (let i = 0; i < path.length; i++) fkJoint(s, path[i]);
  }
  effectorsFromFk(s);
}

/**
 * A sweep along a pinned base's path (in path order, base first). Leaf-to-root: the
 * effector side first, each turn moving only what the order has visited; then the way
 * up, each turn moving the effectors about p_i and leaving the joints still to visit
 * (i's subtree) where they are. Root-to-leaf: the way up first, the root following
 * after each turn (repin), then the effector side, each joint redone from its parent.
 */
function sweepPinned(s: CcdState, pin: Pin, sink?: EventSink): void {
  const { path, pivot, down } = s;
  let lastPivot = -1;
  if (s.options.order === 'root-to-leaf') {
    for (let i = path.length - 1; i >= 0; i--) if (pivot[i]) { lastPivot = i; break; }
    for (let i = 0; i < path.length; i++) {
      const j = path[i];
      if (down[i]) fkJoint(s, j);
      if (!pivot[i]) continue;
      turn(s, j, i === lastPivot, sink);
      if (!down[i]) { repin(s, pin); effectorsFromFk(s); }
    }
  } else {
    for (let i = 0; i < path.length; i++) if (pivot[i]) { lastPivot = i; break; }
    for (let i = path.length - 1; i >= 0; i--) if (pivot[i]) turn(s, path[i], i === lastPivot, sink);
  }
  repin(s, pin);
  effectorsFromFk(s);
}

/**
 * The pose from θ with the base back on its pin and the root following (reroot.ts):
 * FK, the correction C = T_pin · T_base⁻¹ on the whole tree, the root's free DOFs
 * written into θ, and the root's local R and t redone from them.
 */
function repin(s: CcdState, pin: Pin): void {
  const { skeleton } = s.problem;
  forwardKinematics(skeleton, s.theta, s.fk);
  applyPin(pin, s.fk);
  followRoot(pin, s.problem, s.fk, s.theta);
  const r = pin.root;
  jointLocal(skeleton, s.theta, r, s.fk.R, 4 * r, s.fk.t, 3 * r);
}

function finalStatus(s: CcdState, status: 'max-iterations' | 'stalled'): void {
  // Only now is the workspace worth computing: a solve that got there never needs it.
  // The links are kept for later solves from the same θ₀ (reset), only the targets change.
  s.links ??= pathLinks(s.problem, s.start);
  const out = shortOutcome(s.problem, s.links);
  s.reach = out.reach;
  if (out.unreachable) {
    s.status = 'unreachable';
    s.nearest = out.nearest;
  } else s.status = status;
}

interface CcdLayout {
  readonly path: Int32Array;
  readonly pivot: Uint8Array;
  readonly kind: (RotationKind | null)[];
  readonly order: (EulerOrder | '')[];
  readonly rotDofs: (Int32Array | null)[];
  readonly affects: Uint8Array;
  readonly sense: Int8Array;
  readonly down: Uint8Array;
  readonly axes: Int8Array;
}

// A problem's joints and DOFs never change (only its targets do), so the layout is
// worked out once per problem: re-solving for a new target then costs only the FK.
const layouts = new WeakMap<Problem, CcdLayout>();

function layoutOf(problem: Problem): CcdLayout {
  const cached = layouts.get(problem);
  if (cached) return cached;
  const { skeleton } = problem;
  const n = skeleton.jointCount, m = problem.effectors.length;
  const onPath = new Uint8Array(n);
  const affects = new Uint8Array(n * m);
  const sense = new Int8Array(n).fill(1);
  // A joint's place on its path, base first (the same on every path it is on).
  const place = new Int32Array(n);
  const baseSide = new Uint8Array(n);
  if (problem.pinnedBase) for (let j = problem.base; j >= 0; j = skeleton.parents[j]) baseSide[j] = 1;
  problem.effectors.forEach((e, k) => {
    const path = pathJoints(problem, e.joint);
    const effectorSide = new Uint8Array(n);
    for (let j = e.joint; j >= 0; j = skeleton.parents[j]) effectorSide[j] = 1;
    path.forEach((j, i) => {
      onPath[j] = 1;
      place[j] = i;
      // sign = [j above the effector] − [j above a pinned base] (problem.ts): 0 moves nothing.
      const sign = effectorSide[j] - baseSide[j];
      if (sign !== 0) affects[j * m + k] = 1;
      if (sign < 0) sense[j] = -1;
    });
  });
  const moving = new Uint8Array(skeleton.dofCount);
  for (const k of problem.dofs) moving[k] = 1;
  const list: number[] = [];
  for (let j = 0; j < n; j++) if (onPath[j]) list.push(j);
  // A pinned base's sweep follows the path (base first), not the skeleton's order.
  if (problem.pinnedBase) list.sort((a, b) => place[a] - place[b]);
  const down = Uint8Array.from(list, (j) => (baseSide[j] ? 0 : 1));
  const kind: (RotationKind | null)[] = new Array(n).fill(null);
  const order: (EulerOrder | '')[] = new Array(n).fill('');
  const rotDofs: (Int32Array | null)[] = new Array(n).fill(null);
  const pivot = new Uint8Array(list.length);
  list.forEach((j, i) => {
    const joint = skeleton.joints[j];
    const rot = joint.dofs.filter((d) => d.kind === 'rotation' && moving[d.index]);
    let moves = false;
    for (let k = 0; k < m; k++) if (affects[j * m + k]) moves = true;
    if (rot.length === 0 || !moves) return;
    let seenRotation = false;
    for (const d of joint.dofs) {
      if (d.kind === 'rotation') seenRotation = true;
      else if (seenRotation) throw new ProblemError(`joint "${joint.name}": translation DOF ${d.name} follows a rotation, so turning the joint would move its own origin; CCD needs translations first`);
    }
    pivot[i] = 1;
    rotDofs[j] = Int32Array.from(rot, (d) => d.index);
    const allRot = joint.dofs.filter((d) => d.kind === 'rotation');
    const axes = rot.map((d) => d.principal);
    const isBall = rot.length === 3 && allRot.length === 3 && axes.every((a) => a >= 0) && new Set(axes).size === 3;
    kind[j] = isBall ? 'ball' : rot.length === 1 ? 'hinge' : 'dofs';
    order[j] = isBall ? (axes.map((a) => 'XYZ'[a]).join('') as EulerOrder) : '';
  });
  const axes = new Int8Array(3 * n);
  for (let j = 0; j < n; j++) if (order[j]) axes.set(orderAxes(order[j] as EulerOrder), 3 * j);
  const layout: CcdLayout = { path: Int32Array.from(list), pivot, kind, order, rotDofs, affects, sense, down, axes };
  layouts.set(problem, layout);
  return layout;
}

/** Makes a used state start again from θ₀ (same problem, its targets as they are now), allocating nothing. */
function reset(s: CcdState, theta0: ArrayLike<number>): CcdState {
  const { problem } = s;
  if (theta0.length !== s.theta.length) throw new ProblemError(`θ₀ has ${theta0.length} values; the skeleton has ${s.theta.length} DOFs`);
  let same = true;
  for (let k = 0; k < theta0.length; k++) if (theta0[k] !== s.theta0[k]) { same = false; break; }
  if (same) {
    // The same start pose (e.g. many targets from one frame): copy θ and its FK.
    s.theta.set(s.theta0);
    if (problem.limits) clampDofs(problem.skeleton, s.theta, problem.dofs);
    copyFk(s.fk, s.fk0);
  } else {
    for (let k = 0; k < theta0.length; k++) { s.theta[k] = theta0[k]; s.theta0[k] = theta0[k]; }
    if (problem.limits) clampDofs(problem.skeleton, s.theta, problem.dofs);
    s.start.set(s.theta);
    if (s.pin) resetPin(s.pin, problem, s.theta, s.fk);
    else forwardKinematics(problem.skeleton, s.theta, s.fk);
    copyFk(s.fk0, s.fk);
    s.links = null;
  }
  assertTargets(problem);
  s.iteration = 0;
  s.status = 'running';
  s.reach = null;
  s.nearest = null;
  s.reason = '';
  effectorsFromFk(s);
  s.stall.restart(s.error);
  if (s.error <= s.options.tolerance) s.status = 'converged';
  else if (s.options.maxIterations === 0) finalStatus(s, 'max-iterations');
  return s;
}

function copyFk(out: FkState, a: FkState): void {
  out.R.set(a.R); out.t.set(a.t); out.Q.set(a.Q); out.p.set(a.p);
}

export const ccd: Solver<CcdOptions, CcdState> & { reset: typeof reset } = {
  kind: 'ccd',
  defaults(options = {}) {
    return {
      maxIterations: options.maxIterations ?? 100,
      tolerance: options.tolerance ?? 1e-6,
      order: options.order ?? 'leaf-to-root',
      ball: options.ball ?? 'axis-angle',
      minImprovement: options.minImprovement ?? 1e-12,
    };
  },
  init(problem: Problem, theta0, options = {}) {
    const { skeleton } = problem;
    if (theta0.length !== skeleton.dofCount) throw new ProblemError(`θ₀ has ${theta0.length} values; the skeleton has ${skeleton.dofCount} DOFs`);
    for (let k = 0; k < theta0.length; k++) {
      if (!Number.isFinite(theta0[k])) throw new ProblemError(`θ₀[${k}] (${skeleton.dofs[k].name}) is not a finite number`);
    }
    const opts = this.defaults(options);
    if (!(Number.isInteger(opts.maxIterations) && opts.maxIterations >= 0)) throw new ProblemError('maxIterations must be a non-negative integer');
    checkMaxIterations(opts.maxIterations, 'ccd');
    assertTargets(problem);
    if (!(opts.tolerance >= 0)) throw new ProblemError('tolerance must be a non-negative number');
    const { path, pivot, kind, order, rotDofs, affects, sense, down, axes } = layoutOf(problem);
    const m = problem.effectors.length;
    const theta = Float64Array.from(theta0);
    // Start inside the limits, so that no step has to undo a violation.
    if (problem.limits) clampDofs(skeleton, theta, problem.dofs);
    const fk = createFkState(skeleton);
    // createPin records the base's transform at θ₀ from ordinary FK into fk.
    const pin = problem.pinnedBase ? createPin(problem, theta, fk) : null;
    if (!pin) forwardKinematics(skeleton, theta, fk);
    const fk0 = createFkState(skeleton);
    copyFk(fk0, fk);
    const s: CcdState = {
      problem, theta, f: new Float64Array(3 * m), iteration: 0, error: 0, status: 'running',
      fk, options: opts, path, pivot, kind, order, axes, rotDofs, affects, sense, down, pin, stall: new StallWatch(), reason: '',
      reach: null, nearest: null, theta0: Float64Array.from(theta0), fk0, start: Float64Array.from(theta), links: null,
    };
    effectorsFromFk(s);
    s.stall.restart(s.error);
    if (s.error <= opts.tolerance) s.status = 'converged';
    else if (opts.maxIterations === 0) finalStatus(s, 'max-iterations');
    return s;
  },
  reset,
  step(s, sink) {
    if (s.status !== 'running') return;
    s.iteration++;
    const before = s.error;
    sweep(s, sink);
    if (s.error <= s.options.tolerance) s.status = 'converged';
    else if (s.iteration >= s.options.maxIterations) finalStatus(s, 'max-iterations');
    else if (before - s.error <= s.options.minImprovement * before) finalStatus(s, 'stalled');
    else if (s.stall.stalled(s.error)) { s.reason = STALL_REASON; finalStatus(s, 'stalled'); }
  },
};
