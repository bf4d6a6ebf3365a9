import { afterEach, describe, expect, it } from 'vitest';
import katex from 'katex';
import { useLanguage } from '../../src/i18n';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { getSolver } from '../../src/solvers/registry';
import { record } from '../../src/solvers/run';
import type { LmTrialEvent } from '../../src/trace/trace';
import { radiusRelation, trustRegionRows } from '../../src/explain/trust-region';

const deg = Math.PI / 180;
const problem = createProblem({ skeleton: planarArm([1, 1]), effectors: [{ joint: 'end', target: [1.2, 1, 0] }] });
const trace = record(getSolver('lm').solver, problem, [0, 0.5 * deg], { form: 'trust-region', scaling: 'marquardt' });
const trials = trace.events.filter((e): e is LmTrialEvent => e.type === 'lm-trial');
const plain = (_key: string, tex: string) => tex;
const rowTex = (e: LmTrialEvent, key: string) =>
  trustRegionRows(e, trace.options, plain).find((r) => r.key === key)!.tex!;

describe('radiusRelation', () => {
  it('tells a step inside μ from one over it within the secular tolerance and one beyond it', () => {
    expect(radiusRelation(0.9, 1, 0.1)).toBe('inside');
    expect(radiusRelation(1, 1, 0.1)).toBe('inside');
    expect(radiusRelation(1.05, 1, 0.1)).toBe('within-tolerance');
    expect(radiusRelation(1.2, 1, 0.1)).toBe('over');
  });
});

describe('trustRegionRows', () => {
  it('puts the constraint ‖DΔθ‖ ≤ μ beside the damped normal equations', () => {
    const rows = trustRegionRows(trials[0], trace.options, plain);
    expect(rows.find((r) => r.key === 'constrained')!.tex).toMatch(/\\le \\mu/);
    expect(rows.find((r) => r.key === 'damped')!.tex).toMatch(/D\^\{\\mathsf T\}D/);
  });

  it('shows the first trial over its radius but within (1 + σ)μ, with the λ of the secular equation', () => {
    const e = trials[0];
    expect(e.mu).toBeGreaterThan(e.radius);
    expect(e.mu).toBeLessThanOrEqual(1.1 * e.radius);
    const radius = rowTex(e, 'radius');
    expect(radius).toContain('(1 + \\sigma)');
    expect(radius).toContain('1.369');
    expect(radius).toContain('1.274');
    expect(rowTex(e, 'lambda')).toContain('0.00208');
    // ρ > 0.75: μ ← max(μ, 2‖DΔθ‖)
    expect(rowTex(e, 'radius-next')).toMatch(/\\max\(\\mu, 2\\,.*= 2\.738/);
  });

  it('says λ = 0 when the Gauss–Newton step fits inside the region', () => {
    const inside = trials.find((e) => e.lambda === 0)!;
    expect(inside.mu).toBeLessThanOrEqual(inside.radius);
    expect(rowTex(inside, 'lambda')).toContain('\\lambda');
    expect(rowTex(inside, 'lambda')).toContain('fits inside');
    expect(rowTex(inside, 'radius')).not.toContain('\\sigma');
  });

  it('writes the predicted reduction as ½(λ‖DΔθ‖² − gᵀΔθ), which equals the solver’s L(0) − L(Δθ)', () => {
    for (const e of trials) {
      const gd = e.g.reduce((sum, v, c) => sum + v * e.dTheta[c], 0);
      expect(0.5 * (e.lambda * e.mu * e.mu - gd)).toBeCloseTo(e.predicted, 9);
    }
    expect(rowTex(trials[0], 'predicted')).toMatch(/= 0\.499$/);
  });
});

describe('trustRegionRows in Chinese', () => {
  afterEach(() => useLanguage('en'));

  it('writes the words between the symbols in Chinese, with the same symbols and numbers, and typesets', () => {
    const english = trustRegionRows(trials[0], trace.options, plain).map((r) => r.tex ?? '');
    useLanguage('zh');
    const chinese = trustRegionRows(trials[0], trace.options, plain).map((r) => r.tex ?? '');
    expect(english.join(' ')).toMatch(/\\text\{lesson: \}.*\\text\{ s\.t\. \}/);
    expect(chinese.join(' ')).toMatch(/\\text\{本课：\}.*\\text\{ 约束 \}/);
    expect(chinese.join(' ')).not.toMatch(/\\text\{[^}]*[a-z]{3,}/);
    const numbers = (tex: string) => tex.match(/\d+(\.\d+)?/g) ?? [];
    chinese.forEach((tex, i) => {
      expect(numbers(tex)).toEqual(numbers(english[i]));
      expect(() => katex.renderToString(tex, { throwOnError: true, strict: 'error' })).not.toThrow();
    });
  });
});
