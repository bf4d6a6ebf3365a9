/**
 * The geometric Jacobian J = ∂r/∂θ of a problem, as the lecture derives it.
 *
 * Layout: J is 3m × n (m effectors, n moving DOFs), ROW-MAJOR in a Float64Array:
 *   J[(3e + a)·n + c] = ∂r_{e,a} / ∂θ_{dofs[c]},   a ∈ {x, y, z}.
 * Rows are weighted like the residual (row block e is multiplied by w_e); columns are
 * the problem's moving DOFs in skeleton order.
 *
 * Column of a DOF with world axis a and pivot p, for an effector at x:
 *   rotation:     ∂x/∂θ = a × (x − p)
 *   translation:  ∂x/∂θ = a
 * where a and p are "the axis of the DOF in the frame just before that DOF is
 * applied" and that frame's origin. For a ball joint i with Euler order ABC this is
 * exactly the lecture's  a_A = Q_{i−1} e_A,  a_B = Q_{i−1} R_A e_B,  a_C = Q_{i−1} R_A R_B e_C,
 * pivot p_i, for any order. Each column is multiplied by problem.signs (−1 on the
 * base side of a pinned path: the base stays fixed, so the body turns the other way
 * about the same axis, and the effector moves by −a × (x − p)).
 */
import type { Problem } from './problem';
import type { Evaluator } from './kinematics';

export interface GeometricJacobian {
  readonly problem: Problem;
  /** Joints owning at least one moving DOF, in skeleton order. */
  readonly joints: Int32Array;
  /** θ index → column of J, or −1 for a DOF that does not move. */
  readonly colOf: Int32Array;
}

export function createGeometricJacobian(problem: Problem): GeometricJacobian {
  const { skeleton, dofs } = problem;
  const colOf = new Int32Array(skeleton.dofCount).fill(-1);
  const joints: number[] = [];
  dofs.forEach((k, c) => {
    colOf[k] = c;
    const j = skeleton.dofs[k].joint;
    if (joints.at(-1) !== j) joints.push(j);
  });
  return { problem, joints: Int32Array.from(joints), colOf };
}

/**
 * J at θ, from the world frames of the evaluator's last evaluate at this θ and the
 * effector positions f. Writes every entry of J (3m × n); never allocates.
 */
export function geometricJacobian(jac: GeometricJacobian, ev: Evaluator, theta: ArrayLike<number>, f: ArrayLike<number>, J: Float64Array): Float64Array {
  const { problem, joints, colOf } = jac;
  const { skeleton, effectors, signs, n } = problem;
  const { parents, offsets, dofStart, dofKind, dofAxis } = skeleton;
  const { Q, p } = ev.fk;
  const me = effectors.length;
  J.fill(0, 0, 3 * me * n);
  for (let t = 0; t < joints.length; t++) {
    const i = joints[t];
    const par = parents[i];
    // The frame before the joint's first DOF: Q_parent, and p_parent + Q_parent l_i.
    let qx = 0, qy = 0, qz = 0, qw = 1, px: number, py: number, pz: number;
    const lx = offsets[3 * i], ly = offsets[3 * i + 1], lz = offsets[3 * i + 2];
    if (par >= 0) {
      qx = Q[4 * par]; qy = Q[4 * par + 1]; qz = Q[4 * par + 2]; qw = Q[4 * par + 3];
      const ux = 2 * (qy * lz - qz * ly), uy = 2 * (qz * lx - qx * lz), uz = 2 * (qx * ly - qy * lx);
      px = p[3 * par] + lx + qw * ux + (qy * uz - qz * uy);
      py = p[3 * par + 1] + ly + qw * uy + (qz * ux - qx * uz);
      pz = p[3 * par + 2] + lz + qw * uz + (qx * uy - qy * ux);
    } else {
      px = lx; py = ly; pz = lz;
    }
    let last = -1;
    for (let k = dofStart[i]; k < dofStart[i + 1]; k++) if (colOf[k] >= 0) last = k;
    for (let k = dofStart[i]; k <= last; k++) {
      // a = (current frame) · axis_k: the DOF's axis in the world.
      const vx = dofAxis[3 * k], vy = dofAxis[3 * k + 1], vz = dofAxis[3 * k + 2];
      const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
      const ax = vx + qw * ux + (qy * uz - qz * uy);
      const ay = vy + qw * uy + (qz * ux - qx * uz);
      const az = vz + qw * uz + (qx * uy - qy * ux);
      const c = colOf[k];
      const rot = dofKind[k] === 0;
      if (c >= 0) {
        for (let e = 0; e < me; e++) {
          const s = signs[e * n + c];
          if (s === 0) continue;
          const w = s * effectors[e].weight;
          const row = 3 * e * n + c;
          if (rot) {
            // ∂x/∂θ = a × (x − p)
            const dx = f[3 * e] - px, dy = f[3 * e + 1] - py, dz = f[3 * e + 2] - pz;
            J[row] = w * (ay * dz - az * dy);
            J[row + n] = w * (az * dx - ax * dz);
            J[row + 2 * n] = w * (ax * dy - ay * dx);
          } else {
            // ∂x/∂θ = a
            J[row] = w * ax; J[row + n] = w * ay; J[row + 2 * n] = w * az;
          }
        }
      }
      if (k === last) break;
      const th = theta[k];
      if (rot) {
        // Q ← Q R_axis(θ_k): on to the frame before the next DOF.
        const h = 0.5 * th, sn = Math.sin(h), cs = Math.cos(h);
        const bx = vx * sn, by = vy * sn, bz = vz * sn;
        const nx = qx * cs + qw * bx + qy * bz - qz * by;
        const ny = qy * cs + qw * by + qz * bx - qx * bz;
        const nz = qz * cs + qw * bz + qx * by - qy * bx;
        const nw = qw * cs - qx * bx - qy * by - qz * bz;
        qx = nx; qy = ny; qz = nz; qw = nw;
      } else {
        // p ← p + a θ_k
        px += ax * th; py += ay * th; pz += az * th;
      }
    }
  }
  return J;
}
