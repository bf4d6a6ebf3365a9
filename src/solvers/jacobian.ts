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
}

export function createGeometricJacobian(problem: Problem): GeometricJacobian {
  return { problem };
}

/**
 * J at θ, from the world frames the evaluator recorded at its last evaluate at this θ
 * (ev.dofQ, ev.dofP: the frame before each DOF) and the effector positions f. Writes
 * every entry of J (3m × n); no trigonometry, never allocates. θ is not read (the
 * frames already hold it); it stays in the signature so that all three Jacobians
 * are called alike.
 */
export function geometricJacobian(jac: GeometricJacobian, ev: Evaluator, _theta: ArrayLike<number>, f: ArrayLike<number>, J: Float64Array): Float64Array {
  const { problem } = jac;
  const { skeleton, effectors, signs, n, dofs } = problem;
  const { dofKind, dofAxis } = skeleton;
  const { dofQ, dofP } = ev;
  const me = effectors.length;
  for (let c = 0; c < n; c++) {
    const k = dofs[c];
    // a = q_k axis_k: the DOF's axis in the world, from the frame just before it.
    const qx = dofQ[4 * k], qy = dofQ[4 * k + 1], qz = dofQ[4 * k + 2], qw = dofQ[4 * k + 3];
    const vx = dofAxis[3 * k], vy = dofAxis[3 * k + 1], vz = dofAxis[3 * k + 2];
    const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
    const ax = vx + qw * ux + (qy * uz - qz * uy);
    const ay = vy + qw * uy + (qz * ux - qx * uz);
    const az = vz + qw * uz + (qx * uy - qy * ux);
    const px = dofP[3 * k], py = dofP[3 * k + 1], pz = dofP[3 * k + 2];
    const rot = dofKind[k] === 0;
    for (let e = 0; e < me; e++) {
      const row = 3 * e * n + c;
      const s = signs[e * n + c];
      if (s === 0) { J[row] = 0; J[row + n] = 0; J[row + 2 * n] = 0; continue; }
      const w = s * effectors[e].weight;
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
  return J;
}
