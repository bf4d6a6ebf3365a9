/**
 * `lesson check`'s part for exercises: every exercise of the catalog has its folder, its
 * words parse, its starter is a module the grader accepts, its reference solution passes
 * every case, and each known mistake fails with the first failure the exercise says it
 * should. So a change to a case, a tolerance or the grader that would pass a wrong answer
 * (or fail a right one) fails `npm test`.
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { EXERCISES } from '../../exercises/catalog';
import { parseExerciseText } from '../../exercises/content';
import { drawCases, gradeSubmission } from '../../exercises/grade';
import { moduleToScript } from '../../exercises/module-source';
import { inspectNarration } from '../../explain/markdown';
import { nodeSandbox } from './node-sandbox';
import { exerciseData } from './library';
import { TRANSLATED } from '../../lessons/languages';
import { folderLanguages } from '../commands/lesson-check-translations';
import { verifyExerciseWords } from './verify-words';

export interface ExerciseFault {
  readonly file: string;
  readonly line: number;
  readonly message: string;
}

/**
 * The languages besides English the exercises are written in: those of the lessons folder
 * (a lessons/<language>/ folder, as for the lessons), and any of which one exercise has its words.
 */
function exerciseLanguages(root: string, folders: readonly string[]): string[] {
  // root is lessons/exercises, a name inside the lessons folder, as a lesson file is.
  const fromLessons: string[] = folderLanguages(root);
  return TRANSLATED.filter(
    (l) => fromLessons.includes(l) || folders.some((name) => existsSync(join(root, name, `exercise.${l}.md`))),
  );
}

/** Checks every exercise below `root` (lessons/exercises); `lessonIds` are the lessons an exercise may name. */
export async function verifyExercises(
  root: string,
  lessonIds: ReadonlySet<string>,
): Promise<{ count: number; faults: ExerciseFault[] }> {
  const faults: ExerciseFault[] = [];
  const rel = (f: string) => relative(process.cwd(), f) || f;
  const fault = (file: string, line: number, message: string) => faults.push({ file: rel(file), line, message });
  const folders = existsSync(root)
    ? readdirSync(root, { withFileTypes: true })
        // data/ holds the files the exercises read, not an exercise.
        .filter((d) => d.isDirectory() && d.name !== 'data')
        .map((d) => d.name)
    : [];
  // data/ holds the files the fixed cases read; every other folder is an exercise.
  for (const name of folders)
    if (name !== 'data' && !EXERCISES.some((e) => e.id === name))
      fault(join(root, name), 1, `no exercise "${name}" in src/exercises/catalog.ts`);

  const languages = exerciseLanguages(root, folders);

  // One exercise at a time, its files in turn: a sandbox's time limit is wall-clock time, which
  // many sandboxes at once on a busy machine would eat into.
  for (const def of EXERCISES)
    await (async () => {
      const dir = join(root, def.id);
      const mdFile = join(dir, 'exercise.md');
      if (!existsSync(mdFile)) return fault(mdFile, 1, `the exercise "${def.id}" has no exercise.md`);
      const { content, faults: found } = parseExerciseText(readFileSync(mdFile, 'utf8'));
      for (const f of found) {
        const m = /^(\d+): (.*)$/.exec(f);
        fault(mdFile, m ? Number(m[1]) : 1, m ? m[2] : f);
      }
      if (!content) return;
      if (content.id !== def.id) fault(mdFile, 2, `id is "${content.id}", but the folder is ${def.id}`);
      if (!lessonIds.has(content.lesson)) fault(mdFile, 2, `lesson: no lesson with the id "${content.lesson}"`);
      // The statement and the hints are typeset as the page will: a formula KaTeX refuses is a fault at its line.
      const text = readFileSync(mdFile, 'utf8');
      for (const part of [content.statement, ...content.hints]) {
        const first = text.slice(0, text.indexOf(part)).split('\n').length;
        for (const p of inspectNarration(part).problems) fault(mdFile, first + p.line, p.message);
      }
      for (const language of languages)
        for (const f of verifyExerciseWords(dir, language, content)) fault(f.file, f.line, f.message);
      const read = (file: string): string | undefined => {
        const path = join(dir, file);
        if (!existsSync(path)) return void fault(path, 1, `missing: ${def.id} needs ${file}`);
        return readFileSync(path, 'utf8');
      };
      const starter = read('starter.js');
      if (starter !== undefined) {
        const s = moduleToScript(starter);
        if (!s.ok) fault(join(dir, 'starter.js'), s.line, s.message);
        else if (!starter.includes(def.signature.replace(/\s*\{$/, '')))
          fault(join(dir, 'starter.js'), 1, `the starter must begin the function with "${def.signature}"`);
      }
      let cases;
      try {
        cases = drawCases(def, exerciseData(def, root));
      } catch (err) {
        return fault(mdFile, 1, (err as Error).message);
      }
      const reference = read('reference.js');
      if (reference !== undefined) {
        const g = await gradeSubmission(def, 'reference.js', reference, cases, nodeSandbox);
        if (!g.passed)
          fault(
            join(dir, 'reference.js'),
            g.first?.line ?? 1,
            `the reference fails ${g.failed} of ${g.cases} cases; first: ${g.first?.case}: ${g.first?.message}`,
          );
      }
      for (const m of content.mistakes) {
        const source = read(m.file);
        if (source === undefined) continue;
        const g = await gradeSubmission(def, m.file, source, cases, nodeSandbox);
        const f = g.first;
        const want = `${m.first.quantity}${m.first.index === null ? '' : `_${m.first.index}`}${m.first.row === undefined ? '' : ` row ${m.first.row}`}`;
        if (g.passed)
          fault(
            join(dir, m.file),
            1,
            `this known mistake (${m.why}) passes every case: the cases cannot tell it from the answer`,
          );
        else if (
          f?.quantity !== m.first.quantity ||
          f.index !== m.first.index ||
          (m.first.row !== undefined && f.row !== m.first.row)
        )
          fault(join(dir, m.file), 1, `expected its first failure at ${want}, but it is: ${f?.case}: ${f?.message}`);
      }
    })();
  faults.sort((a, b) => a.file.localeCompare(b.file) || a.line - b.line);
  return { count: EXERCISES.length, faults };
}
