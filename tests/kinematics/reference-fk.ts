/**
 * A second FK written the slow, obvious way for tests: 4×4 homogeneous matrices
 * from gl-matrix (in Float64Arrays), one matrix per DOF,
 *   T_i = Trans(l_i) · D_1(θ_1) · D_2(θ_2) · …,   W_i = W_parent · T_i,
 * sharing no code with src/kinematics/fk.ts.
 */
import { mat4, vec3 } from 'gl-matrix';
import type { Skeleton } from '../../src/kinematics';

const m4 = () => new Float64Array(16) as unknown as mat4;

/** Joint i's local transform T_i as a 4×4 matrix. */
export function referenceLocal(sk: Skeleton, theta: ArrayLike<number>, i: number): Float64Array {
  const j = sk.joints[i];
  const T = mat4.fromTranslation(m4(), j.offset as unknown as vec3);
  for (const d of j.dofs) {
    const th = theta[d.index];
    const D =
      d.kind === 'rotation'
        ? mat4.fromRotation(m4(), th, d.axis as unknown as vec3)
        : mat4.fromTranslation(m4(), [d.axis[0] * th, d.axis[1] * th, d.axis[2] * th]);
    mat4.multiply(T, T, D);
  }
  return T as unknown as Float64Array;
}

/** Every joint's world transform W_i, 16 per joint, column-major. */
export function referenceWorld(sk: Skeleton, theta: ArrayLike<number>): Float64Array[] {
  const W: Float64Array[] = [];
  for (let i = 0; i < sk.jointCount; i++) {
    const T = referenceLocal(sk, theta, i);
    const par = sk.parents[i];
    W.push(
      par < 0 ? T : (mat4.multiply(m4(), W[par] as unknown as mat4, T as unknown as mat4) as unknown as Float64Array),
    );
  }
  return W;
}

/** The 3×3 rotation block of a column-major 4×4 matrix. */
export function rotationBlock(m: ArrayLike<number>): number[] {
  return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
}
