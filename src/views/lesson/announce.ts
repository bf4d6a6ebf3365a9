/**
 * What the lesson's live region says, in the page's language: on a new step its number,
 * title and the cursor ("Step 2 of 8: The second joint. start (event 0 of 3)"), and at
 * each position the cursor alone (ui/a11y/announcer.ts's describeCursor).
 */
import type { LessonStep } from '../../lessons';
import type { LessonRecord } from '../../lessons/trace';
import { t } from '../../i18n';
import { describeCursor } from '../../ui/a11y/announcer';

/** The cursor `at` of `events` in one spoken line; '' for a step without a trace. */
export function cursorAnnouncement(events: readonly LessonRecord[] | null, at: number): string {
  return events ? describeCursor(events[at] as Readonly<Record<string, unknown>>, at, events.length) : '';
}

/** Step `step` of `count` with the cursor `at`. */
export function stepAnnouncement(
  step: LessonStep,
  count: number,
  events: readonly LessonRecord[] | null,
  at: number,
): string {
  const where = cursorAnnouncement(events, at);
  return t().lesson.announceStep(String(step.number), String(count), step.title ?? '', where);
}
