/**
 * Splits a lesson file into its parts, keeping line numbers:
 *
 *   ---                      front matter: YAML between the first two `---` lines
 *   id: ccd
 *   ---
 *   ```yaml                  step 1: an optional fenced YAML block of state,
 *   solver: { kind: ccd }    which must be the first thing in the step,
 *   ```
 *   Narration in Markdown…   then the narration
 *   ---                      a line that is exactly `---` (outside a code fence) ends a step
 *   ```yaml                  step 2 …
 *
 * Inside a fenced code block (``` or ~~~) a `---` line is text, not a separator.
 * Narration cannot use `---` as a horizontal rule (write `***`) or as a setext
 * heading underline (write `## Heading`).
 */
import type { LessonIssue } from './issues';
import { lessonTooLarge, lessonTooLargeMessage, MAX_NARRATION_CHARS, MAX_STEPS } from './limits';

export interface Block {
  readonly text: string;
  /** 1-based line of the block's first line in the file. */
  readonly line: number;
}

export interface StepSource {
  /** 0-based position of the step in the lesson. */
  readonly index: number;
  /** Line of the step's first line (just after the `---` before it). */
  readonly line: number;
  /** The fenced YAML block, if the step has one. */
  readonly yaml?: Block;
  readonly narration: Block;
}

export interface LessonSource {
  readonly file: string;
  readonly frontMatter?: Block;
  readonly steps: StepSource[];
}

const SEPARATOR = /^---[ \t]*$/;
const FENCE_OPEN = /^ {0,3}(`{3,}|~{3,})(.*)$/;

/** The fence a line opens (``` or ~~~ and longer), or undefined. */
export function fenceOpening(line: string): string | undefined {
  return FENCE_OPEN.exec(line)?.[1];
}
const YAML_FENCE = /^(`{3,}|~{3,})[ \t]*ya?ml[ \t]*$/;

/** Splits the text; faults in the file's structure are added to `issues`. */
export function splitLesson(text: string, file: string, issues: LessonIssue[]): LessonSource {
  const fault = (line: number, message: string) => issues.push({ file, line, path: [], message });
  if (lessonTooLarge(text)) {
    fault(1, lessonTooLargeMessage());
    return { file, steps: [] };
  }
  const lines = text.replace(/^\uFEFF/, '').split(/\r\n|\r|\n/);
  if (!SEPARATOR.test(lines[0] ?? '')) {
    fault(1, 'a lesson starts with YAML front matter between two --- lines (id, title, summary, order)');
    return { file, steps: [] };
  }
  let end = 1;
  while (end < lines.length && !SEPARATOR.test(lines[end])) end++;
  if (end >= lines.length) {
    fault(1, 'the front matter is not closed: add a --- line after it');
    return { file, steps: [] };
  }
  const frontMatter: Block = { text: lines.slice(1, end).join('\n'), line: 2 };

  // Steps: split the body at separator lines outside code fences.
  const chunks: { start: number; end: number }[] = [];
  let start = end + 1;
  let fence: string | null = null;
  let fenceLine = -1;
  // Where the last step ends: the file's end, or the separator that would start a step past MAX_STEPS.
  let bodyEnd = lines.length;
  for (let i = start; i < lines.length; i++) {
    const l = lines[i];
    if (fence) {
      if (closesFence(l, fence)) fence = null;
      continue;
    }
    const m = FENCE_OPEN.exec(l);
    if (m) {
      fence = m[1];
      fenceLine = i;
      continue;
    }
    if (SEPARATOR.test(l)) {
      if (chunks.length + 1 === MAX_STEPS) {
        fault(
          i + 1,
          `a lesson has at most ${MAX_STEPS} steps (the limit), and step ${MAX_STEPS + 1} starts here: ` +
            'split the lesson in two',
        );
        bodyEnd = i;
        break;
      }
      chunks.push({ start, end: i });
      start = i + 1;
    }
  }
  chunks.push({ start, end: bodyEnd });

  const steps: StepSource[] = [];
  for (const c of chunks) {
    const index = steps.length;
    let i = c.start;
    while (i < c.end && lines[i].trim() === '') i++;
    let yaml: Block | undefined;
    const m = i < c.end ? YAML_FENCE.exec(lines[i]) : null;
    if (m) {
      const close = m[1];
      let j = i + 1;
      while (j < c.end && !closesFence(lines[j], close)) j++;
      if (j >= c.end) {
        if (i === fenceLine) fence = null;
        fault(i + 1, `step ${index + 1}: the yaml block is not closed with ${close}`);
        yaml = { text: lines.slice(i + 1, c.end).join('\n'), line: i + 2 };
        i = c.end;
      } else {
        yaml = { text: lines.slice(i + 1, j).join('\n'), line: i + 2 };
        i = j + 1;
      }
    }
    let narration: Block = { text: lines.slice(i, c.end).join('\n').trim(), line: firstNonBlank(lines, i, c.end) + 1 };
    if (!yaml && narration.text === '') {
      // A trailing separator at the very end of the file is harmless; anything else is a mistake.
      if (c.end === lines.length) continue;
      fault(c.start + 1, `step ${index + 1} is empty: give it a yaml block or narration, or remove the extra ---`);
    }
    if (narration.text.length > MAX_NARRATION_CHARS) {
      fault(
        narration.line,
        `step ${index + 1}: the narration is ${narration.text.length} characters, over the limit ` +
          `of ${MAX_NARRATION_CHARS} for a step: split the step`,
      );
      narration = { text: '', line: narration.line };
    }
    steps.push({ index, line: c.start + 1, yaml, narration });
  }
  // An unclosed fence in narration swallows the rest of the file, separators included.
  if (fence) fault(fenceLine + 1, `this code fence (${fence}) is never closed, so the rest of the file is inside it`);
  if (steps.length === 0) fault(end + 1, 'a lesson needs at least one step after the front matter');
  return { file, frontMatter, steps };
}

/** A closing fence: the opening fence's character, at least as many, nothing else. */
/** Whether `line` closes the code fence opened with `open` (``` or ~~~, at least as long, nothing after). */
export function closesFence(line: string, open: string): boolean {
  const t = line.trim();
  return t.length >= open.length && t === open[0].repeat(t.length);
}

function firstNonBlank(lines: readonly string[], from: number, to: number): number {
  for (let i = from; i < to; i++) if (lines[i].trim() !== '') return i;
  return from;
}
