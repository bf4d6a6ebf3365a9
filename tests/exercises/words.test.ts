import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import {
  checkExerciseWords,
  locateExerciseWords,
  parseExerciseText,
  readExerciseWords,
  type ExerciseContent,
} from '../../src/exercises/content';

const english = (id: string): ExerciseContent =>
  parseExerciseText(readFileSync(`lessons/exercises/${id}/exercise.md`, 'utf8')).content!;

const GOOD = [
  '---',
  'title: 由朝向求局部旋转',
  '---',
  '把 $Q_i = Q_{i-1} R_i$ 反解出来：',
  '',
  '```js',
  'export default function localRotations(orientations)',
  '```',
  '',
  '## 提示',
  '',
  '左乘 $Q_{i-1}^{\\mathsf T}$。',
  '',
  '## 提示',
  '',
  '第二条提示，9 个数。',
  '',
].join('\n');

/** The faults of `text` against `en`, as "line: message". */
function faultsOf(text: string, en: ExerciseContent): string[] {
  const { words, fault } = locateExerciseWords(text);
  if (!words) return [`${fault!.line}: ${fault!.message}`];
  return checkExerciseWords(words, en, 'x.zh.md').map((f) => `${f.line}: ${f.message}`);
}

describe('readExerciseWords', () => {
  it('reads the title, the statement and one hint per ## 提示 section, in order', () => {
    expect(readExerciseWords(GOOD, 'a/exercise.zh.md')).toEqual({
      title: '由朝向求局部旋转',
      statement:
        '把 $Q_i = Q_{i-1} R_i$ 反解出来：\n\n```js\nexport default function localRotations(orientations)\n```',
      hints: ['左乘 $Q_{i-1}^{\\mathsf T}$。', '第二条提示，9 个数。'],
    });
  });

  it('keeps a ## 提示 line inside a fenced code block in its part', () => {
    const text = GOOD.replace('export default', '## 提示\nexport default');
    expect(readExerciseWords(text, 'f').hints).toHaveLength(2);
  });

  it('reads every Chinese exercise of the course', () => {
    for (const id of ['fk-chain', 'lm-step', 'ik-fixed-foot']) {
      const w = readExerciseWords(readFileSync(`lessons/exercises/${id}/exercise.zh.md`, 'utf8'), id);
      expect(w.hints).toHaveLength(english(id).hints.length);
    }
  });

  it('throws file:line: for a file without front matter', () => {
    expect(() => readExerciseWords('把 $Q$ 反解出来\n## 提示\n提示', 'a/exercise.zh.md')).toThrow(
      /^a\/exercise\.zh\.md:1: the file must start with front matter/,
    );
  });

  it('throws at the line of a missing or empty title', () => {
    expect(() => readExerciseWords(GOOD.replace('title: 由朝向求局部旋转', 'name: x'), 'f')).toThrow(
      /^f:2: front matter: name: only title belongs here/,
    );
    expect(() => readExerciseWords(GOOD.replace('title: 由朝向求局部旋转', '# none'), 'f')).toThrow(
      /^f:2: front matter: title is missing/,
    );
    expect(() => readExerciseWords(GOOD.replace('由朝向求局部旋转', '""'), 'f')).toThrow(
      /^f:2: front matter: title: a non-empty text/,
    );
  });

  it('throws at the line of bad YAML in the front matter', () => {
    expect(() => readExerciseWords(GOOD.replace('title: 由朝向求局部旋转', 'title: a\ntitle: b'), 'f')).toThrow(
      /^f:3: front matter: Map keys must be unique$/,
    );
  });

  it('refuses the fields written once in English, at their line', () => {
    const text = GOOD.replace('title: 由朝向求局部旋转', 'title: 由朝向求局部旋转\nlesson: rotations-orientations');
    expect(() => readExerciseWords(text, 'f')).toThrow(/^f:3: front matter: lesson: only title belongs here/);
  });

  it('throws for an empty statement, no hint, an empty hint and an English hint heading', () => {
    expect(() => readExerciseWords('---\ntitle: t\n---\n\n## 提示\nh', 'f')).toThrow(/^f:4: the statement is empty/);
    expect(() => readExerciseWords('---\ntitle: t\n---\n题目\n', 'f')).toThrow(/^f:5: at least one "## 提示"/);
    expect(() => readExerciseWords(GOOD.replace('第二条提示，9 个数。', ''), 'f')).toThrow(
      /^f:14: this "## 提示" section is empty/,
    );
    expect(() => readExerciseWords(GOOD.replace(/## 提示\n\n第二/, '## Hint\n\n第二'), 'f')).toThrow(
      /^f:14: a hint is headed "## 提示" here, not "## Hint"/,
    );
  });
});

describe('checkExerciseWords', () => {
  const en = english('relative-rotation');
  const zh = readFileSync('lessons/exercises/relative-rotation/exercise.zh.md', 'utf8');

  it('finds no fault in a translation with the English formulas, numbers and code', () => {
    expect(faultsOf(zh, en)).toEqual([]);
  });

  it('reports a hint missing at the last hint, with both counts', () => {
    const cut = zh.slice(0, zh.lastIndexOf('## 提示'));
    const faults = faultsOf(cut, en);
    expect(faults).toHaveLength(1);
    expect(faults[0]).toMatch(/^2\d: 1 "## 提示" sections, but exercise.md has 2 hints/);
  });

  it('reports a changed formula twice: the English one missing, the new one at its line', () => {
    const lines = zh.split('\n');
    const at = lines.findIndex((l) => l.includes('$$R_0 = Q_0'));
    lines[at] = lines[at].replace('(i \\ge 1)', '(i \\ge 2)');
    const faults = faultsOf(lines.join('\n'), en);
    expect(faults).toHaveLength(2);
    expect(faults[0]).toMatch(
      /^\d+: the statement lacks \$\$R_0 = Q_0, .*\(i \\ge 1\),\$\$, which the English statement has$/,
    );
    expect(faults[1]).toMatch(new RegExp(`^${at + 1}: the statement has \\$\\$R_0 .*\\(i \\\\ge 2\\),\\$\\$, which`));
  });

  it('reports a number the English part does not write, and a number in the title', () => {
    const faults = faultsOf(
      zh.replace('由朝向求局部旋转', '由 4 个朝向求局部旋转').replace('哪一侧。', '哪一侧，共 17 次。'),
      en,
    );
    expect(faults).toEqual([
      '2: the title has 4, which the English title has not',
      expect.stringMatching(/^2\d: hint 1 has 17, which the English hint 1 has not$/),
    ]);
  });

  it('reports a code block changed or left out', () => {
    const changed = zh.replace('localRotations(orientations)', 'localRotations(qs)');
    expect(faultsOf(changed, en)).toEqual([
      expect.stringMatching(/^\d+: the statement: code block 1 differs from the English statement's: copy it/),
    ]);
    const dropped = zh.replace(/```js\n[^`]*```\n/, '');
    expect(faultsOf(dropped, en)).toEqual([
      expect.stringMatching(/^4: the statement has 0 code blocks, but the English statement has 1$/),
    ]);
  });
});
