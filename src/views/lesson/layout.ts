/**
 * The DOM of a lesson on screen: the header (title, step menu, navigation, presenter
 * or embed controls), the text column (step title, faults, narration, the formula at
 * the cursor, the keys) and the figures (3D stage with its status line, solver menu
 * and legend; θ-space; the playback bar's place; the plots). It only builds; the
 * lesson view fills it in.
 */
import type { Lesson } from '../../lessons';
import { lessonHash, type LessonLink } from '../../ui/lesson-catalog/link';
import { FormulaPanel } from '../../ui/formula-panel';
import type { SolverKind } from '../../trace/trace';
import { SOLVER_KINDS } from '../../solvers/registry';
import { methodLabels } from '../../explain/method-colors';
import { el } from '../../ui/el';
import { lessonExerciseLinks } from '../../ui/exercise/exercise-list';
import { t } from '../../i18n';
import { methodName } from '../../explain/words';

/** What the header's controls do. */
export interface LayoutActions {
  goStep(index: number): void;
  /** The step shown now (from 0), for the back and next buttons. */
  index(): number;
  /** Presenter mode on or off (not in an embed). */
  togglePresent(): void;
  openNotes(): void;
  /** The student picked a solver for this step. */
  setSolver(kind: SolverKind): void;
}

export interface LessonLayout {
  readonly root: HTMLElement;
  readonly stepSel: HTMLSelectElement;
  readonly prevBtn: HTMLButtonElement;
  readonly nextBtn: HTMLButtonElement;
  /** An embed's link to the step in Kinelab. */
  readonly openLink: HTMLAnchorElement;
  readonly text: HTMLElement;
  readonly stepTitle: HTMLElement;
  readonly narration: HTMLElement;
  readonly faultEl: HTMLElement;
  readonly formulaBox: HTMLElement;
  readonly explainEl: HTMLElement;
  readonly formula: FormulaPanel;
  /** In presenter mode: shows the formula when it is folded to make the step fit (ui/presenter/fit.ts). */
  readonly formulaToggle: HTMLButtonElement;
  /** The figures column: the playback bar goes after `figures`. */
  readonly main: HTMLElement;
  readonly figures: HTMLElement;
  readonly stage: HTMLElement;
  readonly statusEl: HTMLElement;
  readonly legend: HTMLElement;
  readonly solverSel: HTMLSelectElement;
  readonly thetaHost: HTMLElement;
  readonly plotsEl: HTMLElement;
  /** A race step's plot: every method's error on one log chart against the shared axis. */
  readonly racePlotEl: HTMLElement;
}

function button(text: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = el('button', undefined, text);
  b.type = 'button';
  b.title = title;
  b.onclick = onClick;
  return b;
}

