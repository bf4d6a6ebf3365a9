import { describe, expect, it } from 'vitest';
import { parseLesson, type Lesson } from '../../src/lessons';
import { localizeLesson, readTranslation } from '../../src/lessons/translation';
import { narrationInvariants } from '../../src/lessons/narration-invariants';
import { translationPath } from '../../src/lessons/languages';

const SOURCE = `---
id: demo
title: A demo
summary: Two steps.
order: 1
---

\`\`\`yaml
id: first
title: The arm
scene:
  chain:
    bones: [{ name: shoulder, length: 1 }]
notes: |
  Point at the arm.
\`\`\`

The hand is {{ error }} from $\\tilde{x}$; 12 bones.

---

\`\`\`yaml
id: second
predict:
  question: Which?
  of: event
  choices:
    - { text: This, is: start, correct: true, why: Because. }
    - { text: That, is: ccd-joint, why: No. }
\`\`\`

$$x = f(\\theta)$$
`;

const ZH = `---
id: demo
title: 演示
summary: 两步。
---

\`\`\`yaml
id: first
title: 手臂
notes: |
  指向手臂。
\`\`\`

手离 $\\tilde{x}$ 还有 {{ error }}；共 12 根骨骼。

---

\`\`\`yaml
id: second
predict:
  question: 哪一个？
  choices:
    - { text: 这个, why: 因为。 }
    - { text: 那个, why: 不是。 }
\`\`\`

$$x = f(\\theta)$$
`;

function source(): Lesson {
  const { lesson, issues } = parseLesson(SOURCE, 'lessons/demo.md');
  expect(issues).toEqual([]);
  return lesson!;
}

const messages = (text: string) => readTranslation(text, 'lessons/zh/demo.md', source(), 'zh').issues;

describe('translationPath', () => {
  it('puts a language beside the lesson, in a folder of its name', () => {
    expect(translationPath('lessons/07-ccd.md', 'zh')).toBe('lessons/zh/07-ccd.md');
    expect(translationPath('07-ccd.md', 'zh')).toBe('zh/07-ccd.md');
  });
});

describe('readTranslation', () => {
  it('reads words that match the source step for step', () => {
    const r = readTranslation(ZH, 'lessons/zh/demo.md', source(), 'zh');
    expect(r.issues).toEqual([]);
    expect(r.texts!.title).toBe('演示');
    expect([...r.texts!.steps.keys()]).toEqual(['first', 'second']);
    expect(r.texts!.steps.get('first')!.narration.line).toBe(14);
  });

  it('finds a step out of order, at the line of its id', () => {
    const swapped = ZH.replace('id: first', 'id: second-x');
    expect(messages(swapped)).toEqual([
      expect.objectContaining({ line: 8, message: expect.stringMatching(/step 1 is "first" .*not "second-x"/) }),
    ]);
  });

  it('finds a missing step, and a missing or extra text', () => {
    const oneStep = ZH.slice(0, ZH.indexOf('\n---\n\n```yaml\nid: second'));
    expect(messages(oneStep)[0].message).toMatch(/1 steps, but lessons\/demo.md has 2/);
    expect(messages(ZH.replace('title: 手臂\n', ''))[0].message).toMatch(/^title is missing/);
    expect(messages(ZH.replace('id: second\n', 'id: second\ntitle: 多余\n'))[0].message).toMatch(
      /^title: the source step has none/,
    );
    expect(messages(ZH.replace('    - { text: 那个, why: 不是。 }\n', ''))[0].message).toMatch(
      /1 choices, but the source has 2/,
    );
  });

  it('refuses state in the words: steps are written once, in the source', () => {
    const r = messages(ZH.replace('id: first\n', 'id: first\npose: [10]\n'));
    expect(r[0].message).toMatch(/pose/);
  });

  it("requires the source's live values and formulas, and no number of its own", () => {
    expect(messages(ZH.replace('{{ error }}', '{{ iterations }}'))[0].message).toMatch(
      /lacks the source's \{\{ error \}\}/,
    );
    expect(messages(ZH.replace('$$x = f(\\theta)$$', () => '$$x = g(\\theta)$$')).map((i) => i.message)).toEqual([
      expect.stringMatching(/lacks the source's \$\$x = f\(\\theta\)\$\$/),
      expect.stringMatching(/has \$\$x = g\(\\theta\)\$\$, which the source's/),
    ]);
    expect(messages(ZH.replace('12 根', '13 根'))[0].message).toMatch(/has 13, which the source's/);
  });

  it('finds a wrong lesson id and a missing summary in the front matter', () => {
    expect(messages(ZH.replace('id: demo', 'id: other'))[0].message).toMatch(/"other" is not the lesson's \(demo/);
    expect(messages(ZH.replace('summary: 两步。\n', ''))[0]).toMatchObject({ path: ['summary'], line: 2 });
  });
});

describe('localizeLesson', () => {
  it("puts the words over the source's steps and keeps their state and answers", () => {
    const src = source();
    const texts = readTranslation(ZH, 'lessons/zh/demo.md', src, 'zh').texts!;
    const zh = localizeLesson(src, texts);
    expect(zh.meta.title).toBe('演示');
    expect(zh.meta.order).toBe(1);
    expect(zh.steps[0].title).toBe('手臂');
    expect(zh.steps[0].own.notes).toBe('指向手臂。\n');
    expect(zh.steps[0].state).toBe(src.steps[0].state);
    const p = zh.steps[1].own.predict!;
    expect(p.question).toBe('哪一个？');
    expect(p.choices!.map((c) => [c.text, c.is, c.correct, c.why])).toEqual([
      ['这个', 'start', true, '因为。'],
      ['那个', 'ccd-joint', false, '不是。'],
    ]);
    expect(src.steps[1].own.predict!.question).toBe('Which?');
  });
});

describe('narrationInvariants', () => {
  it('collects live values and formulas outside code, and the numbers of the prose', () => {
    const inv = narrationInvariants('a {{ error }} and $x_1$ then `{{ code }}` 3.5 times\n\n$$y = {{ lambda }}$$');
    expect([...inv.live]).toEqual(['error']);
    expect([...inv.math]).toEqual(['$x_1$', '$$y = {{ lambda }}$$']);
    expect([...inv.numbers]).toEqual(['3.5']);
  });
});
