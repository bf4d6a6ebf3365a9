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
  if (problem.effectors.length === 1) return oneEffectorJacobian(problem, ev, f, J);
  const { skeleton, effectors, signs, n, dofs } = problem;
  const { dofKind, dofAxis, dofPrincipal } = skeleton;
  const { dofQ, dofP } = ev;
  const me = effectors.length;
  for (let c = 0; c < n; c++) {
    const k = dofs[c];
    // a = q_k axis_k: the DOF's axis in the world, from the frame just before it.
    const q = 4 * k;
    const a = dofPrincipal[k];
    const ax = worldAxisX(dofQ, q, a, dofAxis, 3 * k), ay = worldAxisY(dofQ, q, a, dofAxis, 3 * k), az = worldAxisZ(dofQ, q, a, dofAxis, 3 * k);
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

/**
 * The same for one effector (the common case, and the hot loop of a drag): the
 * effector x and its weight are read once, not once per column (V8 cannot hoist them
 * past the stores into J, which might alias f as far as it knows).
 */
function oneEffectorJacobian(problem: Problem, ev: Evaluator, f: ArrayLike<number>, J: Float64Array): Float64Array {
  const { skeleton, signs, n, dofs } = problem;
  const { dofKind, dofAxis, dofPrincipal } = skeleton;
  const { dofQ, dofP } = ev;
  const weight = problem.effectors[0].weight;
  const fx = f[0], fy = f[1], fz = f[2];
  for (let c = 0; c < n; c++) {
    const s = signs[c];
    if (s === 0) { J[c] = 0; J[c + n] = 0; J[c + 2 * n] = 0; continue; }
    const k = dofs[c];
    // a = q_k axis_k: the DOF's axis in the world, from the frame just before it.
    const q = 4 * k;
    const a = dofPrincipal[k];
    const ax = worldAxisX(dofQ, q, a, dofAxis, 3 * k), ay = worldAxisY(dofQ, q, a, dofAxis, 3 * k), az = worldAxisZ(dofQ, q, a, dofAxis, 3 * k);
    const w = s * weight;
    if (dofKind[k] === 0) {
      // ∂x/∂θ = a × (x − p)
      const dx = fx - dofP[3 * k], dy = fy - dofP[3 * k + 1], dz = fz - dofP[3 * k + 2];
      J[c] = w * (ay * dz - az * dy);
      J[c + n] = w * (az * dx - ax * dz);
      J[c + 2 * n] = w * (ax * dy - ay * dx);
    } else {
      // ∂x/∂θ = a
      J[c] = w * ax; J[c + n] = w * ay; J[c + 2 * n] = w * az;
    }
  }
  return J;
}

/**
 * One effector (m = 3): J as geometricJacobian writes it, and in the same pass over the
 * columns the gradient and the 3 × 3 Gram matrix,
 *   g = Jᵀ r  (n),   G = J Jᵀ  (row-major 3 × 3),
 * the right (m < n) normal matrix of GN and LM. Returns max_c ‖J_c‖², the largest
 * diagonal entry of JᵀJ. Every sum runs over the columns in order, so the numbers are
 * the bits that the separate passes (matTVec, gramAAt) give.
 */
export function geometricJacobianGram(jac: GeometricJacobian, ev: Evaluator, f: ArrayLike<number>, r: ArrayLike<number>, J: Float64Array, g: Float64Array, G: Float64Array): number {
  const { problem } = jac;
  if (problem.effectors.length !== 1) throw new RangeError('geometricJacobianGram: the problem has more than one effector');
  const { skeleton, signs, n, dofs } = problem;
  const { dofKind, dofAxis, dofPrincipal } = skeleton;
  const { dofQ, dofP } = ev;
  const weight = problem.effectors[0].weight;
  const fx = f[0], fy = f[1], fz = f[2];
  const r0 = r[0], r1 = r[1], r2 = r[2];
  let G00 = 0, G01 = 0, G02 = 0, G11 = 0, G12 = 0, G22 = 0, colMax = 0;
  for (let c = 0; c < n; c++) {
    const s = signs[c];
    let j0 = 0, j1 = 0, j2 = 0;
    if (s !== 0) {
      const k = dofs[c];
      // a = q_k axis_k: the DOF's axis in the world, from the frame just before it.
      const q = 4 * k;
      const a = dofPrincipal[k];
      const ax = worldAxisX(dofQ, q, a, dofAxis, 3 * k), ay = worldAxisY(dofQ, q, a, dofAxis, 3 * k), az = worldAxisZ(dofQ, q, a, dofAxis, 3 * k);
      const w = s * weight;
      if (dofKind[k] === 0) {
        // ∂x/∂θ = a × (x − p)
        const dx = fx - dofP[3 * k], dy = fy - dofP[3 * k + 1], dz = fz - dofP[3 * k + 2];
        j0 = w * (ay * dz - az * dy); j1 = w * (az * dx - ax * dz); j2 = w * (ax * dy - ay * dx);
      } else {
        // ∂x/∂θ = a
        j0 = w * ax; j1 = w * ay; j2 = w * az;
      }
    }
    J[c] = j0; J[c + n] = j1; J[c + 2 * n] = j2;
    // g_c = J_cᵀ r
    g[c] = j0 * r0 + j1 * r1 + j2 * r2;
    // (JᵀJ)_cc = ‖J_c‖²
    const c2 = j0 * j0 + j1 * j1 + j2 * j2;
    if (c2 > colMax) colMax = c2;
    // J Jᵀ = Σ_c J_c J_cᵀ
    G00 += j0 * j0; G01 += j0 * j1; G02 += j0 * j2; G11 += j1 * j1; G12 += j1 * j2; G22 += j2 * j2;
  }
  G[0] = G00; G[1] = G01; G[2] = G02; G[3] = G01; G[4] = G11; G[5] = G12; G[6] = G02; G[7] = G12; G[8] = G22;
  return colMax;
}

// The world axis a = q v for the frame quaternion q = (x, y, z, w) at Q[o…o+3] and the
// DOF's local axis v, one component at a time (so no temporary is allocated):
//   a = v + w u + q⃗ × u,  u = 2 q⃗ × v.
// A principal axis (index 0, 1, 2; −1 for a general axis read from V[vo…vo+2]) is a
// column of the rotation matrix of q; the expressions are the general ones with the
// zero terms of v left out, so both give the same bits.
function worldAxisX(Q: Float64Array, o: number, principal: number, V: Float64Array, vo: number): number {
  const qx = Q[o], qy = Q[o + 1], qz = Q[o + 2], qw = Q[o + 3];
  // e_x: u = (0, 2qz, −2qy);  e_y: u = (−2qz, 0, 2qx);  e_z: u = (2qy, −2qx, 0)
  if (principal === 0) return 1 + (qy * (-2 * qy) - qz * (2 * qz));
  if (principal === 1) return qw * (-2 * qz) + (qy * (2 * qx));
  if (principal === 2) return qw * (2 * qy) + (-(qz * (-2 * qx)));
  const vx = V[vo], vy = V[vo + 1], vz = V[vo + 2];
  const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
  return vx + qw * ux + (qy * uz - qz * uy);
}

function worldAxisY(Q: Float64Array, o: number, principal: number, V: Float64Array, vo: number): number {
  const qx = Q[o], qy = Q[o + 1], qz = Q[o + 2], qw = Q[o + 3];
  if (principal === 0) return qw * (2 * qz) + (-(qx * (-2 * qy)));
  if (principal === 1) return 1 + (qz * (-2 * qz) - qx * (2 * qx));
  if (principal === 2) return qw * (-2 * qx) + (qz * (2 * qy));
  const vx = V[vo], vy = V[vo + 1], vz = V[vo + 2];
  const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
  return vy + qw * uy + (qz * ux - qx * uz);
}

function worldAxisZ(Q: Float64Array, o: number, principal: number, V: Float64Array, vo: number): number {
  const qx = Q[o], qy = Q[o + 1], qz = Q[o + 2], qw = Q[o + 3];
  if (principal === 0) return qw * (-2 * qy) + (qx * (2 * qz));
  if (principal === 1) return qw * (2 * qx) + (-(qy * (-2 * qz)));
  if (principal === 2) return 1 + (qx * (-2 * qx) - qy * (2 * qy));
  const vx = V[vo], vy = V[vo + 1], vz = V[vo + 2];
  const ux = 2 * (qy * vz - qz * vy), uy = 2 * (qz * vx - qx * vz), uz = 2 * (qx * vy - qy * vx);
  return vz + qw * uz + (qx * uy - qy * ux);
}
