/**
 * One step of a handout: its number and title, its narration with the live numbers at
 * the step's cursor, the formula panel at that cursor and a still of the scene (filled
 * in later by the view, stills.ts). A step that cannot run says why in place of them.
 */
import type { Lesson, LessonStep, StepRun, StepState } from '../../lessons';
import { el } from '../../ui/el';
import { FormulaPanel } from '../../ui/formula-panel';
import { liveValuesAt, mountNarration } from '../../ui/lesson/narration';
import type { StepParts } from '../../ui/lesson/step-parts';
import { STILL_HEIGHT, STILL_WIDTH } from './stills';
import { t } from '../../i18n';

export interface HandoutStep {
  readonly element: HTMLElement;
  /** Where the still goes once drawn. */
  readonly still: HTMLImageElement;
}

/** The step's article for a run that worked: text, formula and an empty still. */
export function handoutStep(
  lesson: Lesson,
  step: LessonStep,
  state: StepState,
  run: StepRun,
  parts: StepParts,
): HandoutStep {
  const article = stepShell(lesson, step);
  const text = el('div', 'ho-text');
  const narration = el('div', 'ho-narration lv-narration');
  mountNarration(narration, step.narration.text).update(liveValuesAt(run.trace, run.cursor));
  text.append(narration);
  const f = parts.formula({
    state,
    trace: run.trace,
    cursor: run.cursor,
    skeleton: run.skeleton,
    problem: run.problem,
    terms: step.own.highlight?.terms ?? [],
  });
  const contest = run.trace.kind === 'race' || run.trace.kind === 'batch';
  if (f && f.rows.length > 0 && (state.view.formula !== 'none' || contest)) {
    const box = el('section', 'ho-formula');
    box.setAttribute('aria-label', t().handout.formula);
    const panel = new FormulaPanel({ wrap: true });
    panel.show(f.rows);
    box.append(panel.element);
    text.append(box);
  }
  const figure = el('figure', 'ho-figure');
  const still = el('img', 'ho-still');
  still.alt = t().handout.still(String(step.number), step.title ?? '');
  still.width = STILL_WIDTH;
  still.height = STILL_HEIGHT;
  still.dataset.step = String(step.number);
  figure.append(still);
  article.append(text, figure);
  return { element: article, still };
}

/** The article of a step that cannot be run: its title and the located message. */
export function faultyStep(lesson: Lesson, step: LessonStep, message: string): HTMLElement {
  const article = stepShell(lesson, step);
  const box = el('div', 'ho-fault');
  box.setAttribute('role', 'alert');
  box.append(el('pre', undefined, message));
  article.append(box);
  return article;
}

function stepShell(lesson: Lesson, step: LessonStep): HTMLElement {
  const article = el('article', 'ho-step');
  article.dataset.step = String(step.number);
  const w = t().handout;
  const h = el('h3', 'ho-step-title', `${step.number}. ${step.title ?? w.stepFallback(String(step.number))}`);
  const link = el('a', 'ho-step-link', w.open);
  link.href = `#/lesson/${encodeURIComponent(lesson.meta.id)}/${step.number}`;
  h.append(' ', link);
  article.append(h);
  return article;
}
