import { readFileSync } from 'node:fs';
import { afterEach, describe, expect, it } from 'vitest';
import { nodeSandbox } from '../../../src/cli/exercise/node-sandbox';
import { drawCases, type FirstFailure } from '../../../src/exercises/grade';
import { t, useLanguage } from '../../../src/i18n';
import { pageExercises } from '../../../src/ui/exercise/library';
import { checkSubmission } from '../../../src/views/exercise/check';
import { caseMessage, failureSentence } from '../../../src/views/exercise/failure-words';

afterEach(() => useLanguage('en'));

/** Every known mistake of every exercise, graded as the page grades it. */
async function gradedMistakes() {
  const out = [];
  for (const ex of pageExercises()) {
    for (const m of ex.content!.mistakes) {
      const source = readFileSync(`lessons/exercises/${ex.def.id}/${m.file}`, 'utf8');
      out.push({ file: `${ex.def.id}/${m.file}`, grade: (await checkSubmission(ex, source, nodeSandbox)).grade });
    }
  }
  return out;
}

const failure = (partial: Partial<FirstFailure> & { message: string }): FirstFailure => ({
  case: null,
  quantity: null,
  index: null,
  row: null,
  expected: null,
  got: null,
  line: null,
  column: null,
  ...partial,
});

describe('failureSentence', () => {
  it('says in English exactly what the grader says, for every known mistake and every case it fails', async () => {
    for (const { file, grade } of await gradedMistakes()) {
      expect(failureSentence(grade.first!), file).toBe(grade.first!.message);
      for (const r of grade.results) if (r.message) expect(caseMessage(r.message), file).toBe(r.message);
    }
  }, 120_000);

  it('says it in Chinese with the same entry and the same numbers', async () => {
    useLanguage('zh');
    const q = failure({
      quantity: 'Q',
      index: 1,
      row: 0,
      expected: [0.5, 0.866, 0],
      got: [0.866, 0.5, 0],
      message: 'Q_1 row 0: expected (0.5, 0.866, 0), got (0.866, 0.5, 0)',
    });
    expect(failureSentence(q)).toBe('Q_1 第 0 行：应为 (0.5, 0.866, 0)，实际为 (0.866, 0.5, 0)');
    const list = failure({ quantity: 'p', expected: 'a list of 4', got: { x: 1 }, message: 'p: expected …' });
    expect(failureSentence(list)).toBe('p：应为 含 4 项的列表，实际为 一个对象');
    const column = failure({ quantity: 'J', index: 2, expected: [1, 0, 0], got: [0, 1, 0], message: 'J column 2: …' });
    expect(failureSentence({ ...column, message: 'J column 2: expected (1, 0, 0), got (0, 1, 0)' })).toBe(
      'J 的第 2 列：应为 (1, 0, 0)，实际为 (0, 1, 0)',
    );
  });

  it('keeps a JavaScript error as it is inside a Chinese frame', () => {
    useLanguage('zh');
    const thrown = failure({ message: 'line 3:7: TypeError: x is not a function', line: 3, column: 7 });
    expect(failureSentence(thrown)).toBe('第 3 行第 7 列：TypeError: x is not a function');
    const syntax = failure({ message: "line 1: SyntaxError: Unexpected token '{'", line: 1 });
    expect(failureSentence(syntax)).toBe("第 1 行：SyntaxError: Unexpected token '{'");
    const loop = failure({ message: 'stopped after 2.0 s: the function did not return (an endless loop?)' });
    expect(failureSentence(loop)).toBe('2.0 s 后被停止：函数没有返回（是死循环吗？）');
    expect(failureSentence(failure({ message: 'the sandbox did not start' }))).toBe('出错：the sandbox did not start');
  });

  it('puts every known mistake’s sentence and case messages in Chinese', async () => {
    const graded = await gradedMistakes();
    useLanguage('zh');
    for (const { file, grade } of graded) {
      const first = grade.first!;
      const said = failureSentence(first);
      if (first.quantity !== null) {
        expect(said, file).toMatch(/应为 .*，实际为 /);
        expect(said, file).not.toMatch(/\b(expected|got|row|column|frame|entries|list)\b/);
      }
      for (const r of grade.results) if (r.message) expect(caseMessage(r.message), file).toMatch(/[\u4e00-\u9fff]/);
    }
  }, 120_000);
});

describe('caseName', () => {
  it('names every case of every exercise in Chinese', () => {
    useLanguage('zh');
    const untranslated = pageExercises().flatMap((ex) =>
      drawCases(ex.def, ex.data)
        .map((c) => c.name)
        .filter((name) => !/[\u4e00-\u9fff]/.test(t().exercise.caseName(name)))
        .map((name) => `${ex.def.id}: ${name}`),
    );
    expect(untranslated).toEqual([]);
  });
});
