import { describe, expect, it } from 'vitest';
import '../test-utils';
import { createFkState, localFromTheta } from '../../src/kinematics/fk';
import { quatConjugateMultiply, quatMultiply } from '../../src/kinematics/quat';
import { findJoint } from '../../src/kinematics/skeleton';
import { blendEditIntoRange, blendWeight, rangeSpan } from '../../src/motion/blend';
import { humanoidWalk } from '../../src/motion/humanoid-clips';
import { frameView } from '../../src/motion/motion';

describe('blendWeight', () => {
  it('is 1 on the range, 0 beyond the fade, and falls smoothly and symmetrically between', () => {
    expect(blendWeight(10, 10, 20, 5)).toBe(1);
    expect(blendWeight(20, 10, 20, 5)).toBe(1);
    expect(blendWeight(4, 10, 20, 5)).toBe(0);
    expect(blendWeight(26, 10, 20, 5)).toBe(0);
    let prev = 1;
    for (let d = 1; d <= 5; d++) {
      const w = blendWeight(10 - d, 10, 20, 5);
      expect(w).toBeLessThan(prev);
      expect(w).toBeGreaterThan(0);
      expect(blendWeight(20 + d, 10, 20, 5)).toBeCloseTo(w, 15);
      prev = w;
    }
    expect(blendWeight(9, 10, 20, 0)).toBe(0);
  });
});

describe('blendEditIntoRange', () => {
  const walk = humanoidWalk();
  const s = walk.skeleton;
  const n = s.dofCount;
  const k = 12;
  const edited = Float64Array.from(frameView(walk, k));
  const arm = findJoint(s, 'LeftArm');
  // The edit: the left arm raised by 40° about its Z axis.
  edited[s.dofStart[arm]] += (40 * Math.PI) / 180;
  const a = createFkState(s),
    b = createFkState(s),
    c = createFkState(s);
  const qOf = (st: typeof a, j: number) => st.R.subarray(4 * j, 4 * j + 4);

  it('lays the edit on each frame of the range as an offset, exactly the edited pose on frame k', () => {
    const opts = { from: 8, to: 16, fade: 4 };
    const [first, last] = rangeSpan(walk, opts);
    expect([first, last]).toEqual([4, 20]);
    const rows = blendEditIntoRange(walk, k, edited, opts);
    expect(rows.length).toBe((last - first + 1) * n);
    expect(rows.subarray((k - first) * n, (k - first + 1) * n)).toBeCloseToArray(edited, 1e-12);
    // ΔR = R_kᵀ R'_k; on frame 9 (weight 1) R'_9 = R_9 ΔR.
    localFromTheta(s, frameView(walk, k), a);
    localFromTheta(s, edited, b);
    const dR = quatConjugateMultiply(new Float64Array(4), qOf(a, arm), qOf(b, arm));
    localFromTheta(s, frameView(walk, 9), a);
    localFromTheta(s, rows.subarray((9 - first) * n, (10 - first) * n), c);
    expect(qOf(c, arm)).toBeSameRotation(quatMultiply(new Float64Array(4), qOf(a, arm), dR), 1e-12);
    // Joints the edit did not change are the clip's own, on every frame.
    for (let f = first; f <= last; f++) {
      for (const d of s.dofs)
        if (d.joint !== arm) expect(rows[(f - first) * n + d.index]).toBe(walk.theta[f * n + d.index]);
    }
    // At the outer edge of the fade (weight s(1/5) ≈ 0.104) only a tenth of the 40° remains.
    localFromTheta(s, frameView(walk, 4), a);
    localFromTheta(s, rows.subarray(0, n), c);
    const angle =
      2 * Math.acos(Math.min(1, Math.abs(quatConjugateMultiply(new Float64Array(4), qOf(a, arm), qOf(c, arm))[3])));
    expect(angle).toBeCloseTo((blendWeight(4, 8, 16, 4) * (40 * Math.PI)) / 180, 9);
  });

  it("blends toward the edited pose itself in 'pose' mode", () => {
    const rows = blendEditIntoRange(walk, k, edited, { from: 8, to: 16, mode: 'pose' });
    localFromTheta(s, edited, b);
    localFromTheta(s, rows.subarray(0, n), c);
    expect(qOf(c, arm)).toBeSameRotation(qOf(b, arm), 1e-12);
  });

  it('does not change the motion it reads', () => {
    const before = walk.theta.slice();
    blendEditIntoRange(walk, k, edited, { from: 0, to: walk.frameCount - 1, fade: 3 });
    expect(walk.theta).toEqual(before);
  });
});
