import { describe, expect, it } from 'vitest';
import { parseDocument } from 'yaml';
import { aliasFault, MAX_YAML_DEPTH, MAX_YAML_VALUES, tooDeep } from '../../src/lessons/yaml-limits';
import { lessonTooLarge, MAX_LESSON_BYTES, MAX_LESSON_MATH_CHARS, MAX_STEPS } from '../../src/lessons/limits';
import { parseLesson, splitLesson, type LessonIssue } from '../../src/lessons';
import { inspectNarration } from '../../src/explain/markdown';

const FRONT = '---\nid: t\ntitle: T\nsummary: S\norder: 1\n---\n\n';

describe('tooDeep', () => {
  it('lets MAX_YAML_DEPTH levels through and refuses one more, at the collection that passes it', () => {
    const nest = (d: number) => `a: ${'{a: '.repeat(d - 1)}1${'}'.repeat(d - 1)}`;
    expect(tooDeep(nest(MAX_YAML_DEPTH))).toBeUndefined();
    const fault = tooDeep(`x: 1\n${nest(MAX_YAML_DEPTH + 1)}`);
    expect(fault?.message).toBe('nested more than 64 levels deep (the limit for a lesson)');
    expect(fault?.offset).toBeGreaterThan(5);
  });

  it('counts block mappings and sequences as well as flow ones, without recursing (100,000 levels)', () => {
    const block = Array.from({ length: 80 }, (_, i) => `${'  '.repeat(i)}a:`).join('\n') + `\n${'  '.repeat(80)}b: 1`;
    expect(tooDeep(block)?.message).toMatch(/^nested more than 64/);
    expect(tooDeep(`${'['.repeat(100_000)}${']'.repeat(100_000)}`)?.offset).toBe(MAX_YAML_DEPTH);
  });
});

describe('aliasFault', () => {
  it('accepts a few aliases', () => {
    expect(aliasFault(parseDocument('a: &p [1, 2, 3]\nb: *p\nc: *p'))).toBeUndefined();
  });

  it('refuses a billion laughs at the alias where the expansion passes MAX_YAML_VALUES', () => {
    const lines = ['a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]'];
    for (let i = 1; i < 9; i++)
      lines.push(
        `a${i}: &a${i} [${Array(9)
          .fill(`*a${i - 1}`)
          .join(', ')}]`,
      );
    const text = lines.join('\n');
    const fault = aliasFault(parseDocument(text));
    expect(fault?.message).toContain(`more than ${MAX_YAML_VALUES} values`);
    // 9^5 > 10,000 ≥ 9^4: the fifth level (line 5, a4) is where it passes.
    expect(text.slice(0, fault!.offset).split('\n').length).toBe(5);
  });

  it('refuses an alias inside the value it names', () => {
    expect(aliasFault(parseDocument('notes: &x [1, *x]'))?.message).toBe(
      'alias *x is inside the value it names (a cycle)',
    );
  });
});

describe('splitLesson limits', () => {
  const split = (text: string) => {
    const issues: LessonIssue[] = [];
    const source = splitLesson(text, 'f.md', issues);
    return { source, issues: issues.map((i) => `${i.line}: ${i.message}`) };
  };

  it('refuses a file over MAX_LESSON_BYTES counted in UTF-8 bytes', () => {
    expect(lessonTooLarge('a'.repeat(MAX_LESSON_BYTES))).toBe(false);
    expect(lessonTooLarge('é'.repeat(MAX_LESSON_BYTES / 2 + 1))).toBe(true);
    expect(split(FRONT + 'x'.repeat(MAX_LESSON_BYTES)).issues).toEqual([
      '1: the file is larger than the limit of 262144 bytes (256 KiB) for a lesson',
    ]);
  });

  it('refuses step MAX_STEPS + 1 at its separator and keeps the first MAX_STEPS', () => {
    const r = split(FRONT + Array.from({ length: 150 }, (_, i) => `step ${i + 1}`).join('\n---\n'));
    expect(r.source.steps).toHaveLength(MAX_STEPS);
    expect(r.issues).toEqual([
      `${7 + 2 * MAX_STEPS}: a lesson has at most 100 steps (the limit), ` +
        'and step 101 starts here: split the lesson in two',
    ]);
  });

  it('refuses a narration over 16,000 characters at its first line and drops it', () => {
    const r = split(`${FRONT}ok\n---\n${'word '.repeat(4000)}`);
    expect(r.issues).toEqual([
      '10: step 2: the narration is 19999 characters, over the limit of 16000 for a step: split the step',
    ]);
    expect(r.source.steps[1].narration.text).toBe('');
  });

  it('puts parseLesson faults for oversize input at their lines, so the page shows the same', () => {
    expect(parseLesson(FRONT + 'x'.repeat(MAX_LESSON_BYTES), 'f.md').issues[0].line).toBe(1);
  });
});

describe('inspectNarration limits', () => {
  it('refuses a formula over 2,000 characters without typesetting it', () => {
    const r = inspectNarration(`$$\n${'x+'.repeat(100_000)}x\n$$`, { left: MAX_LESSON_MATH_CHARS });
    expect(r.problems).toEqual([
      { line: 0, message: 'maths: the formula is 200003 characters, over the limit of 2000: split it' },
    ]);
  });

  it('stops typesetting where the lesson passes its maths budget, and says so once', () => {
    const budget = { left: MAX_LESSON_MATH_CHARS };
    const formula = `$$${'x+'.repeat(900)}x$$`;
    const first = inspectNarration(Array(4).fill(formula).join('\n\n'), budget);
    expect(first.problems).toEqual([]);
    const second = inspectNarration(Array(6).fill(formula).join('\n\n'), budget);
    expect(second.problems).toEqual([
      {
        line: 0,
        message:
          "maths: the lesson's formulas pass the limit of 8000 characters in all here: " +
          'shorten them or split the lesson',
      },
    ]);
    expect(budget.left).toBeLessThan(0);
  });
});
