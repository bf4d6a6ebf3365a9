/**
 * A reference for the LM figures: the textbook Levenberg–Marquardt loop written the
 * plain way, in one module, for exactly the benchmark's problem (a serial chain of n
 * unit bones along +x, a 3-DOF XYZ Euler ball joint at each joint, the tip as the
 * effector): FK with quaternions, the geometric Jacobian a × (x − p), the 3 × 3 system
 * (J Jᵀ + λI) u = r with Δθ = −Jᵀu, the gain ratio ρ and Nielsen's λ update, the same
 * defaults as Kinelab's LM (λ₀ = 10⁻³ max diag J Jᵀ, ρ > 10⁻⁴ accepts, tolerance 10⁻⁶
 * on ‖r‖, at most 100 iterations).
 *
 * It is not part of Kinelab: no events, no limits, no pinned base, nothing general. It
 * answers one question for the closing notes: how fast is LM on this machine when
 * nothing but the arithmetic is left? (Issue #3 quotes "a plain LM" beside CCDIKSolver.)
 */
import type { Runner } from './ik-peers';

export function plainLmRunner(n: number): Runner {
  const N = 3 * n;
  const theta = new Float64Array(N),
    trial = new Float64Array(N);
  // Per DOF k: its world axis a_k and pivot p_k from the last FK, and J's three rows.
  const A = new Float64Array(3 * N),
    P = new Float64Array(3 * N),
    J = new Float64Array(3 * N);
  const f = new Float64Array(3),
    fTrial = new Float64Array(3);

  /** x = f(θ) into out; records every DOF's axis and pivot. */
  function fk(t: Float64Array, out: Float64Array): void {
    let qx = 0,
      qy = 0,
      qz = 0,
      qw = 1,
      px = 0,
      py = 0,
      pz = 0;
    for (let i = 0; i < n; i++) {
      // p ← p + Q e_x (the bone before joint i)
      if (i > 0) {
        px += 1 - 2 * (qy * qy + qz * qz);
        py += 2 * (qx * qy + qw * qz);
        pz += 2 * (qx * qz - qw * qy);
      }
      for (let a = 0; a < 3; a++) {
        const k = 3 * i + a;
        P[3 * k] = px;
        P[3 * k + 1] = py;
        P[3 * k + 2] = pz;
        const h = 0.5 * t[k],
          s = Math.sin(h),
          c = Math.cos(h);
        let nx: number, ny: number, nz: number, nw: number;
        // a_k = Q e_a, then Q ← Q (s e_a, c)
        if (a === 0) {
          A[3 * k] = 1 - 2 * (qy * qy + qz * qz);
          A[3 * k + 1] = 2 * (qx * qy + qw * qz);
          A[3 * k + 2] = 2 * (qx * qz - qw * qy);
          nx = qx * c + qw * s;
          ny = qy * c + qz * s;
          nz = qz * c - qy * s;
          nw = qw * c - qx * s;
        } else if (a === 1) {
          A[3 * k] = 2 * (qx * qy - qw * qz);
          A[3 * k + 1] = 1 - 2 * (qx * qx + qz * qz);
          A[3 * k + 2] = 2 * (qy * qz + qw * qx);
          nx = qx * c - qz * s;
          ny = qy * c + qw * s;
          nz = qz * c + qx * s;
          nw = qw * c - qy * s;
        } else {
          A[3 * k] = 2 * (qx * qz + qw * qy);
          A[3 * k + 1] = 2 * (qy * qz - qw * qx);
          A[3 * k + 2] = 1 - 2 * (qx * qx + qy * qy);
          nx = qx * c + qy * s;
          ny = qy * c - qx * s;
          nz = qz * c + qw * s;
          nw = qw * c - qz * s;
        }
        qx = nx;
        qy = ny;
        qz = nz;
        qw = nw;
      }
    }
    out[0] = px + 1 - 2 * (qy * qy + qz * qz);
    out[1] = py + 2 * (qx * qy + qw * qz);
    out[2] = pz + 2 * (qx * qz - qw * qy);
  }

  let G00 = 0,
    G01 = 0,
    G02 = 0,
    G11 = 0,
    G12 = 0,
    G22 = 0;
  /** J = [a_k × (x − p_k)] and J Jᵀ at the last FK's pose. */
  function linearise(): void {
    G00 = G01 = G02 = G11 = G12 = G22 = 0;
    for (let k = 0; k < N; k++) {
      const ax = A[3 * k],
        ay = A[3 * k + 1],
        az = A[3 * k + 2];
      const dx = f[0] - P[3 * k],
        dy = f[1] - P[3 * k + 1],
        dz = f[2] - P[3 * k + 2];
      const j0 = ay * dz - az * dy,
        j1 = az * dx - ax * dz,
        j2 = ax * dy - ay * dx;
      J[k] = j0;
      J[N + k] = j1;
      J[2 * N + k] = j2;
      G00 += j0 * j0;
      G01 += j0 * j1;
      G02 += j0 * j2;
      G11 += j1 * j1;
      G12 += j1 * j2;
      G22 += j2 * j2;
    }
  }

  /** Solves for target (x, y, z) from θ = 0; returns the iterations. */
  function solveOne(x: number, y: number, z: number): number {
    theta.fill(0);
    fk(theta, f);
    let r0 = f[0] - x,
      r1 = f[1] - y,
      r2 = f[2] - z,
      F = r0 * r0 + r1 * r1 + r2 * r2;
    linearise();
    let lambda = 1e-3 * Math.max(G00, G11, G22),
      nu = 2,
      it = 0;
    while (it < 100 && F > 1e-12) {
      it++;
      for (let trials = 0; ; trials++) {
        // (J Jᵀ + λI) u = r by Cholesky, Δθ = −Jᵀu
        const L00 = Math.sqrt(G00 + lambda),
          L10 = G01 / L00,
          L20 = G02 / L00;
        const L11 = Math.sqrt(G11 + lambda - L10 * L10),
          L21 = (G12 - L20 * L10) / L11;
        const L22 = Math.sqrt(G22 + lambda - L20 * L20 - L21 * L21);
        const z0 = r0 / L00,
          z1 = (r1 - L10 * z0) / L11,
          z2 = (r2 - L20 * z0 - L21 * z1) / L22;
        const u2 = z2 / L22,
          u1 = (z1 - L21 * u2) / L11,
          u0 = (z0 - L10 * u1 - L20 * u2) / L00;
        let d0 = 0,
          d1 = 0,
          d2 = 0;
        for (let k = 0; k < N; k++) {
          const d = -(J[k] * u0 + J[N + k] * u1 + J[2 * N + k] * u2);
          trial[k] = theta[k] + d;
          d0 += J[k] * d;
          d1 += J[N + k] * d;
          d2 += J[2 * N + k] * d;
        }
        fk(trial, fTrial);
        const s0 = fTrial[0] - x,
          s1 = fTrial[1] - y,
          s2 = fTrial[2] - z,
          Ft = s0 * s0 + s1 * s1 + s2 * s2;
        // ρ = actual / predicted reduction of ‖r‖² (the ½ of F cancels)
        const predicted = -2 * (r0 * d0 + r1 * d1 + r2 * d2) - (d0 * d0 + d1 * d1 + d2 * d2);
        const rho = (F - Ft) / predicted;
        if (rho > 1e-4) {
          theta.set(trial);
          f.set(fTrial);
          r0 = s0;
          r1 = s1;
          r2 = s2;
          F = Ft;
          const t = 2 * rho - 1;
          lambda *= Math.max(1 / 3, 1 - t * t * t);
          nu = 2;
          if (F > 1e-12) linearise(); // the trial's FK left A and P at the new θ
          break;
        }
        lambda *= nu;
        nu *= 2;
        if (trials > 50) return it;
      }
    }
    return it;
  }

  return {
    name: 'plain LM (reference)',
    run(targets, into) {
      for (let i = 0; i < targets.length; i++) {
        const t = targets[i];
        const it = solveOne(t[0], t[1], t[2]);
        if (into) {
          into.errors[i] = Math.hypot(f[0] - t[0], f[1] - t[1], f[2] - t[2]);
          into.iterations[i] = it;
        }
      }
    },
  };
}