export function buildLayout(
  lesson: Lesson,
  link: Pick<LessonLink, 'mode' | 'figure'>,
  act: LayoutActions,
): LessonLayout {
  const embed = link.mode === 'embed';
  const root = el('div', 'lesson-view');
  root.classList.add(`lv-${link.mode}`);
  if (embed) root.classList.add(`lv-figure-${link.figure}`);

  // ---- header: lesson, step menu, navigation, presenter controls ----
  const w = t().lesson;
  const head = el('header', 'lv-head');
  const titleEl = el('h1', 'lv-lesson-title', lesson.meta.title);
  const stepSel = el('select', 'lv-step-select');
  stepSel.setAttribute('aria-label', w.stepMenu);
  for (const s of lesson.steps) {
    stepSel.add(new Option(`${s.number}. ${s.title ?? w.stepFallback(String(s.number))}`, String(s.number)));
  }
  stepSel.addEventListener('change', () => act.goStep(Number(stepSel.value) - 1));
  const prevBtn = button(w.back, w.backTitle, () => act.goStep(act.index() - 1));
  const nextBtn = button(w.next, w.nextTitle, () => act.goStep(act.index() + 1));
  prevBtn.classList.add('lv-prev');
  nextBtn.classList.add('lv-next');
  const nav = el('nav', 'lv-nav');
  nav.setAttribute('aria-label', w.stepsNav);
  nav.append(prevBtn, stepSel, nextBtn);
  const tools = el('div', 'lv-tools');
  const openLink = el('a');
  if (!embed) {
    const present = button(link.mode === 'present' ? w.leavePresent : w.present, w.presentTitle, () =>
      act.togglePresent(),
    );
    present.classList.add('lv-present-toggle');
    const notes = button(w.presenterWindow, w.presenterWindowTitle, () => act.openNotes());
    const handout = el('a', 'lv-handout', w.handout);
    handout.href = `#/handout/${encodeURIComponent(lesson.meta.id)}`;
    handout.title = w.handoutTitle;
    tools.append(handout, present, notes);
  } else {
    openLink.className = 'lv-open';
    openLink.textContent = w.openInKinelab;
    openLink.target = '_blank';
    openLink.rel = 'noopener';
    tools.append(openLink);
  }
  head.append(titleEl, nav, tools);
  const exercises = embed ? null : lessonExerciseLinks(lesson.meta.id);
  if (exercises) head.insertBefore(exercises, nav);

  // ---- narration and formulas ----
  const text = el('article', 'lv-text');
  const stepTitle = el('h2', 'lv-step-title');
  const narration = el('div', 'lv-narration');
  const faultEl = el('div', 'lv-step-fault');
  faultEl.hidden = true;
  faultEl.setAttribute('role', 'alert');
  const formulaBox = el('section', 'lv-formula');
  const explainEl = el('p', 'explain');
  // On a projector the formula's rows wrap to the column instead of scrolling sideways.
  const formula = new FormulaPanel({ wrap: link.mode === 'present' });
  const formulaToggle = button(w.showFormula, w.showFormula, () => undefined);
  formulaToggle.className = 'lv-formula-toggle';
  formulaToggle.hidden = true;
  formulaBox.append(el('h3', undefined, w.formulaHeading), explainEl, formula.element);
  const keys = el('p', 'lv-keys', w.keys);
  text.append(stepTitle, faultEl, narration, formulaToggle, formulaBox, keys);

  // ---- figures: 3D stage, θ-space, playback, plots ----
  const hud = el('div', 'hud');
  const statusEl = el('div', 'status');
  statusEl.setAttribute('aria-hidden', 'true');
  const solverSel = el('select', 'lv-solver');
  solverSel.setAttribute('aria-label', w.solverMenu);
  for (const kind of Object.keys(methodLabels)) solverSel.add(new Option(methodName(kind), kind));
  solverSel.addEventListener('change', () => {
    const kind = SOLVER_KINDS.find((k) => k === solverSel.value);
    if (kind) act.setSolver(kind);
  });
  hud.append(statusEl, solverSel);
  const legend = el('div', 'legend');
  const foot = el('div', 'foot');
  foot.append(legend);
  const stage = el('section', 'stage lv-stage');
  stage.setAttribute('aria-label', w.stageLabel);
  stage.append(hud, foot);
  const thetaHost = el('section', 'lv-theta');
  thetaHost.setAttribute('aria-label', w.thetaLabel);
  thetaHost.hidden = true;
  const figures = el('div', 'lv-figures');
  figures.append(stage, thetaHost);
  const plotsEl = el('section', 'plots lv-plots');
  plotsEl.setAttribute('aria-label', w.plotsLabel);
  const racePlotEl = el('section', 'plots lv-plots one lv-race-plot');
  racePlotEl.setAttribute('aria-label', w.racePlotLabel);
  racePlotEl.hidden = true;
  const main = el('div', 'lv-main');
  main.append(figures, plotsEl, racePlotEl);

  root.append(head, text, main);
  return {
    root,
    stepSel,
    prevBtn,
    nextBtn,
    openLink,
    text,
    stepTitle,
    narration,
    faultEl,
    formulaBox,
    explainEl,
    formula,
    formulaToggle,
    main,
    figures,
    stage,
    statusEl,
    legend,
    solverSel,
    thetaHost,
    plotsEl,
    racePlotEl,
  };
}

/** Shows `lines` (file:line: messages) in the step's fault box, or hides it when there are none. */
export function showFaults(layout: LessonLayout, lines: readonly string[]): void {
  const box = layout.faultEl;
  box.hidden = lines.length === 0;
  box.textContent = '';
  if (lines.length === 0) return;
  const pre = el('pre');
  pre.textContent = lines.join('\n');
  box.append(pre);
}

/** The header and the title for step `index` (from 0): the menu, back and next, an embed's link out. */
export function showStepHead(layout: LessonLayout, lesson: Lesson, index: number): void {
  const step = lesson.steps[index];
  layout.stepSel.value = String(step.number);
  layout.openLink.href = `${location.pathname}${location.search}${lessonHash(lesson.meta.id, step.number, 'normal')}`;
  layout.prevBtn.disabled = index === 0;
  layout.nextBtn.disabled = index >= lesson.steps.length - 1;
  const w = t().lesson;
  const title = step.title ?? w.stepFallback(String(step.number));
  layout.stepTitle.textContent = title;
  layout.stepTitle.dataset.step = String(step.number);
  document.title = w.lessonTitle(`${lesson.meta.title} · ${step.number}. ${step.title ?? w.stepWord}`);
}
