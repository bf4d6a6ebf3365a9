/**
 * The link follows the lesson: the step, the reader's changes and the cursor (`t`)
 * are written into the address (replaceState, so no history entry), at most every
 * 150 ms while the cursor moves. Only a link to the step on screen is overwritten:
 * if the address already names another step or page (a navigation the view has not
 * caught up with), a write from here would take the reader back.
 */
import { lessonHash, type LessonLink, type StepOverrides } from '../../ui/lesson-catalog/link';
import type { Lesson } from '../../lessons';

/** How long the link waits for the cursor to settle before it follows it (ms). */
const CURSOR_DELAY = 150;

export class LinkSync {
  private timer = 0;
  private disposed = false;
  // Someone else moved the link (a click, a typed link, the back button): a cursor write
  // still pending from this step would put the old step back over it, so drop it.
  private readonly onHashChange = (): void => clearTimeout(this.timer);

  constructor(
    private readonly lesson: Lesson,
    private readonly link: Pick<LessonLink, 'mode' | 'figure'>,
    /** An embed's own form of a link (EmbedApi.link), or none. */
    private readonly embedLink: ((hash: string) => string) | null,
  ) {
    window.addEventListener('hashchange', this.onHashChange);
  }

  /** The hash of step `index` (from 0) with `overrides`, in this view's mode and figure. */
  hash(index: number, overrides: StepOverrides): string {
    return lessonHash(this.lesson.meta.id, index + 1, this.link.mode, overrides, this.link.figure);
  }

  /** Puts `hash` in the address without a history entry (an embed's own form of it in an embed). */
  replace(hash: string): void {
    history.replaceState(history.state, '', `${location.pathname}${location.search}${this.embedLink?.(hash) ?? hash}`);
  }

  /** Writes step `index` with `overrides` now, over a link to that step only. */
  write(index: number, overrides: StepOverrides): void {
    clearTimeout(this.timer);
    if (this.isOurs(index)) this.replace(this.hash(index, overrides));
  }

  /** Writes after the cursor settles; `read` gives the step and overrides then. */
  later(read: () => { index: number; overrides: StepOverrides }): void {
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      if (this.disposed) return;
      const { index, overrides } = read();
      this.write(index, overrides);
    }, CURSOR_DELAY);
  }

  /** Whether the address names this lesson's step `index` (by number or id; no step: the first). */
  private isOurs(index: number): boolean {
    const m = /^#\/lesson\/([^/?]+)(?:\/([^/?]+))?/.exec(location.hash);
    if (!m || decodeURIComponent(m[1]) !== this.lesson.meta.id) return false;
    if (m[2] === undefined) return index === 0;
    const ref = decodeURIComponent(m[2]);
    return ref === String(index + 1) || ref === this.lesson.steps[index]?.id;
  }

  dispose(): void {
    this.disposed = true;
    clearTimeout(this.timer);
    window.removeEventListener('hashchange', this.onHashChange);
  }
}
