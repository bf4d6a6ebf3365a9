/**
 * A lesson file to a Lesson: the front matter, and every step resolved to a
 * complete state by inheritance (merge.ts), each with the lines its fields came
 * from. Faults do not throw: they are collected with their file and line, and a
 * step that cannot be resolved is marked so (the steps before it still work).
 */
import { LessonMetaSchema, StateSchema, INHERITED_KEYS, type LessonMeta, type StepOwn, type StepState } from './schema';
import { StepSchema } from './partial';
import { splitLesson, type Block } from './source';
import { parseYamlBlock, type YamlBlock } from './yaml-block';
import { validate } from './zod-issues';
import { mergeState } from './merge';
import type { LessonIssue, Path } from './issues';

export interface LessonStep {
  /** 0-based position; links and the page show `number` (from 1). */
  readonly index: number;
  readonly number: number;
  readonly id?: string;
  readonly title?: string;
  /** The complete state after inheritance, with defaults applied. */
  readonly state: StepState;
  readonly own: StepOwn;
  readonly narration: Block;
  /** The line of the step's first line. */
  readonly line: number;
  /** The line a field of this step's resolved state was written on (in this step or an earlier one). */
  lineOf(path: Path): number;
  /** Whether this step itself writes the field (rather than inheriting it). */
  sets(path: Path): boolean;
}

export interface Lesson {
  readonly file: string;
  readonly meta: LessonMeta;
  readonly steps: LessonStep[];
  /**
   * Steps from this index on could not be resolved because a step's YAML is broken
   * (steps.length when every step resolved).
   */
  readonly resolvedSteps: number;
}

export interface ParseResult {
  /** Undefined when the front matter is broken: the file is not a usable lesson. */
  readonly lesson?: Lesson;
  readonly issues: LessonIssue[];
}

export function parseLesson(text: string, file: string): ParseResult {
  const issues: LessonIssue[] = [];
  const source = splitLesson(text, file, issues);
  if (!source.frontMatter) return { issues };

  const metaBlock = parseYamlBlock(source.frontMatter, file, issues);
  const meta = metaBlock && validate(LessonMetaSchema, metaBlock.value, metaBlock, file, issues);

  const blocks: (YamlBlock | undefined)[] = [];
  const steps: LessonStep[] = [];
  let raw: unknown = {};
  let resolvedSteps = source.steps.length;
  const ids = new Map<string, number>();

  for (const s of source.steps) {
    const before = issues.length;
    const block = s.yaml ? parseYamlBlock(s.yaml, file, issues) : undefined;
    const input = block ? validate(StepSchema, block.value, block, file, issues) : {};
    blocks.push(block);
    if (issues.length > before || input === undefined) {
      resolvedSteps = Math.min(resolvedSteps, s.index);
      continue;
    }
    const own: StepOwn = {};
    const patch: Record<string, unknown> = {};
    for (const [k, v] of Object.entries(input as Record<string, unknown>)) {
      if ((INHERITED_KEYS as string[]).includes(k)) patch[k] = v;
      else (own as Record<string, unknown>)[k] = v;
    }
    if (own.id !== undefined) {
      const prev = ids.get(own.id);
      if (prev !== undefined)
        issues.push({
          file,
          line: block!.lineOf(['id']),
          path: ['id'],
          message: `step id "${own.id}" is already used by step ${prev + 1}`,
        });
      else ids.set(own.id, s.index);
    }
    if (s.index >= resolvedSteps) continue;
    raw = mergeState(raw, patch);

    const upTo = blocks.slice();
    const lineOf = (path: Path) => locate(upTo, path, s.yaml?.line ?? s.line);
    const stepBlock: YamlBlock = { value: raw, line: s.line, lineOf, has: () => false };
    const state = validate(StateSchema, raw, stepBlock, file, issues);
    if (!state) {
      resolvedSteps = Math.min(resolvedSteps, s.index);
      continue;
    }
    steps.push({
      index: s.index,
      number: s.index + 1,
      id: own.id,
      title: own.title,
      state,
      own,
      narration: s.narration,
      line: s.line,
      lineOf,
      sets: (path) => block?.has(path) ?? false,
    });
  }
  if (!meta) return { issues };
  return { lesson: { file, meta, steps, resolvedSteps }, issues };
}

/**
 * The line of a field of a resolved state: the latest step that writes the deepest
 * part of its path. A field no step writes (a missing one) points at the current step.
 */
function locate(blocks: readonly (YamlBlock | undefined)[], path: Path, fallback: number): number {
  for (let depth = path.length; depth >= 1; depth--) {
    const prefix = path.slice(0, depth);
    for (let j = blocks.length - 1; j >= 0; j--) {
      const b = blocks[j];
      if (b && b.has(prefix)) return b.lineOf(prefix);
    }
  }
  return fallback;
}

/** The index of the step a link names: its number from 1, or its id. −1 if none. */
export function findStep(lesson: Lesson, ref: string | number): number {
  if (typeof ref === 'number' || /^\d+$/.test(ref)) {
    const n = Number(ref);
    return n >= 1 && n <= lesson.steps.length ? n - 1 : -1;
  }
  return lesson.steps.findIndex((s) => s.id === ref);
}
