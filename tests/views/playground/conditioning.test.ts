import { describe, expect, it } from 'vitest';
import { chainPreset } from '../../../src/explain/chains';
import { poseConditioning } from '../../../src/views/playground/conditioning';
import { describeConditioning } from '../../../src/explain/describe';
import { fromDegrees, PlaygroundSession } from '../../../src/views/playground/session';
import { conditioningAt } from '../../../src/analysis/conditioning';

const problemOf = (id: string) => {
  const p = chainPreset(id);
  return { preset: p, problem: new PlaygroundSession(p, 'lm', {}, true, p.target).problem };
};

describe('poseConditioning', () => {
  it('takes a planar arm’s conditioning over the plane, where the whole J would always be singular', () => {
    const { preset, problem } = problemOf('arm3');
    const theta = fromDegrees(preset, [15, 30, 30]);
    expect(conditioningAt(problem, theta).cond).toBe(Infinity);
    const c = poseConditioning(problem, theta, true);
    expect(c.rows).toBe(2);
    expect(Number.isFinite(c.cond)).toBe(true);
    expect(c.cond).toBeGreaterThan(1);
    expect(c.sigmaMin).toBeGreaterThan(0.1);
    // The ellipse lies in the plane: its third radius is zero.
    expect(c.ellipsoid!.radii[2]).toBeCloseTo(0, 12);
  });

  it('finds σ_min → 0 and cond(J) → ∞ as a 2-link arm stretches', () => {
    const { preset, problem } = problemOf('arm2');
    const bent = poseConditioning(problem, fromDegrees(preset, [20, 90]), true);
    const nearly = poseConditioning(problem, fromDegrees(preset, [20, 0.5]), true);
    const straight = poseConditioning(problem, fromDegrees(preset, [20, 0]), true);
    expect(nearly.cond).toBeGreaterThan(100 * bent.cond);
    expect(straight.sigmaMin).toBeLessThan(1e-12);
    // σ_max at the stretched arm: the tip moves |l₁ + l₂| per radian of the base and |l₂| of the elbow.
    expect(straight.sigmaMax).toBeCloseTo(Math.hypot(1.8, 0.8), 9);
  });

  it('keeps every row for a spatial chain', () => {
    const { preset, problem } = problemOf('ball3');
    const c = poseConditioning(problem, fromDegrees(preset, preset.theta0Deg), false);
    expect(c.rows).toBe(3);
    expect(c.sigmaMin).toBeGreaterThan(0);
  });
});

describe('describeConditioning', () => {
  const hint = (c: { sigmaMin: number; sigmaMax: number; cond: number }) =>
    describeConditioning(c).find((r) => r.key === 'conditioning-hint')!.text!;

  it('says why GN blows up at a nearly singular pose, with the amplification 1/σ_min', () => {
    expect(hint({ sigmaMin: 0.004, sigmaMax: 2, cond: 500 })).toMatch(
      /Nearly singular.*1\/σ_min ≈ 250 rad per metre.*Gauss–Newton/,
    );
  });

  it('names a lost rank and a well-conditioned pose, never printing NaN', () => {
    expect(hint({ sigmaMin: 0, sigmaMax: 2, cond: Infinity })).toContain('lost rank');
    expect(hint({ sigmaMin: 0.8, sigmaMax: 1.2, cond: 1.5 })).toContain('Well conditioned');
    expect(
      describeConditioning({ sigmaMin: 0.8, sigmaMax: 1.2, cond: 1.5 }, 'gn').find(
        (r) => r.key === 'conditioning-hint',
      )!.text,
    ).toContain('Gauss–Newton step is safe');
    expect(hint({ sigmaMin: 0, sigmaMax: 0, cond: 1 })).toContain('J is zero');
    const rows = describeConditioning({ sigmaMin: 0, sigmaMax: 2, cond: Infinity });
    expect(rows.map((r) => r.tex ?? r.text).join(' ')).not.toContain('NaN');
    expect(rows.find((r) => r.key === 'cond')!.tex).toContain('\\infty');
  });
});
