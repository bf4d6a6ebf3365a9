/**
 * The two-joint solver's moves on its state: turning one joint about a world axis, and
 * FK and the effector's error after it.
 */
import type { TwoJointState } from './two-joint-state';
import { clampDofs, dofWorldAxis, eulerIntoTheta, type JointRotationInfo } from './joint-dofs';
import { forwardKinematics, pointToWorld } from '../kinematics/fk';

const _q = new Float64Array(4),
  _r = new Float64Array(4);

export function effectorError(s: TwoJointState): number {
  const e = s.problem.effectors[0];
  pointToWorld(s.fk, e.joint, e.point, s.f);
  return e.weight * Math.hypot(s.f[0] - e.target[0], s.f[1] - e.target[1], s.f[2] - e.target[2]);
}

export function refresh(s: TwoJointState): void {
  forwardKinematics(s.problem.skeleton, s.theta, s.fk);
  s.error = effectorError(s);
}

/**
 * Turns joint `info` by φ about the unit world axis n, keeping its parent still:
 * a hinge adds φ to its angle (n must be its axis); a ball gets R' = Q_parentᵀ R_n(φ) Q
 * written back as Euler angles in its order. Limits (when on) clamp the DOFs.
 * Returns whether a limit clamped a value.
 */
export function turnJoint(s: TwoJointState, info: JointRotationInfo, n: ArrayLike<number>, phi: number): boolean {
  const { skeleton } = s.problem;
  if (info.kind === 'hinge') {
    s.theta[info.dofs[0]] += phi;
  } else {
    const { Q } = s.fk;
    const j = info.joint,
      par = skeleton.parents[j];
    const h = Math.sin(0.5 * phi);
    // Δ = (sin(φ/2) n, cos(φ/2));  _r = Δ Q_j
    const dx = n[0] * h,
      dy = n[1] * h,
      dz = n[2] * h,
      dw = Math.cos(0.5 * phi);
    const bx = Q[4 * j],
      by = Q[4 * j + 1],
      bz = Q[4 * j + 2],
      bw = Q[4 * j + 3];
    _r[0] = dx * bw + dw * bx + dy * bz - dz * by;
    _r[1] = dy * bw + dw * by + dz * bx - dx * bz;
    _r[2] = dz * bw + dw * bz + dx * by - dy * bx;
    _r[3] = dw * bw - dx * bx - dy * by - dz * bz;
    // R' = Q_parentᵀ (Δ Q_j); a root's parent is the world.
    if (par >= 0) {
      const ax = -Q[4 * par],
        ay = -Q[4 * par + 1],
        az = -Q[4 * par + 2],
        aw = Q[4 * par + 3];
      const x = _r[0],
        y = _r[1],
        z = _r[2],
        w = _r[3];
      _q[0] = ax * w + aw * x + ay * z - az * y;
      _q[1] = ay * w + aw * y + az * x - ax * z;
      _q[2] = az * w + aw * z + ax * y - ay * x;
      _q[3] = aw * w - ax * x - ay * y - az * z;
    } else {
      _q.set(_r);
    }
    eulerIntoTheta(_q, 0, info.order as Exclude<typeof info.order, ''>, s.theta, info.dofs);
  }
  const clamped = s.problem.limits ? clampDofs(skeleton, s.theta, info.dofs) : false;
  refresh(s);
  return clamped;
}

/** World axis of a hinge joint's DOF: Q_parent a (its own rotation leaves a fixed). */
export function hingeAxis(s: TwoJointState, info: JointRotationInfo, out: Float64Array): Float64Array {
  const { skeleton } = s.problem;
  const par = skeleton.parents[info.joint];
  if (par >= 0) dofWorldAxis(skeleton, s.theta, info.dofs[0], s.fk.Q, 4 * par, out, 0);
  else dofWorldAxis(skeleton, s.theta, info.dofs[0], [0, 0, 0, 1], 0, out, 0);
  return out;
}
