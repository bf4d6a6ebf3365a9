/**
 * What the fault box beside a step says, each line as file:line: message where there
 * is a line: a step that cannot run, a link to a step there is not, a BVH file that
 * cannot be loaded, and (on the last step that works) the faults of the rest of the file.
 */
import type { LessonStep } from '../../lessons';
import { issueLines, type LessonEntry } from '../../ui/lesson-catalog/library';
import { t } from '../../i18n';

/** A link named step `ref`, which the lesson does not have (or which a broken step before it hides). */
export function missingStepFaults(entry: LessonEntry, ref: string | undefined): string[] {
  const lesson = entry.lesson!;
  const count = lesson.steps.length;
  const n = ref !== undefined && /^\d+$/.test(ref) ? Number(ref) : NaN;
  if (n > count && entry.issues.length > 0) {
    return [t().lesson.stepBehindBroken(ref ?? ''), ...issueLines(entry)];
  }
  const w = t().lesson;
  const ids = lesson.steps.filter((s) => s.id).map((s) => s.id);
  const which = w.stepRange(String(count), ids.join(', '));
  return [w.noStep(ref ?? '', lesson.meta.id, String(count), which)];
}

/** The faults shown on step `index` (from 0): its own (`message`, if it cannot run) and the file's on its last step. */
export function stepFaults(entry: LessonEntry, index: number, message: string | null): string[] {
  const faults: string[] = [];
  if (message !== null) faults.push(message);
  // Faults of the file (a broken later step, a repeated id): said on its last working step.
  if (index === entry.lesson!.steps.length - 1 && entry.issues.length > 0) {
    faults.push(t().lesson.fileFaults, ...issueLines(entry));
  }
  return faults;
}

/** The step's BVH file could not be loaded: `error`, at the line of scene.bvh.file. */
export function bvhLoadFault(file: string, step: LessonStep, error: string): string {
  return `${file}:${step.lineOf(['scene', 'bvh', 'file'])}: scene.bvh.file: ${error}`;
}
