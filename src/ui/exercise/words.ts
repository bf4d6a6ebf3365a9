/**
 * An exercise's words in another language, from lessons/exercises/<id>/exercise.<lang>.md: the same
 * YAML front matter as exercise.md (its `title` is the translated title; id, lesson and the mistakes
 * stay the English file's), the statement, and one `## 提示` section per hint. Only the words are
 * read here; the grader and the links keep reading exercise.md.
 *
 *   ---
 *   id: fk-chain
 *   title: 关节链的正向运动学
 *   lesson: fk-chain
 *   ---
 *   题目……
 *   ## 提示
 *   第一条提示……
 */
import { parse as parseYaml } from 'yaml';

export interface ExerciseWords {
  readonly title: string;
  readonly statement: string;
  readonly hints: string[];
}

const HINT = /^## (?:提示|Hint)[ \t]*$/m;

/** The words of one translated exercise file; throws an Error with `file:line: message` when it is malformed. */
export function readExerciseWords(text: string, file: string): ExerciseWords {
  const m = /^---\r?\n([\s\S]*?)\r?\n---[ \t]*(?:\r?\n|$)/.exec(text);
  if (!m) throw new Error(`${file}:1: the file must start with YAML front matter between two --- lines`);
  let data: unknown;
  try {
    data = parseYaml(m[1]);
  } catch (err) {
    throw new Error(`${file}:2: front matter: ${(err as Error).message.split('\n')[0]}`, { cause: err });
  }
  const title = (data as { title?: unknown } | null)?.title;
  if (typeof title !== 'string' || !title.trim()) throw new Error(`${file}:2: front matter: title: a title is needed`);
  const bodyLine = m[0].split('\n').length;
  const body = text.slice(m[0].length);
  const [statement, ...hints] = body.split(HINT).map((s) => s.trim());
  if (!statement) throw new Error(`${file}:${bodyLine}: the statement is empty`);
  if (hints.length === 0) throw new Error(`${file}:${bodyLine}: at least one "## 提示" section is needed`);
  const empty = hints.findIndex((h) => !h);
  if (empty >= 0) {
    const line = lineOfHint(text, empty);
    throw new Error(`${file}:${line}: this "## 提示" section is empty`);
  }
  return { title: title.trim(), statement, hints };
}

/** The line (1-based) of the k-th hint heading. */
function lineOfHint(text: string, k: number): number {
  const lines = text.split('\n');
  let seen = -1;
  for (let i = 0; i < lines.length; i++) if (HINT.test(lines[i]) && ++seen === k) return i + 1;
  return 1;
}
