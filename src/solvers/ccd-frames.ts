/**
 * CCD's incremental kinematics: one joint's Q and p from its parent, the effectors moved
 * by a turn, and, for a pinned base, the subtree kept in place and the root following.
 */
import { _d, _old, IDENTITY, type CcdState } from './ccd-state';
import { forwardKinematics, jointLocal, type FkState } from '../kinematics/fk';
import { quatMultiplyAt, quatTransformAt } from '../kinematics/packed';
import { applyPin, followRoot, type Pin } from './reroot';

/**
 * Q_j = Q_parent R_j and p_j = p_parent + Q_parent t_j for one joint (world frame for a
 * root), from the stored local R_j and t_j: they are kept current from θ (by FK at init
 * and reset, and by refreshRotation whenever a step changes a joint's θ), so no
 * trigonometry is redone here.
 */
export function fkJoint(s: CcdState, j: number): void {
  const { t, p } = s.fk;
  const par = s.problem.skeleton.parents[j];
  // p_j = p_parent + Q_parent t_j (t_j for a root)
  if (par < 0) {
    p[3 * j] = t[3 * j];
    p[3 * j + 1] = t[3 * j + 1];
    p[3 * j + 2] = t[3 * j + 2];
  } else quatTransformAt(p, 3 * j, s.fk.Q, 4 * par, t, 3 * j, p, 3 * par);
  composeRotation(s, j);
}

/** Joint j's local R (and t) from θ after its θ changed, then its Q. */
export function refreshRotation(s: CcdState, j: number): void {
  jointLocal(s.problem.skeleton, s.theta, j, s.fk.R, 4 * j, s.fk.t, 3 * j);
  composeRotation(s, j);
}

/** Q_j = Q_parent R_j from the stored R_j (p_j does not move: translations precede rotations). */
export function composeRotation(s: CcdState, j: number): void {
  const { R, Q } = s.fk;
  const par = s.problem.skeleton.parents[j];
  const A = par < 0 ? IDENTITY : Q,
    o = par < 0 ? 0 : 4 * par;
  quatMultiplyAt(Q, 4 * j, A, o, R, 4 * j);
}

/** f_k = p_k + Q_k x₀ for every effector, from the current Q and p; then the error. */
export function effectorsFromFk(s: CcdState): void {
  const { Q, p } = s.fk;
  const effs = s.problem.effectors;
  for (let k = 0; k < effs.length; k++) {
    const j = effs[k].joint;
    quatTransformAt(s.f, 3 * k, Q, 4 * j, effs[k].point, 0, p, 3 * j);
  }
  s.error = errorOf(s);
}

/** ‖f(θ) − x̃‖ with each effector's rows weighted by w: √(Σ w² |x_k − x̃_k|²). */
export function errorOf(s: CcdState): number {
  const effs = s.problem.effectors;
  let sum = 0;
  for (let k = 0; k < effs.length; k++) {
    const t = effs[k].target,
      w = effs[k].weight;
    const dx = s.f[3 * k] - t[0],
      dy = s.f[3 * k + 1] - t[1],
      dz = s.f[3 * k + 2] - t[2];
    sum += w * w * (dx * dx + dy * dy + dz * dz);
  }
  return Math.sqrt(sum);
}

/**
 * x_k ← p_j + Δ (x_k − p_j) for every effector joint j moves, Δ = _d (unit quaternion).
 */
export function moveEffectors(s: CcdState, j: number): void {
  const { p } = s.fk;
  const m = s.problem.effectors.length;
  const px = p[3 * j],
    py = p[3 * j + 1],
    pz = p[3 * j + 2];
  // vec3SubtractAt and quatTransformAt written out, Δ and p_j loaded once: through the helpers CCD is slower.
  const qx = _d[0],
    qy = _d[1],
    qz = _d[2],
    qw = _d[3];
  for (let k = 0; k < m; k++) {
    if (!s.affects[j * m + k]) continue;
    const vx = s.f[3 * k] - px,
      vy = s.f[3 * k + 1] - py,
      vz = s.f[3 * k + 2] - pz;
    const ux = 2 * (qy * vz - qz * vy),
      uy = 2 * (qz * vx - qx * vz),
      uz = 2 * (qx * vy - qy * vx);
    s.f[3 * k] = px + vx + qw * ux + (qy * uz - qz * uy);
    s.f[3 * k + 1] = py + vy + qw * uy + (qz * ux - qx * uz);
    s.f[3 * k + 2] = pz + vz + qw * uz + (qx * uy - qy * ux);
  }
}

/** Δ = Q_j' Q_jᵀ: the world rotation a change of joint j's θ made (Q_j' in fk.Q, Q_j in _old). */
export function deltaFromOld(s: CcdState, j: number): void {
  _d[0] = -_old[0];
  _d[1] = -_old[1];
  _d[2] = -_old[2];
  _d[3] = _old[3];
  quatMultiplyAt(_d, 0, s.fk.Q, 4 * j, _d, 0);
}

/**
 * After turning joint j on the way up from a pinned base: j's subtree (the base with it)
 * stays put, so Q_j keeps its old value (_old), and the effectors turn by the inverse of
 * the change FK gave j, Δ = Q_j' Q_jᵀ (in _d): _d ← Δ⁻¹.
 */
export function keepSubtree(s: CcdState, j: number): void {
  const { Q } = s.fk;
  Q[4 * j] = _old[0];
  Q[4 * j + 1] = _old[1];
  Q[4 * j + 2] = _old[2];
  Q[4 * j + 3] = _old[3];
  _d[0] = -_d[0];
  _d[1] = -_d[1];
  _d[2] = -_d[2];
}

/**
 * keepSubtree for one DOF's turn, whose effector rotation is already in _d: Q_j keeps its
 * old value and the parent, outside j's subtree, turns with the effectors,
 *   Q_parent ← Δ Q_parent,
 * so that the joint's next DOF finds its world axis where it now is.
 */
export function keepSubtreePerDof(s: CcdState, j: number, par: number): void {
  const { Q } = s.fk;
  Q[4 * j] = _old[0];
  Q[4 * j + 1] = _old[1];
  Q[4 * j + 2] = _old[2];
  Q[4 * j + 3] = _old[3];
  quatMultiplyAt(Q, 4 * par, _d, 0, Q, 4 * par);
}

/**
 * The pose from θ with the base back on its pin and the root following (reroot.ts):
 * FK, the correction C = T_pin · T_base⁻¹ on the whole tree, the root's free DOFs
 * written into θ, and the root's local R and t redone from them.
 */
export function repin(s: CcdState, pin: Pin): void {
  const { skeleton } = s.problem;
  forwardKinematics(skeleton, s.theta, s.fk);
  applyPin(pin, s.fk);
  followRoot(pin, s.problem, s.fk, s.theta);
  const r = pin.root;
  jointLocal(skeleton, s.theta, r, s.fk.R, 4 * r, s.fk.t, 3 * r);
}

export function copyFk(out: FkState, a: FkState): void {
  out.R.set(a.R);
  out.t.set(a.t);
  out.Q.set(a.Q);
  out.p.set(a.p);
}
