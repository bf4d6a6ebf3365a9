import { afterAll, describe, expect, it } from 'vitest';
import { cpSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { parseExerciseText } from '../../src/exercises/content';
import { verifyExercises } from '../../src/cli/exercise/verify';
import { verifyExerciseWords } from '../../src/cli/exercise/verify-words';

const tmp = mkdtempSync(join(tmpdir(), 'kinelab-exercise-words-'));
afterAll(() => rmSync(tmp, { recursive: true, force: true }));

/** A copy of the course's exercises in a lessons folder of its own; `zh` false leaves out every exercise.zh.md. */
function copyExercises(name: string, zh: boolean): string {
  const root = join(tmp, name, 'lessons', 'exercises');
  cpSync('lessons/exercises', root, {
    recursive: true,
    filter: (src) => zh || !src.endsWith('exercise.zh.md'),
  });
  return root;
}

const lessonIds = new Set(
  readdirSync('lessons/exercises')
    .filter((d) => d !== 'data')
    .map((d) => parseExerciseText(readFileSync(`lessons/exercises/${d}/exercise.md`, 'utf8')).content!.lesson),
);
const english = parseExerciseText(readFileSync('lessons/exercises/gn-step/exercise.md', 'utf8')).content!;

describe('verifyExerciseWords', () => {
  it('reports a missing exercise.zh.md at its path', () => {
    const dir = join(tmp, 'none');
    mkdirSync(dir);
    const file = relative(process.cwd(), join(dir, 'exercise.zh.md'));
    expect(verifyExerciseWords(dir, 'zh', english)).toEqual([
      { file, line: 1, message: `no zh words for the exercise "gn-step": ${file} is missing` },
    ]);
  });

  it('reports a formula the page cannot typeset at its line, as for the English', () => {
    const dir = join(tmp, 'bad-tex');
    mkdirSync(dir);
    const zh = readFileSync('lessons/exercises/gn-step/exercise.zh.md', 'utf8');
    writeFileSync(join(dir, 'exercise.zh.md'), zh.replace('## 提示\n\n', '## 提示\n\n见 $\\notamacro{x}$。'));
    const faults = verifyExerciseWords(dir, 'zh', english);
    const line = zh.split('\n').indexOf('## 提示') + 3;
    expect(faults.map((f) => f.line)).toEqual([line, line]);
    expect(faults[0].message).toMatch(/^hint 1 has \$\\notamacro\{x\}\$, which the English hint 1 has not$/);
    expect(faults[1].message).toMatch(/notamacro/);
  });
});

// Each run grades every exercise's reference and mistakes, some seconds on a busy machine.
describe('verifyExercises', { timeout: 120_000 }, () => {
  it('asks every exercise for its Chinese words once one exercise has them, and reports the missing file', async () => {
    const root = copyExercises('one-missing', true);
    rmSync(join(root, 'two-joint', 'exercise.zh.md'));
    const { faults } = await verifyExercises(root, lessonIds);
    const file = relative(process.cwd(), join(root, 'two-joint', 'exercise.zh.md'));
    expect(faults).toEqual([
      { file, line: 1, message: `no zh words for the exercise "two-joint": ${file} is missing` },
    ]);
  });

  it('asks for them when the lessons folder has a zh/ folder, and not in an English-only folder', async () => {
    const english = copyExercises('english', false);
    expect((await verifyExercises(english, lessonIds)).faults).toEqual([]);
    mkdirSync(join(english, '..', 'zh'));
    const { count, faults } = await verifyExercises(english, lessonIds);
    expect(faults).toHaveLength(count);
    for (const f of faults)
      expect(f.message).toMatch(/^no zh words for the exercise "[a-z0-9-]+": .*exercise\.zh\.md is missing$/);
  });
});
