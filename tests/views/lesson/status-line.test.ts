import { afterEach, describe, expect, it } from 'vitest';
import { parseLesson, runStep } from '../../../src/lessons';
import { lessonSolver } from '../../../src/lessons/solvers';
import { useLanguage } from '../../../src/i18n';
import { statusHtml } from '../../../src/views/lesson/status-line';
import { describeStop } from '../../../src/views/lesson/positions';
import { stepAnnouncement } from '../../../src/views/lesson/announce';

afterEach(() => useLanguage('en'));

const header = '---\nid: t\ntitle: T\nsummary: S\norder: 1\n---\n';
const arm = 'scene: { chain: { bones: [{ name: shoulder, length: 1 }, { name: elbow, length: 1 }], end: hand } }';

function runOf(yaml: string) {
  const { lesson, issues } = parseLesson(`${header}\`\`\`yaml\n${yaml}\n\`\`\`\n\ntext\n`, 't.md');
  expect(issues).toEqual([]);
  const step = lesson!.steps[0];
  return { step, run: runStep(step, { solvers: lessonSolver }) };
}

const text = (html: string) => html.replace(/<[^>]+>/g, '');
/** The numbers of a line, as written (1.76e-9, 5). */
const numbers = (line: string) => line.match(/\d[\d.e+\-−×⁰¹²³⁴⁵⁶⁷⁸⁹⁻]*/g);
const lm = `${arm}\npose: [20, 20]\ntarget: [1, 1, 0]\nsolver: { kind: lm }\nrun: { count: end }`;
const fk = `${arm}\npose: [20, 20]\nrun: { trace: fk, count: 1 }`;

describe('statusHtml', () => {
  it('names the method, the error and the outcome in Chinese at the end of a solve, with the same digits', () => {
    const { run } = runOf(lm);
    const end = run.trace.events.length - 1;
    const en = text(statusHtml(run, end));
    useLanguage('zh');
    const zh = text(statusHtml(run, end));
    expect(en).toMatch(/^Levenberg–Marquardt · error \S+ · iteration \d+ · converged$/);
    expect(zh).toMatch(/^列文伯格-马夸尔特法（LM） · 误差 \S+ · 第 \d+ 次迭代 · 已收敛$/);
    // The numbers are the same in both languages.
    expect(numbers(zh)).toEqual(numbers(en));
    expect(numbers(en)).toHaveLength(2);
  });

  it('names the joint FK stands on in Chinese', () => {
    const { run } = runOf(fk);
    expect(text(statusHtml(run, 1))).toBe('FK root to leaf · joint shoulder');
    useLanguage('zh');
    expect(text(statusHtml(run, 1))).toBe('FK 从根到叶 · 肩关节');
  });
});

describe('describeStop', () => {
  it("says the cursor's iteration in Chinese", () => {
    const { run } = runOf(lm);
    useLanguage('zh');
    expect(describeStop(run.trace, 1)).toMatch(/第 1 次迭代$/);
  });
});

describe('stepAnnouncement', () => {
  it('announces the step and the cursor in Chinese for the screen reader', () => {
    const { step, run } = runOf(lm);
    useLanguage('zh');
    const said = stepAnnouncement(step, 3, run.trace.events, 0);
    expect(said).toMatch(/^第 1 步，共 3 步：。开始：误差 [0-9.]+（事件 0 \/ \d+）$/);
    useLanguage('en');
    expect(stepAnnouncement(step, 3, run.trace.events, 0)).toMatch(
      /^Step 1 of 3: \. start: error [0-9.]+ \(event 0 of \d+\)$/,
    );
  });
});
