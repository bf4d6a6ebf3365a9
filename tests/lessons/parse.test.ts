import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { findStep, mergeState, parseLesson, splitLesson, type LessonIssue } from '../../src/lessons';

const valid = readFileSync('tests/lessons/fixtures/valid.md', 'utf8');

describe('splitLesson', () => {
  it("finds the front matter, each step's yaml block and narration with their lines", () => {
    const issues: LessonIssue[] = [];
    const s = splitLesson(valid, 'valid.md', issues);
    expect(issues).toEqual([]);
    expect(s.frontMatter).toEqual({
      text: 'id: valid\ntitle: A valid lesson\nsummary: Used by the tests.\norder: 99',
      line: 2,
    });
    expect(s.steps.map((x) => [x.line, x.yaml?.line, x.narration.line])).toEqual([
      [7, 9, 23],
      [26, 28, 31],
      [40, undefined, 41],
      [44, 46, 54],
    ]);
    expect(s.steps[0].yaml!.text.split('\n')[0]).toBe('id: start');
  });

  it('keeps --- inside a code fence as narration, not a separator', () => {
    const s = splitLesson(valid, 'valid.md', []);
    expect(s.steps[1].narration.text).toContain('---\nnot a separator either');
  });

  it('reads CRLF files and a byte-order mark with the same lines', () => {
    const crlf = `\uFEFF${valid.replace(/\n/g, '\r\n')}`;
    const a = splitLesson(valid, 'a', []);
    const b = splitLesson(crlf, 'b', []);
    expect(b.steps.map((x) => [x.line, x.yaml?.line])).toEqual(a.steps.map((x) => [x.line, x.yaml?.line]));
    expect(b.steps[0].yaml!.text).toBe(a.steps[0].yaml!.text);
  });

  it('treats a yaml fence later in a step as narration', () => {
    const s = splitLesson('---\nid: a\n---\nText first.\n\n```yaml\nrun: {}\n```\n', 'x', []);
    expect(s.steps[0].yaml).toBeUndefined();
    expect(s.steps[0].narration.text).toContain('```yaml');
  });
});

describe('mergeState', () => {
  it('merges mappings, replaces lists and scalars, removes on null', () => {
    const base = {
      solver: { kind: 'lm', lambda0: 0.1, maxIterations: 5 },
      pose: [1, 2, 3],
      target: [1, 0, 0],
      view: { plots: ['error'], formula: 'lm' },
    };
    const patch = { solver: { maxIterations: 9, lambda0: null }, pose: [4], target: null, view: { plots: ['rho'] } };
    expect(mergeState(base, patch)).toEqual({
      solver: { kind: 'lm', maxIterations: 9 },
      pose: [4],
      view: { plots: ['rho'], formula: 'lm' },
    });
  });

  it('replaces a mapping whose kind changes', () => {
    expect(mergeState({ solver: { kind: 'gd', alpha: 0.1, maxIterations: 5 } }, { solver: { kind: 'lm' } })).toEqual({
      solver: { kind: 'lm' },
    });
    expect(mergeState({ solver: { kind: 'lm', tau: 1 } }, { solver: { kind: 'lm' } })).toEqual({
      solver: { kind: 'lm', tau: 1 },
    });
  });

  it('changes neither input and shares no arrays with them', () => {
    const base = { pose: [1, 2], scene: { chain: { bones: [{ length: 1 }] } } };
    const patch = { scene: { chain: { direction: 'Y' } } };
    const before = JSON.stringify([base, patch]);
    const out = mergeState(base, patch) as typeof base;
    expect(JSON.stringify([base, patch])).toBe(before);
    out.pose.push(3);
    out.scene.chain.bones[0].length = 7;
    expect(base.pose).toEqual([1, 2]);
    expect(base.scene.chain.bones[0].length).toBe(1);
  });

  it('drops nulls inside a mapping that replaces a non-mapping', () => {
    expect(mergeState({ a: 1 }, { a: { b: null, c: 2 } })).toEqual({ a: { c: 2 } });
  });
});

