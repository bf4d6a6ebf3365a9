/**
 * The formula panel's rows for a Jacobian step with ball joints: each DOF's axis as the
 * lecture writes it for R = R_A R_B R_C, with its value at the pose J was taken at,
 *   a_A = Q_{i−1} e_A,   a_B = Q_{i−1} R_A e_B,   a_C = Q_{i−1} R_A R_B e_C,
 * in the colours the 'euler-axes' overlay draws them in.
 */
import { createFkState, forwardKinematics } from '../kinematics/fk';
import type { Skeleton } from '../kinematics/skeleton';
import { eulerAxesOf } from './euler-axes';
import { palette } from './palette';
import { colored, texVector, type FormulaRow } from './tex';
import { t } from '../i18n';
import { jointName } from './words';

const COLOUR = { x: palette.axisX, y: palette.axisY, z: palette.axisZ } as const;

/** Entries below 1e-12 are rounding noise: R_z(90°) e_x is (0, 1, 0), not (6×10⁻¹⁷, 1, 0). */
const clean = (v: readonly number[]) => v.map((x) => (Math.abs(x) < 1e-12 ? 0 : x));

/** `mark(key, tex)` highlights a term the step names (a_x, a_y, a_z, Q_{i-1}). */
export function eulerAxesRows(
  skeleton: Skeleton,
  theta: ArrayLike<number>,
  mark: (key: string, tex: string) => string,
): FormulaRow[] {
  const fk = forwardKinematics(skeleton, theta, createFkState(skeleton));
  const rows: FormulaRow[] = [];
  for (const j of eulerAxesOf(skeleton, theta, fk)) {
    const letters = j.axes.map((a) => a.letter);
    const name = jointName(skeleton.joints[j.joint].name);
    rows.push({ text: t().explain.ballJointRow(name, letters.map((l) => `R_${l}`).join(' ')) });
    j.axes.forEach(({ letter, a }, k) => {
      // a_k = Q_{i−1} R_A ⋯ (the rotations before k) e_k
      const before = letters.slice(0, k).map((l) => `R_${l}`);
      const Q = mark('Q_{i-1}', 'Q_{i-1}');
      const axis = mark(`a_${letter}`, colored(COLOUR[letter], `a_${letter}`));
      rows.push({
        key: `axis-${letter}`,
        tex: `${axis} = ${Q}${before.length ? ` ${before.join(' ')}` : ''}\\, e_${letter} = ${colored(COLOUR[letter], texVector(clean(a)))}`,
      });
    });
  }
  return rows;
}
