import { describe, expect, it } from 'vitest';
import { checkLesson, formatIssue, lookupValue, parseLiveRef } from '../../src/lessons';
import { lessonSolver } from '../../src/lessons/solvers';
import { findNumberClaims, isCovered, parseNumber } from '../../src/lessons/claims';
import { narrationToHtml } from '../../src/explain/markdown';
import type { LessonTrace } from '../../src/lessons';

const texts = (md: string) => findNumberClaims(md).map((c) => c.text);

describe('findNumberClaims', () => {
  it('finds the numbers of prose, with their units and lines', () => {
    const claims = findNumberClaims('It converges in 6 iterations.\nThe step is 100.9 rad, a 16° turn, 93 % of them.');
    expect(claims.map((c) => [c.text, c.line, c.unit])).toEqual([
      ['6', 0, ''],
      ['100.9', 1, ''],
      ['16°', 1, 'deg'],
      ['93%', 1, 'percent'],
    ]);
  });

  it('reads scientific forms: 5.2e-10, 2×10⁻⁴, 10⁻⁶, −3, 1,000', () => {
    expect(findNumberClaims('to 5.2e-10, 2×10⁻⁴ and 10⁻⁶, then −3 and 1,000 more').map((c) => c.value)).toEqual([
      5.2e-10, 2e-4, 1e-6, -3, 1000,
    ]);
  });

  it('leaves out names, compounds, labels, years and list markers', () => {
    expect(texts('l_1 and θ2 in 3D, GAMES-105, the 2nd, f(3), a 2-link arm')).toEqual([]);
    expect(texts('step 3, steps 3 and 4, frames 0 to 18, lecture 3, equation 7, joint 2, fig. 11')).toEqual([]);
    expect(texts('Nielsen (1999), Marquardt 1963, in 2004')).toEqual([]);
    expect(texts('1. first\n2) second')).toEqual([]);
  });

  it('leaves out code, live values, link targets and literals marked {{ !n }}', () => {
    expect(texts('`x = 3` and\n```\ny = 4\n```\n{{ error | 3 }} [see](lesson-5.md) and {{ !7 }}')).toEqual([]);
  });

  it('in maths, reads a formula that is only a number and the number after ≈, nothing else', () => {
    expect(texts('$1.0$, $124°$, $10^{-8}$, $x \\approx 2.94$, $y \\sim 3 \\times 10^{-4}$')).toEqual([
      '1.0',
      '124°',
      '10^{-8}',
      '2.94',
      '3 \\times 10^{-4}',
    ]);
    expect(texts('$Q_1 = R_2$, $h = 0.01$, $i = 3$, $x^2 + l_{i-1}$, $$p_{i+1} = p_i + Q_i l_i$$')).toEqual([]);
    expect(texts('$\\lVert x \\rVert \\approx {{ !2.55 }}$ costs $5 and $6')).toEqual(['5', '6']);
  });
});

describe('parseNumber', () => {
  it('gives half a unit of the last printed digit', () => {
    expect(parseNumber('0.12')).toEqual({ value: 0.12, halfUlp: expect.closeTo(0.005, 15) });
    expect(parseNumber('229')?.halfUlp).toBeCloseTo(0.5, 15);
    expect(parseNumber('5.2e-10')?.halfUlp).toBeCloseTo(5e-12, 20);
  });
});

describe('isCovered', () => {
  it('matches a number to its printed precision, degrees against radians, per cent against fractions', () => {
    expect(isCovered({ value: 100.9, halfUlp: 0.05, unit: '' }, [100.885])).toBe(true);
    expect(isCovered({ value: 101, halfUlp: 0.5, unit: '' }, [100.885])).toBe(true);
    expect(isCovered({ value: 100, halfUlp: 0.5, unit: '' }, [100.885])).toBe(false);
    expect(isCovered({ value: 124, halfUlp: 0.5, unit: 'deg' }, [2.1642])).toBe(true);
    expect(isCovered({ value: 93, halfUlp: 0.5, unit: 'percent' }, [0.93])).toBe(true);
  });
});

describe('checkLesson on literal numbers', () => {
  const lesson = (expectYaml: string, narration: string) => `---\nid: t\ntitle: t\nsummary: t\norder: 1\n---\n
\`\`\`yaml
scene: { chain: { bones: [{ name: shoulder, length: 1 }, { name: elbow, length: 1 }], end: hand } }
pose: [10, 20]
target: [1, 1.2, 0]
solver: { kind: gn, maxIterations: 50 }
run: { count: end }
${expectYaml}
\`\`\`

${narration}
`;
  const faults = (e: string, n: string) =>
    checkLesson(lesson(e, n), 't.md', { solvers: lessonSolver }).issues.map(formatIssue);

  it('flags an outcome number no expect asserts, at its line', () => {
    expect(faults('expect: { status: converged }', 'It converges\nin 6 iterations.')).toEqual([
      't.md:18: narration: the number 6 reads as a claim that no expect on this step asserts: ' +
        'write it as a live value, assert it in expect, or mark it {{ !6 }} if it is not a claim ' +
        '(lessons/README.md, "Claims in the narration")',
    ]);
  });

  it('accepts it when the expect asserts it, as a count, a bound or a value', () => {
    expect(faults('expect: { iterations: 6 }', 'It converges in 6 iterations.')).toEqual([]);
    expect(faults('expect: { error: { below: 1e-8 } }', 'The error ends below 1e-8.')).toEqual([]);
    expect(faults('expect: { error: { near: 1.2e-10, tol: 1e-10 } }', 'The error ends at 1e-10.')).toEqual([]);
  });

  it('accepts a restated setting (the target, a bone length, the pose in degrees) and a marked number', () => {
    expect(faults('', 'The target is 1.2 high, the elbow starts at 20°; {{ !6 }} is not a claim.')).toEqual([]);
  });
});

describe('the literal marker {{ !n }}', () => {
  // A stand-in trace: the marker needs no event fields.
  const trace = { kind: 'fk', events: [{ type: 'start' }], summary: {} } as unknown as LessonTrace;

  it('parses to a literal that shows as written', () => {
    const ref = parseLiveRef(' !16 turns ');
    expect(ref).toEqual({ path: ['!', '16 turns'] });
    expect(lookupValue(trace, 0, (ref as { path: string[] }).path)).toEqual({ found: true, value: '16 turns' });
    expect(parseLiveRef('!')).toMatch(/marks nothing/);
  });

  it('renders as the plain number on the page', () => {
    const html = narrationToHtml('a {{ !3 }} b', (ref) => lookupValue(trace, 0, ref.path).value);
    expect(html).toContain('<span class="kl-live" data-live="!3">3</span>');
  });
});