describe('parseLesson', () => {
  it('resolves every step to a complete state by inheritance, with defaults', () => {
    const { lesson, issues } = parseLesson(valid, 'valid.md');
    expect(issues).toEqual([]);
    const [s1, s2, s3, s4] = lesson!.steps;
    expect(lesson!.meta).toEqual({ id: 'valid', title: 'A valid lesson', summary: 'Used by the tests.', order: 99 });
    expect(s1.state.run).toEqual({ trace: 'fk', granularity: 'iteration', count: 2 });
    expect(s2.state.run).toEqual({ trace: 'fk', granularity: 'iteration', count: 'end' });
    expect(s2.state.scene).toEqual(s1.state.scene);
    expect(s3.state).toEqual(s2.state);
    expect(s4.state.run.trace).toBe('solve');
    expect(s4.state.solver).toEqual({ kind: 'lm', maxIterations: 50 });
    expect(s1.state.scene!.chain!.bones[0]).toEqual({ length: 1, joint: 'hinge' });
    expect(s1.state.view.camera).toEqual({ preset: 'front' });
    expect(s1.state.lock).toEqual([]);
  });

  it('keeps id, notes, highlight and expect to their own step', () => {
    const { lesson } = parseLesson(valid, 'valid.md');
    expect(lesson!.steps.map((s) => s.id)).toEqual(['start', undefined, undefined, 'solve']);
    expect(lesson!.steps[0].own.expect).toBeDefined();
    expect(lesson!.steps[1].own.expect).toBeUndefined();
  });

  it('knows which step wrote a field and on which line', () => {
    const { lesson } = parseLesson(valid, 'valid.md');
    const s2 = lesson!.steps[1];
    expect(s2.sets(['run', 'count'])).toBe(true);
    expect(s2.sets(['target'])).toBe(false);
    expect(s2.lineOf(['run', 'count'])).toBe(28);
    expect(s2.lineOf(['target'])).toBe(14);
    expect(s2.lineOf(['scene', 'chain', 'bones', 1])).toBe(12);
  });

  it('resolves the steps before a broken step and none after it', () => {
    const text = readFileSync('tests/lessons/fixtures/yaml-syntax.md', 'utf8');
    const { lesson, issues } = parseLesson(text, 'y.md');
    expect(issues).toHaveLength(1);
    expect(lesson!.steps).toHaveLength(1);
    expect(lesson!.resolvedSteps).toBe(1);
  });

  it('gives no lesson when the front matter is broken, with the faults', () => {
    const { lesson, issues } = parseLesson('---\nid: x\n---\ntext\n', 'm.md');
    expect(lesson).toBeUndefined();
    expect(issues.map((i) => i.path.join('.'))).toEqual(['title', 'summary', 'order']);
  });
});

describe('findStep', () => {
  it('finds a step by its number from 1 or by its id', () => {
    const { lesson } = parseLesson(valid, 'valid.md');
    expect(findStep(lesson!, '1')).toBe(0);
    expect(findStep(lesson!, 4)).toBe(3);
    expect(findStep(lesson!, 'solve')).toBe(3);
    expect(findStep(lesson!, '0')).toBe(-1);
    expect(findStep(lesson!, '5')).toBe(-1);
    expect(findStep(lesson!, 'nope')).toBe(-1);
  });
});

describe('parseLesson with broken YAML', () => {
  it('reports only the first syntax error of a block, with a hint for the usual causes', () => {
    const colon = parseLesson(
      '---\nid: a\ntitle: T\nsummary: three steps: bend, align\norder: 1\n---\ntext\n',
      'c.md',
    ).issues;
    expect(colon.map((i) => `${i.line}: ${i.message}`)).toEqual([
      '4: YAML: Nested mappings are not allowed in compact mappings (quote a value that contains ": ")',
    ]);
    const braces = parseLesson(
      '---\nid: a\ntitle: T\nsummary: S\norder: 1\n---\n```yaml\nhighlight:\n  terms: [l_{02}, x]\nview: {}\n```\ntext\n',
      'b.md',
    ).issues;
    expect(braces).toHaveLength(1);
    expect(braces[0].line).toBe(9);
    expect(braces[0].message).toMatch(/quote an item that contains/);
  });
});
