/**
 * An exercise's words and code, as kept in lessons/exercises/<id>/: `exercise.md` (YAML
 * front matter, then the statement in Markdown, then one `## Hint` section per hint, shown
 * one at a time), `starter.js`, `reference.js`, and the known mistakes the front matter
 * lists, each with the first failure it must produce.
 *
 *   ---
 *   id: fk-chain
 *   title: Forward kinematics of a chain
 *   lesson: fk-chain
 *   mistakes:
 *     - file: mistakes/r-q-order.js
 *       why: Q_i = R_i Q_{i-1}, the product in the wrong order
 *       first: { quantity: Q, index: 1 }
 *   ---
 *   Statement…
 *   ## Hint
 *   First hint…
 */
import { parse as parseYaml } from 'yaml';
import { z } from 'zod';

export interface Mistake {
  readonly file: string;
  readonly why: string;
  /** The first failure it must produce: the quantity's symbol and its index (and a matrix's row). */
  readonly first: { readonly quantity: string; readonly index: number | null; readonly row?: number };
}

export interface ExerciseContent {
  readonly id: string;
  readonly title: string;
  /** The lesson it belongs to (its id), for the links between them. */
  readonly lesson: string;
  readonly statement: string;
  readonly hints: readonly string[];
  readonly mistakes: readonly Mistake[];
}

const frontMatter = z
  .object({
    id: z.string().regex(/^[a-z0-9]+(-[a-z0-9]+)*$/, 'lowercase letters, digits and hyphens'),
    title: z.string().min(1),
    lesson: z.string().min(1),
    mistakes: z
      .array(
        z
          .object({
            file: z.string().regex(/^mistakes\/[a-z0-9-]+\.js$/, 'a file mistakes/<name>.js'),
            why: z.string().min(1),
            first: z
              .object({
                quantity: z.string().min(1),
                index: z.number().int().nonnegative().nullable(),
                row: z.number().int().min(0).max(2).optional(),
              })
              .strict(),
          })
          .strict(),
      )
      .min(2, 'at least two known mistakes'),
  })
  .strict();

const HINT = /^## Hint[ \t]*$/m;

/** The content of one exercise.md, or the faults that keep it from being read ("line: message"). */
export function parseExerciseText(text: string): { content?: ExerciseContent; faults: string[] } {
  const m = /^---\r?\n([\s\S]*?)\r?\n---[ \t]*(?:\r?\n|$)/.exec(text);
  if (!m) return { faults: ['1: the file must start with YAML front matter between two --- lines'] };
  let data: unknown;
  try {
    data = parseYaml(m[1]);
  } catch (err) {
    return { faults: [`2: front matter: ${(err as Error).message.split('\n')[0]}`] };
  }
  const parsed = frontMatter.safeParse(data);
  if (!parsed.success)
    return { faults: parsed.error.issues.map((i) => `2: front matter: ${i.path.join('.') || '(top)'}: ${i.message}`) };
  const body = text.slice(m[0].length);
  const [statement, ...hints] = body.split(HINT).map((s) => s.trim());
  const faults: string[] = [];
  if (!statement) faults.push(`${text.slice(0, m[0].length).split('\n').length}: the statement is empty`);
  if (hints.length === 0) faults.push('at least one "## Hint" section is needed');
  if (hints.some((h) => !h)) faults.push('a "## Hint" section is empty');
  const f = parsed.data;
  const content: ExerciseContent = {
    id: f.id,
    title: f.title,
    lesson: f.lesson,
    statement,
    hints,
    mistakes: f.mistakes.map((k) => ({ file: k.file, why: k.why, first: { ...k.first } })),
  };
  return faults.length ? { faults } : { content, faults };
}

export {
  checkExerciseWords,
  exerciseWordsFile,
  locateExerciseWords,
  readExerciseWords,
  type ExerciseWords,
  type LocatedWords,
  type WordsFault,
} from './words';
