/**
 * A lesson's words in another language, kept in lessons/<language>/<file> beside the
 * source: the same skeleton as the lesson file (front matter, then steps split by `---`),
 * but each step's YAML holds only its words (id, title, notes, the predict's texts) and
 * its narration follows. The steps themselves (scene, state, expect, the predict's
 * answers) are written once, in the source; `localizeLesson` puts the words over them.
 *
 * `readTranslation` checks the words against the source: the same steps in the same order,
 * a text exactly where the source has one, and every narration with the source's live
 * values and formulas (narration-invariants.ts). Each fault is a LessonIssue at its line.
 */
import * as z from 'zod';
import { splitLesson, type Block } from './source';
import { parseYamlBlock } from './yaml-block';
import { validate } from './zod-issues';
import { compareInvariants, narrationInvariants } from './narration-invariants';
import type { Lesson, LessonStep } from './parse';
import type { LessonIssue, Path } from './issues';
import type { Language } from './languages';
import type { StepOwn } from './schema';

const Text = z.string().min(1);

const PredictTextsSchema = z.strictObject({
  question: Text,
  choices: z.array(z.strictObject({ text: Text, why: Text })).optional(),
  number: z.strictObject({ unit: Text }).optional(),
  why: Text.optional(),
});

const StepTextsSchema = z.strictObject({
  id: Text.describe("The source step's id."),
  title: Text.optional(),
  notes: z.string().optional(),
  predict: PredictTextsSchema.optional(),
});

const MetaTextsSchema = z.strictObject({ id: Text, title: Text, summary: Text });

export type PredictTexts = z.output<typeof PredictTextsSchema>;

export interface StepTexts {
  readonly id: string;
  readonly title?: string;
  readonly notes?: string;
  readonly predict?: PredictTexts;
  readonly narration: Block;
}

export interface LessonTexts {
  readonly file: string;
  readonly language: Language;
  readonly title: string;
  readonly summary: string;
  /** One per source step, in order (a step whose words are at fault is left out). */
  readonly steps: ReadonlyMap<string, StepTexts>;
}

export interface TranslationResult {
  readonly texts?: LessonTexts;
  readonly issues: LessonIssue[];
}

/** Reads and checks `text`, the words of `source` in `language`, from `file`. */
export function readTranslation(text: string, file: string, source: Lesson, language: Language): TranslationResult {
  const issues: LessonIssue[] = [];
  const fault = (line: number, message: string, path: Path = []) => issues.push({ file, line, path, message });
  const split = splitLesson(text, file, issues);
  if (!split.frontMatter) return { issues };
  const metaBlock = parseYamlBlock(split.frontMatter, file, issues);
  const meta = metaBlock && validate(MetaTextsSchema, metaBlock.value, metaBlock, file, issues);
  if (meta && meta.id !== source.meta.id)
    fault(metaBlock.lineOf(['id']), `id "${meta.id}" is not the lesson's (${source.meta.id}, in ${source.file})`, [
      'id',
    ]);

  const steps = new Map<string, StepTexts>();
  const complete = source.resolvedSteps === source.steps.length;
  if (complete && split.steps.length !== source.steps.length)
    fault(
      split.steps[Math.min(split.steps.length, source.steps.length) - 1]?.line ?? 1,
      `${split.steps.length} steps, but ${source.file} has ${source.steps.length}: one block of words per step, ` +
        'in the same order',
    );
  for (const s of split.steps) {
    const src = source.steps[s.index];
    if (!src) continue;
    if (!s.yaml) {
      fault(s.line, `step ${s.index + 1}: start it with a yaml block naming the step (id: ${src.id ?? '…'})`);
      continue;
    }
    const block = parseYamlBlock(s.yaml, file, issues);
    const words = block && validate(StepTextsSchema, block.value, block, file, issues);
    if (!block || !words) continue;
    const at = (path: Path) => block.lineOf(path);
    if (words.id !== src.id) {
      fault(
        at(['id']),
        `step ${s.index + 1} is "${src.id ?? '(no id)'}" in ${source.file} (line ${src.line}), not "${words.id}"`,
        ['id'],
      );
      continue;
    }
    const before = issues.length;
    matchTexts(src.own, words, (path, message) => fault(at(path), message, path));
    matchNarration(src, s.narration, (line, message) => fault(line, message, ['narration']));
    if (issues.length === before) steps.set(words.id, { ...words, narration: s.narration });
  }
  if (!meta) return { issues };
  return { texts: { file, language, title: meta.title, summary: meta.summary, steps }, issues };
}

/** A text exactly where the source has one: title, notes, and the predict's question, choices and why. */
function matchTexts(own: StepOwn, words: z.output<typeof StepTextsSchema>, fault: (p: Path, m: string) => void) {
  const pair = (path: Path, source: unknown, translated: unknown) => {
    if (source !== undefined && translated === undefined)
      fault(path, `${path.join('.')} is missing: the source has one`);
    if (source === undefined && translated !== undefined) fault(path, `${path.join('.')}: the source step has none`);
  };
  pair(['title'], own.title, words.title);
  pair(['notes'], own.notes, words.notes);
  const p = own.predict;
  const w = words.predict;
  pair(['predict'], p, w);
  if (!p || !w) return;
  pair(['predict', 'why'], p.why, w.why);
  pair(['predict', 'number', 'unit'], p.number?.unit, w.number?.unit);
  const n = p.choices?.length ?? 0;
  if ((w.choices?.length ?? 0) !== n)
    fault(['predict', 'choices'], `${w.choices?.length ?? 0} choices, but the source has ${n}, in the same order`);
}

function matchNarration(src: LessonStep, narration: Block, fault: (line: number, message: string) => void) {
  const english = src.narration.text;
  if (english && !narration.text) return fault(narration.line, 'the narration is missing: the source step has one');
  if (!english && narration.text) return fault(narration.line, 'the source step has no narration');
  const { missing, extra } = compareInvariants(
    narrationInvariants(english),
    narrationInvariants(narration.text),
    english,
  );
  if (missing.length)
    fault(narration.line, `the narration lacks the source's ${missing.join(', ')} (line ${src.narration.line})`);
  if (extra.length)
    fault(
      narration.line,
      `the narration has ${extra.join(', ')}, which the source's (line ${src.narration.line}) has not`,
    );
}

/** The lesson with its words in the translation's language; a step without words keeps the source's. */
export function localizeLesson(lesson: Lesson, texts: LessonTexts): Lesson {
  const steps = lesson.steps.map((step): LessonStep => {
    const words = step.id === undefined ? undefined : texts.steps.get(step.id);
    if (!words) return step;
    const p = step.own.predict;
    const predict = p &&
      words.predict && {
        ...p,
        question: words.predict.question,
        why: words.predict.why ?? p.why,
        number: p.number && { ...p.number, unit: words.predict.number?.unit ?? p.number.unit },
        choices: p.choices?.map((c, i) => ({ ...c, ...(words.predict!.choices?.[i] ?? {}) })),
      };
    const own: StepOwn = { ...step.own, title: words.title ?? step.own.title, notes: words.notes ?? step.own.notes };
    if (predict) own.predict = predict;
    return { ...step, title: own.title, own, narration: words.narration };
  });
  return { ...lesson, meta: { ...lesson.meta, title: texts.title, summary: texts.summary }, steps };
}
