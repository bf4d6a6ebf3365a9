/**
 * `lesson check`'s part for an exercise's words in another language: the file
 * exercise.<language>.md must be there, read (words.ts), match the English exercise, and
 * typeset its statement and hints as the page will.
 */
import { existsSync, readFileSync, statSync } from 'node:fs';
import { relative } from 'node:path';
import {
  checkExerciseWords,
  exerciseWordsFile,
  locateExerciseWords,
  type ExerciseContent,
  type WordsFault,
} from '../../exercises/content';
import { inspectNarration } from '../../explain/markdown';

/** The faults of the exercise in `dir` in `language`, each at its file and line. */
export function verifyExerciseWords(dir: string, language: string, english: ExerciseContent): WordsFault[] {
  const path = exerciseWordsFile(dir, language);
  const file = relative(process.cwd(), path) || path;
  if (!existsSync(path))
    return [{ file, line: 1, message: `no ${language} words for the exercise "${english.id}": ${file} is missing` }];
  if (!statSync(path).isFile())
    return [{ file, line: 1, message: "this is not a regular file: an exercise's words are a Markdown file" }];
  const { words, fault } = locateExerciseWords(readFileSync(path, 'utf8'));
  if (!words) return [{ file, ...fault! }];
  const faults = checkExerciseWords(words, english, file);
  for (const part of [words.statement, ...words.hints])
    for (const p of inspectNarration(part.text).problems)
      faults.push({ file, line: part.line + p.line, message: p.message });
  return faults;
}
