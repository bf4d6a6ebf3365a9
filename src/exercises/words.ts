/**
 * An exercise's words in another language, kept beside its exercise.md as
 * exercise.<language>.md: front matter with only `title`, then the statement, then one
 * `## 提示` section per hint of the English, in the same order. The id, the lesson and the
 * known mistakes are written once, in English (the mistakes' `why` is for authors and the
 * CLI, which stays English).
 *
 *   ---
 *   title: 链的正向运动学
 *   ---
 *   题目…
 *   ## 提示
 *   第一条提示…
 *
 * `checkExerciseWords` holds them to the English: the same number of hints, every part
 * with the English part's formulas and no other (narration-invariants.ts), and the same
 * fenced code blocks (the function's signature), each fault at its line.
 */
import { parse as parseYaml } from 'yaml';
import { z } from 'zod';
import { compareInvariants, narrationInvariants } from '../lessons/narration-invariants';
import { closesFence, fenceOpening } from '../lessons/source';
import type { ExerciseContent } from './content';

export interface ExerciseWords {
  readonly title: string;
  readonly statement: string;
  readonly hints: string[];
}

/** A part of the words and the 1-based line of the file it starts on. */
export interface WordsPart {
  readonly text: string;
  readonly line: number;
}

export interface LocatedWords {
  readonly title: string;
  readonly titleLine: number;
  readonly statement: WordsPart;
  readonly hints: WordsPart[];
}

export interface WordsFault {
  readonly file: string;
  readonly line: number;
  readonly message: string;
}

/** The heading of a hint in the other languages' files (the English one is `## Hint`). */
export const HINT_HEADING = '## 提示';
const HINT = /^## 提示[ \t]*$/;
const ENGLISH_HINT = /^## Hint[ \t]*$/;

const frontMatter = z.object({ title: z.string().trim().min(1) }).strict();

/** lessons/exercises/fk-chain + zh → lessons/exercises/fk-chain/exercise.zh.md */
export function exerciseWordsFile(dir: string, language: string): string {
  return `${dir}/exercise.${language}.md`;
}

/** The words of one exercise.<language>.md with the line each part starts on, or the first fault. */
export function locateExerciseWords(text: string): { words?: LocatedWords; fault?: { line: number; message: string } } {
  const lines = text.replace(/\r\n?/g, '\n').split('\n');
  const fail = (line: number, message: string) => ({ fault: { line, message } });
  if (lines[0]?.trim() !== '---') return fail(1, 'the file must start with front matter between two --- lines');
  const close = lines.findIndex((l, i) => i > 0 && l.trim() === '---');
  if (close < 0) return fail(1, 'the front matter has no closing --- line');
  let data: unknown;
  try {
    data = parseYaml(lines.slice(1, close).join('\n'));
  } catch (err) {
    // The YAML's own line 1 is the file's line 2, below the opening ---.
    const at = (err as { linePos?: { line: number }[] }).linePos?.[0]?.line ?? 1;
    return fail(
      at + 1,
      `front matter: ${(err as Error).message.split('\n')[0].replace(/ at line \d+, column \d+:?$/, '')}`,
    );
  }
  const parsed = frontMatter.safeParse(data ?? {});
  if (!parsed.success) {
    const unknown = parsed.error.issues.find((i) => i.code === 'unrecognized_keys');
    const keys = unknown?.keys ?? [];
    if (keys.length) {
      const at = lines.findIndex((l, i) => i > 0 && i < close && l.startsWith(`${keys[0]}:`));
      return fail(
        at < 0 ? 2 : at + 1,
        `front matter: ${keys.join(', ')}: only title belongs here; id, lesson and mistakes are written once, ` +
          'in exercise.md',
      );
    }
    const titleAt = lines.findIndex((l, i) => i > 0 && i < close && l.startsWith('title:'));
    const has = typeof data === 'object' && data !== null && 'title' in data;
    return fail(
      titleAt < 0 ? 2 : titleAt + 1,
      has ? 'front matter: title: a non-empty text' : 'front matter: title is missing',
    );
  }
  const parts: { start: number; body: string[] }[] = [{ start: close + 2, body: [] }];
  let fence: string | undefined;
  for (let i = close + 1; i < lines.length; i++) {
    const l = lines[i];
    if (fence) {
      if (closesFence(l, fence)) fence = undefined;
    } else if ((fence = fenceOpening(l))) {
      // The fence's own line is the part's text.
    } else if (HINT.test(l)) {
      parts.push({ start: i + 2, body: [] });
      continue;
    } else if (ENGLISH_HINT.test(l)) return fail(i + 1, `a hint is headed "${HINT_HEADING}" here, not "## Hint"`);
    parts.at(-1)!.body.push(l);
  }
  if (fence) return fail(lines.length, `the code block opened with ${fence} is never closed`);
  const located = parts.map(({ start, body }) => {
    // The part starts at its first line with text, so that a fault's line is the line it is on.
    const skip = body.findIndex((l) => l.trim() !== '');
    return { text: body.join('\n').trim(), line: start + Math.max(skip, 0) };
  });
  const [statement, ...hints] = located;
  if (!statement.text) return fail(statement.line, 'the statement is empty');
  if (hints.length === 0) return fail(lines.length, `at least one "${HINT_HEADING}" section is needed`);
  const empty = hints.find((h) => !h.text);
  if (empty) return fail(empty.line - 1, `this "${HINT_HEADING}" section is empty`);
  const titleLine = lines.findIndex((l, i) => i > 0 && i < close && l.startsWith('title:')) + 1 || 2;
  return { words: { title: parsed.data.title, titleLine, statement, hints } };
}

/** The words of one exercise.<language>.md; a bad file throws an Error "file:line: message". */
export function readExerciseWords(text: string, file: string): ExerciseWords {
  const { words, fault } = locateExerciseWords(text);
  if (!words) throw new Error(`${file}:${fault!.line}: ${fault!.message}`);
  return { title: words.title, statement: words.statement.text, hints: words.hints.map((h) => h.text) };
}

/** The fenced code blocks of a Markdown text, each as written (fences included). */
export function fencedBlocks(markdown: string): string[] {
  const out: string[] = [];
  let fence: string | undefined;
  let block: string[] = [];
  for (const l of markdown.split('\n')) {
    if (fence) {
      block.push(l);
      if (closesFence(l, fence)) {
        out.push(block.join('\n'));
        fence = undefined;
      }
    } else {
      fence = fenceOpening(l);
      if (fence) block = [l];
    }
  }
  return out;
}

/**
 * The faults of `words` (read from `file`) against the English exercise: the hint count,
 * and in the statement and every hint the English part's formulas, no formula or number it
 * lacks, and its fenced code blocks unchanged, in order. A title with a number the English
 * title lacks is a fault too.
 */
export function checkExerciseWords(words: LocatedWords, english: ExerciseContent, file: string): WordsFault[] {
  const faults: WordsFault[] = [];
  const fault = (line: number, message: string) => faults.push({ file, line, message });
  const titleNumbers = (s: string): string[] => s.match(/\d+(?:\.\d+)?/g) ?? [];
  for (const n of titleNumbers(words.title))
    if (!titleNumbers(english.title).includes(n))
      fault(words.titleLine, `the title has ${n}, which the English title has not`);
  if (words.hints.length !== english.hints.length)
    fault(
      (words.hints[english.hints.length] ?? words.hints.at(-1) ?? words.statement).line,
      `${words.hints.length} "${HINT_HEADING}" sections, but exercise.md has ${english.hints.length} hints: ` +
        'one per English hint, in the same order',
    );
  const pairs: [string, string, WordsPart, string][] = [
    ['the statement', 'the English statement', words.statement, english.statement],
  ];
  words.hints.forEach((h, i) => {
    if (i < english.hints.length) pairs.push([`hint ${i + 1}`, `the English hint ${i + 1}`, h, english.hints[i]]);
  });
  for (const [name, theEnglish, part, source] of pairs) {
    const lineOf = (s: string) => {
      const at = part.text.indexOf(s);
      return part.line + (at < 0 ? 0 : (part.text.slice(0, at).match(/\n/g)?.length ?? 0));
    };
    const { missing, extra } = compareInvariants(narrationInvariants(source), narrationInvariants(part.text), source);
    if (missing.length) fault(part.line, `${name} lacks ${missing.join(', ')}, which ${theEnglish} has`);
    for (const e of extra) fault(lineOf(e), `${name} has ${e}, which ${theEnglish} has not`);
    const want = fencedBlocks(source);
    const got = fencedBlocks(part.text);
    if (want.length !== got.length)
      fault(part.line, `${name} has ${got.length} code blocks, but ${theEnglish} has ${want.length}`);
    else
      want.forEach((w, i) => {
        if (got[i] !== w)
          fault(lineOf(got[i]), `${name}: code block ${i + 1} differs from ${theEnglish}'s: copy it unchanged`);
      });
  }
  return faults;
}
