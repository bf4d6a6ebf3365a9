/**
 * #/lesson/<id>/<step>: a lesson step. The narration (with live values that follow
 * the cursor), the 3D figure set up from the step's resolved state, playback of the
 * step's recorded trace, the formula panel with the numbers at the cursor, plots, the
 * θ-space panel when the step asks for it, and step navigation.
 *
 * Keys: → PageDown next step, ← PageUp previous step (space too in presenter mode);
 * Shift+→ / Shift+← or . and , step through the trace; space plays it (not in presenter
 * mode); Home / End jump to its start / end; F fullscreen, P presenter window, B blank.
 *
 * The same view serves presenter mode (?present), embed mode (?embed) and, without any
 * 3D, the presenter's own window (?notes). A lesson that fails to parse shows its
 * faults as file:line: field: message; the other lessons keep working.
 */
import 'katex/dist/katex.min.css';
import type { View, ViewContext } from '../view';
import type { Route } from '../../ui/route';
import type { Granularity } from '../../trace/player';
import { findStep, type Lesson, type LessonStep, type StepRun } from '../../lessons';
import { eventName } from '../../explain/describe';
import { FormulaPanel } from '../../ui/formula-panel';
import { PlaybackBar, type PlaybackModel } from '../../ui/playback-bar';
import { plotX, TracePlots, type PlotSeries } from '../../ui/plots';
import { mountNarration, liveValuesAt } from '../../ui/lesson/narration';
import { escapeHtml } from '../../explain/markdown';
import { textNumber } from '../../explain/tex';
import { palette } from '../../explain/palette';
import { mountThetaSpacePanel, type ThetaSpacePanel } from '../../ui/theta-space/panel';
import { createAnnouncer, describeCursor, prefersReducedMotion, type Announcer } from '../../ui/a11y/announcer';
import { Projector } from '../../ui/presenter/projector';
import { NotesView } from '../../ui/presenter/notes-view';
import { EmbedApi, type EmbedState } from '../../ui/embed/api';
import { renderLessonCatalog } from '../../ui/lesson-catalog/catalog';
import { issueLines, lessonLibrary, LESSONS_UPDATED, type LessonEntry } from '../../ui/lesson-catalog/library';
import { lessonHash, readLessonLink, type LessonLink, type StepOverrides } from '../../ui/lesson-catalog/link';
import { prepareBvh, runLessonStep, type StepOutcome } from '../../ui/lesson-catalog/run-step';
import { LessonScene } from './scene-host';
import { batchDots } from './batch-dots';
import { lessonFormula } from './formulas';
import { describeStop, hasFinerEvents, stopAt, stopsOf } from './positions';
import { RacePlot } from '../../ui/race/race-plot';
import { methodColors, methodLabels, methodShort } from '../../explain/method-colors';
import { raceSeries, type AlignMeasure } from '../../analysis/race';
import './lesson-view.css';
import { el } from '../../ui/el';

/** Cursor positions per second while playing (one per second with reduced motion). */
const RATE = 3;
const REDUCED_RATE = 1;

export function mount(ctx: ViewContext): View {
  const page = new LessonPage(ctx);
  page.open(ctx.route);
  const onUpdate = () => page.reload();
  window.addEventListener(LESSONS_UPDATED, onUpdate);
  return {
    update: (route) => page.open(route),
    unmount() { window.removeEventListener(LESSONS_UPDATED, onUpdate); page.dispose(); },
  };
}

function button(text: string, title: string, onClick: () => void): HTMLButtonElement {
  const b = el('button', undefined, text);
  b.type = 'button';
  b.title = title;
  b.onclick = onClick;
  return b;
}

/** Whatever is on screen for the current route: a lesson, the list, the notes window or an error. */
class LessonPage {
  private route: Route | null = null;
  private lessonView: LessonView | null = null;
  private notes: NotesView | null = null;
  private other: HTMLElement | null = null;
  private readonly notesCache = new Map<string, StepRun>();

  constructor(private readonly ctx: ViewContext) {}

  open(route: Route): void {
    this.route = route;
    const link = readLessonLink(route);
    for (const p of link.problems) this.ctx.toast(`Link: ${p}`, 'error');
    const lib = lessonLibrary();
    const entry = link.lesson === undefined ? undefined : lib.find(link.lesson);
    if (link.lesson === undefined || !entry || !entry.lesson) {
      this.clear();
      this.other = el('div', 'home lv-index');
      this.ctx.root.appendChild(this.other);
      if (link.lesson === undefined) {
        document.title = 'Lessons · Kinelab';
        this.other.append(el('h1', undefined, 'Lessons'));
        const lead = el('p', 'lead', 'The lecture as walkthroughs: each lesson steps through one topic with the formulas and their numbers. → moves to the next step; P in a lesson opens the presenter window.');
        this.other.append(lead);
        renderLessonCatalog(this.other);
      } else if (!entry) {
        document.title = 'No such lesson · Kinelab';
        renderFault(this.other, `No lesson "${link.lesson}"`, [`The lessons are: ${lib.entries.map((e) => e.id).join(', ')}.`]);
      } else {
        document.title = `${entry.file} · Kinelab`;
        renderFault(this.other, `The lesson ${entry.file} cannot be read`, issueLines(entry));
      }
      return;
    }
    const lesson = entry.lesson;
    const index = link.step === undefined ? 0 : findStep(lesson, link.step);
    if (link.mode === 'notes') {
      this.lessonView?.dispose();
      this.lessonView = null;
      this.removeOther();
      const step = Math.max(0, index) + 1;
      if (this.notes) this.notes.setStep(lesson, step);
      else {
        this.notes = new NotesView(this.ctx.root, lesson, step, {
          show: (s) => history.replaceState(history.state, '', `${location.pathname}${location.search}${lessonHash(lesson.meta.id, s, 'notes')}`),
          valuesAt: (s) => {
            const out = runLessonStep(entry.file, lesson.steps[s - 1], {}, this.notesCache);
            return out.ok ? liveValuesAt(out.run.trace, out.run.cursor) : undefined;
          },
        });
      }
      document.title = `Presenter: ${lesson.meta.title} · Kinelab`;
      return;
    }
    this.notes?.dispose();
    this.notes = null;
    this.removeOther();
    if (this.lessonView && !this.lessonView.accepts(entry, link)) {
      this.lessonView.dispose();
      this.lessonView = null;
    }
    this.lessonView ??= new LessonView(this.ctx, entry, link);
    this.lessonView.show(index, link.step, link.overrides);
  }

  /** The lesson files changed (dev server): the same link, re-read. */
  reload(): void {
    this.lessonView?.dispose();
    this.lessonView = null;
    if (this.route) this.open(this.route);
  }

  private removeOther(): void {
    this.other?.remove();
    this.other = null;
  }

  private clear(): void {
    this.lessonView?.dispose();
    this.lessonView = null;
    this.notes?.dispose();
    this.notes = null;
    this.removeOther();
  }

  dispose(): void { this.clear(); }
}

function renderFault(host: HTMLElement, title: string, lines: readonly string[]): void {
  const box = el('div', 'error-box lv-fault');
  box.setAttribute('role', 'alert');
  box.append(el('h2', undefined, title));
  const pre = el('pre');
  pre.textContent = lines.join('\n');
  box.append(pre);
  const p = el('p');
  p.innerHTML = 'The other lessons still work: <a href="#/lesson">all lessons</a> · <a href="#/">home</a>.';
  box.append(p);
  host.appendChild(box);
}

/** One lesson on screen, in normal, presenter or embed mode. */
class LessonView {
  private readonly lesson: Lesson;
  private readonly root = el('div', 'lesson-view');
  private readonly titleEl = el('h1', 'lv-lesson-title');
  private readonly stepSel = el('select', 'lv-step-select');
  private readonly prevBtn: HTMLButtonElement;
  private readonly nextBtn: HTMLButtonElement;
  private readonly text = el('article', 'lv-text');
  private readonly stepTitle = el('h2', 'lv-step-title');
  private readonly narration = el('div', 'lv-narration');
  private readonly faultEl = el('div', 'lv-step-fault');
  private readonly formulaBox = el('section', 'lv-formula');
  private readonly explainEl = el('p', 'explain');
  private readonly formula = new FormulaPanel();
  private readonly main = el('div', 'lv-main');
  private readonly figures = el('div', 'lv-figures');
  private readonly stage = el('section', 'stage lv-stage');
  private readonly statusEl = el('div', 'status');
  private readonly legend = el('div', 'legend');
  private readonly solverSel = el('select', 'lv-solver');
  private readonly thetaHost = el('section', 'lv-theta');
  private readonly plotsEl = el('section', 'plots lv-plots');
  /** A race step's plot: every method's error on one log chart against the shared axis (made on first use). */
  private readonly racePlotEl = el('section', 'plots lv-plots one lv-race-plot');
  private racePlotHost: HTMLElement | null = null;
  private racePlot: RacePlot | null = null;
  private readonly playbar: PlaybackBar;
  private readonly plots: TracePlots;
  private readonly announcer: Announcer;
  private readonly projector: Projector | null = null;
  private readonly embed: EmbedApi | null = null;
  private readonly cache = new Map<string, StepRun>();
  private readonly openLink = el('a');
  private readonly onKey = (e: KeyboardEvent) => this.key(e);
  private scene: LessonScene | null = null;
  private theta: ThetaSpacePanel | null = null;
  private thetaKey = '';
  private narrationView: ReturnType<typeof mountNarration> | null = null;
  private index = 0;
  private step: LessonStep | null = null;
  private outcome: StepOutcome | null = null;
  private overrides: StepOverrides = {};
  private granularity: Granularity = 'iteration';
  private stops: number[] = [0];
  private position = 0;
  private playing = false;
  private speed = 1;
  private playTimer = 0;
  private dragTimer = 0;
  private urlTimer = 0;
  private disposed = false;
  private reported = false;
  private generation = 0;
  readonly mode: LessonLink['mode'];
  private readonly figure: LessonLink['figure'];

  constructor(private readonly ctx: ViewContext, private readonly entry: LessonEntry, link: LessonLink) {
    this.lesson = entry.lesson!;
    this.mode = link.mode;
    this.figure = link.figure;
    const embed = this.mode === 'embed';
    this.root.classList.add(`lv-${this.mode}`);
    if (embed) this.root.classList.add(`lv-figure-${this.figure}`);

    // ---- header: lesson, step menu, navigation, presenter controls ----
    const head = el('header', 'lv-head');
    this.titleEl.textContent = this.lesson.meta.title;
    this.stepSel.setAttribute('aria-label', 'Step');
    this.lesson.steps.forEach((s) => this.stepSel.add(new Option(`${s.number}. ${s.title ?? `Step ${s.number}`}`, String(s.number))));
    this.stepSel.addEventListener('change', () => this.goStep(Number(this.stepSel.value) - 1));
    this.prevBtn = button('← Back', 'Previous step (← or PageUp)', () => this.goStep(this.index - 1));
    this.nextBtn = button('Next →', 'Next step (→ or PageDown)', () => this.goStep(this.index + 1));
    this.prevBtn.classList.add('lv-prev');
    this.nextBtn.classList.add('lv-next');
    const nav = el('nav', 'lv-nav');
    nav.setAttribute('aria-label', 'Steps');
    nav.append(this.prevBtn, this.stepSel, this.nextBtn);
    const tools = el('div', 'lv-tools');
    if (!embed) {
      const present = button(this.mode === 'present' ? 'Leave presenter mode' : 'Present', 'Presenter mode: large type for a projector (F fullscreen, P presenter window, B blank)', () => {
        this.ctx.navigate(lessonHash(this.lesson.meta.id, this.index + 1, this.mode === 'present' ? 'normal' : 'present', this.overrides));
      });
      present.classList.add('lv-present-toggle');
      const notes = button('Presenter window', 'Open the presenter window with the notes, the next step and a timer (P)', () => this.projector?.openNotes());
      tools.append(present, notes);
    } else {
      const open = this.openLink;
      open.className = 'lv-open';
      open.textContent = 'Open in Kinelab ↗';
      open.target = '_blank';
      open.rel = 'noopener';
      tools.append(open);
    }
    head.append(this.titleEl, nav, tools);

    // ---- narration and formulas ----
    this.faultEl.hidden = true;
    this.faultEl.setAttribute('role', 'alert');
    const fh = el('h3', undefined, 'The formula at the cursor');
    this.explainEl.className = 'explain';
    this.formulaBox.append(fh, this.explainEl, this.formula.element);
    const keys = el('p', 'lv-keys', 'Keys: → / ← next and previous step · Shift+→ / Shift+← step the trace · space play · Home / End · P presenter window · F fullscreen');
    this.text.append(this.stepTitle, this.faultEl, this.narration, this.formulaBox, keys);

    // ---- figures: 3D stage, θ-space, playback, plots ----
    const hud = el('div', 'hud');
    this.statusEl.setAttribute('aria-hidden', 'true');
    this.solverSel.setAttribute('aria-label', 'Solver for this step');
    for (const [kind, title] of Object.entries(methodLabels)) this.solverSel.add(new Option(title, kind));
    this.solverSel.addEventListener('change', () => this.setOverrides({ ...this.overrides, solver: this.solverSel.value as never, t: undefined }));
    hud.append(this.statusEl, this.solverSel);
    const foot = el('div', 'foot');
    foot.append(this.legend);
    this.stage.setAttribute('aria-label', '3D view of the step');
    this.stage.append(hud, foot);
    this.thetaHost.setAttribute('aria-label', 'θ-space: the error landscape over two joint angles');
    this.thetaHost.hidden = true;
    this.figures.append(this.stage, this.thetaHost);
    const model: PlaybackModel = {
      count: () => this.stops.length,
      position: () => this.position,
      seek: (i) => this.seek(i),
      playing: () => this.playing,
      setPlaying: (on) => this.setPlaying(on),
      speed: () => this.speed,
      setSpeed: (v) => { this.speed = v; if (this.playing) this.setPlaying(true); },
      granularity: () => this.granularity,
      setGranularity: (g) => this.setGranularity(g),
      describe: () => (this.outcome?.ok ? describeStop(this.outcome.run.trace, this.stops[this.position]) : 'no trace'),
      hasFinerEvents: () => !!this.outcome?.ok && hasFinerEvents(this.outcome.run.trace),
      eventName: () => (this.outcome?.ok && this.outcome.state.solver ? eventName(this.outcome.state.solver.kind) : 'event'),
    };
    // The bar's own keys are off (a detached target): this view maps the keys itself.
    this.playbar = new PlaybackBar(model, document.createElement('div'));
    this.playbar.element.classList.add('lv-playbar');
    this.plotsEl.setAttribute('aria-label', 'Plots of the trace');
    this.racePlotEl.setAttribute('aria-label', 'Error of every method');
    this.racePlotEl.hidden = true;
    this.main.append(this.figures, this.playbar.element, this.plotsEl, this.racePlotEl);
    this.plots = new TracePlots(this.plotsEl, (x) => this.seekToX(x));

    this.root.append(head, this.text, this.main);
    this.ctx.root.appendChild(this.root);
    this.announcer = createAnnouncer(this.root);

    if (embed) {
      this.embed = new EmbedApi({
        state: () => this.embedState(),
        go: (step, t) => {
          const i = findStep(this.lesson, step);
          if (i < 0) return `no step ${JSON.stringify(step)} in ${this.lesson.meta.id} (it has ${this.lesson.steps.length} steps)`;
          this.goStep(i, t === undefined ? {} : { t });
          return null;
        },
        play: () => this.setPlaying(true),
        pause: () => this.setPlaying(false),
      });
    } else {
      this.projector = new Projector({
        where: () => ({ lesson: this.lesson.meta.id, step: this.index + 1, count: this.lesson.steps.length }),
        go: (s) => this.goStep(s - 1),
        notesHref: () => `${location.pathname}${location.search}${lessonHash(this.lesson.meta.id, this.index + 1, 'notes')}`,
      }, this.mode === 'present');
    }
    document.addEventListener('keydown', this.onKey);
    window.addEventListener('hashchange', this.onHashChange);
    expose(this);
  }

  /** Whether a link can be shown by this view without rebuilding it (same lesson and mode). */
  accepts(entry: LessonEntry, link: LessonLink): boolean {
    return entry === this.entry && link.mode === this.mode && link.figure === this.figure;
  }

  // ---- steps ----

  /** Shows step `index` (−1: the link named no such step) with the link's overrides. */
  show(index: number, ref: string | undefined, overrides: StepOverrides): void {
    const lesson = this.lesson;
    if (index < 0) {
      const n = ref !== undefined && /^\d+$/.test(ref) ? Number(ref) : NaN;
      const unresolved = n > lesson.steps.length && this.entry.issues.length > 0;
      this.showMissing(unresolved
        ? [`Step ${ref} cannot be shown: a step before it is broken.`, ...issueLines(this.entry)]
        : [`No step "${ref ?? ''}" in ${lesson.meta.id}: it has ${lesson.steps.length} steps (1–${lesson.steps.length}${lesson.steps.some((s) => s.id) ? ` or ${lesson.steps.filter((s) => s.id).map((s) => s.id).join(', ')}` : ''}).`]);
      return;
    }
    const changedStep = this.step !== lesson.steps[index];
    this.index = index;
    this.step = lesson.steps[index];
    this.overrides = overrides;
    const mine = ++this.generation;
    const state = this.step.state;
    if (state.scene?.bvh) {
      this.statusEl.textContent = 'loading the motion…';
      void prepareBvh(this.entry.file, state).then(() => { if (mine === this.generation) this.render(changedStep); }, (err) => {
        if (mine === this.generation) this.render(changedStep, String((err as Error).message));
      });
      return;
    }
    this.render(changedStep);
  }

  private showMissing(lines: string[]): void {
    this.faultEl.hidden = false;
    this.faultEl.innerHTML = '';
    const pre = el('pre');
    pre.textContent = lines.join('\n');
    this.faultEl.append(pre);
    this.stepTitle.textContent = 'No such step';
    this.narration.textContent = '';
  }

  /** Everything for the current step and overrides. */
  private render(changedStep: boolean, loadError?: string): void {
    const t0 = performance.now();
    try { this.render_(changedStep, loadError); } finally { this.renderMs = performance.now() - t0; }
  }

  /** JS time of the last step render (ms), for the budget in the tests. */
  private renderMs = 0;

  private render_(changedStep: boolean, loadError?: string): void {
    const step = this.step!;
    const lesson = this.lesson;
    this.setPlaying(false);
    this.outcome = loadError
      ? { ok: false, state: step.state, message: `${this.entry.file}:${step.lineOf(['scene', 'bvh', 'file'])}: scene.bvh.file: ${loadError}` }
      : runLessonStep(this.entry.file, step, this.overrides, this.cache);
    const outcome = this.outcome;
    const { state } = outcome;

    // Header and narration.
    this.stepSel.value = String(step.number);
    this.openLink.href = `${location.pathname}${location.search}${lessonHash(lesson.meta.id, step.number, 'normal')}`;
    this.prevBtn.disabled = this.index === 0;
    this.nextBtn.disabled = this.index >= lesson.steps.length - 1;
    // Faults of the file (a broken later step, a repeated id): said on its last working step.
    const more = this.index === lesson.steps.length - 1 && this.entry.issues.length > 0;
    this.stepTitle.textContent = step.title ?? `Step ${step.number}`;
    this.stepTitle.dataset.step = String(step.number);
    document.title = `${lesson.meta.title} · ${step.number}. ${step.title ?? 'step'} · Kinelab`;
    const faults: string[] = [];
    if (!outcome.ok) faults.push(outcome.message);
    // A broken later step: say so on the last step that works.
    if (more) faults.push('The lesson file has faults; steps after this one may be missing:', ...issueLines(this.entry));
    this.faultEl.hidden = faults.length === 0;
    this.faultEl.textContent = '';
    if (faults.length) {
      const pre = el('pre');
      pre.textContent = faults.join('\n');
      this.faultEl.append(pre);
    }
    if (changedStep || !this.narrationView) {
      this.narrationView = mountNarration(this.narration, step.narration.text);
      if (changedStep && this.mode !== 'embed') this.text.scrollTop = 0;
    }

    const locked = new Set(state.lock);
    this.playbar.element.hidden = locked.has('playback') && this.mode !== 'embed';
    const contest = outcome.ok && (outcome.run.trace.kind === 'race' || outcome.run.trace.kind === 'batch');
    this.formulaBox.hidden = state.view.formula === 'none' && !contest;
    if (!outcome.ok) {
      this.scene?.dispose();
      this.scene = null;
      this.statusEl.textContent = 'This step cannot be run: see the message beside it.';
      this.stops = [0];
      this.position = 0;
      this.narrationView.update(() => undefined);
      this.formula.show([]);
      this.playbar.refresh();
      this.plotsEl.hidden = true;
      this.racePlotEl.hidden = true;
      this.closeTheta();
      this.afterStepChange(changedStep);
      return;
    }
    const { run } = outcome;

    // Scene: rebuilt only when the chain changes.
    const key = JSON.stringify(state.scene);
    if (!this.scene || this.scene.key !== key) {
      this.scene?.dispose();
      this.scene = new LessonScene(this.stage, key, run.skeleton, run, { onTarget: (x, y, z, done) => this.dragTarget(x, y, z, done) });
      this.stage.insertBefore(this.scene.canvas, this.stage.firstChild);
    }
    const solve = run.trace.kind === 'solve';
    this.solverSel.hidden = !solve || locked.has('solver') || this.mode === 'embed';
    if (state.solver) this.solverSel.value = state.solver.kind;

    // Playback stops and the cursor.
    this.granularity = state.run.granularity === 'iteration' ? 'iteration' : 'event';
    this.stops = stopsOf(run.trace, this.granularity, run.cursor);
    const t = this.overrides.t;
    const cursor = t === undefined ? run.cursor : Math.min(t, run.trace.events.length - 1);
    if (t !== undefined && !this.stops.includes(cursor)) this.stops = [...this.stops, cursor].sort((a, b) => a - b);
    this.position = stopAt(this.stops, cursor);

    this.updatePlots(state.view.plots, run);
    this.updateTheta(state.view.thetaSpace, run);
    this.updateLegend();
    this.showCursor();
    this.afterStepChange(changedStep);
  }

  private afterStepChange(changedStep: boolean): void {
    if (changedStep) {
      const s = this.step!;
      this.announcer.announce(`Step ${s.number} of ${this.lesson.steps.length}: ${s.title ?? ''}. ${this.outcome?.ok ? describeCursor(this.outcome.run.trace.events[this.stops[this.position]], this.stops[this.position], this.outcome.run.trace.events.length) : ''}`);
      this.projector?.stepChanged();
      this.embed?.report(this.reported ? 'step' : 'ready');
      this.reported = true;
    }
    expose(this);
  }

  /** Moves to step `index`: a new link (a history entry), shown by open() → show(). */
  goStep(index: number, overrides: StepOverrides = {}): void {
    const n = this.lesson.steps.length;
    const i = Math.max(0, Math.min(n - 1, index));
    if (i === this.index && overrides.t === this.overrides.t && this.step) return;
    const hash = lessonHash(this.lesson.meta.id, i + 1, this.mode, overrides, this.figure);
    if (this.mode === 'embed') {
      // An embed keeps no history: the slide deck's back button is not ours.
      history.replaceState(history.state, '', `${location.pathname}${location.search}${this.embed?.link(hash) ?? hash}`);
      this.show(i, String(i + 1), overrides);
    } else this.ctx.navigate(hash);
  }

  private setOverrides(o: StepOverrides): void {
    this.overrides = o;
    clearTimeout(this.urlTimer);
    this.writeLink();
    this.render(false);
  }

  private linkIsOurs(): boolean {
    const m = /^#\/lesson\/([^/?]+)(?:\/([^/?]+))?/.exec(location.hash);
    if (!m || decodeURIComponent(m[1]) !== this.lesson.meta.id) return false;
    if (m[2] === undefined) return this.index === 0;
    const ref = decodeURIComponent(m[2]);
    return ref === String(this.index + 1) || ref === this.lesson.steps[this.index]?.id;
  }

  // Someone else moved the link (a click, a typed link, the back button): a cursor write
  // still pending from this step would put the old step back over it, so drop it.
  private readonly onHashChange = (): void => {
    clearTimeout(this.urlTimer);
  };

  private writeLink(): void {
    // Write only over a link to the step this view shows: if the link already names
    // another step or page (a navigation this view has not caught up with yet), a write
    // from here would take the reader back.
    if (!this.linkIsOurs()) return;
    const hash = lessonHash(this.lesson.meta.id, this.index + 1, this.mode, this.overrides, this.figure);
    history.replaceState(history.state, '', `${location.pathname}${location.search}${this.embed?.link(hash) ?? hash}`);
  }

  // ---- cursor and playback ----

  private seek(i: number): void {
    this.position = Math.max(0, Math.min(this.stops.length - 1, i));
    const ev = this.stops[this.position];
    const own = this.outcome?.ok ? this.outcome.run.cursor : -1;
    this.overrides = { ...this.overrides, t: ev === own ? undefined : ev };
    this.showCursor();
    if (!this.playing) this.announceCursor();
    // The link follows the cursor, written at most every 150 ms while playing.
    clearTimeout(this.urlTimer);
    this.urlTimer = window.setTimeout(() => { if (!this.disposed) this.writeLink(); }, 150);
  }

  private announceCursor(): void {
    if (!this.outcome?.ok) return;
    const ev = this.outcome.run.trace.events;
    const i = this.stops[this.position];
    this.announcer.announce(describeCursor(ev[i], i, ev.length));
  }

  private setPlaying(on: boolean): void {
    const was = this.playing;
    clearInterval(this.playTimer);
    this.playing = on && this.stops.length > 1;
    if (this.playing) {
      if (this.position >= this.stops.length - 1) this.seek(0);
      const rate = (prefersReducedMotion() ? REDUCED_RATE : RATE) * this.speed;
      this.playTimer = window.setInterval(() => {
        if (this.position >= this.stops.length - 1) { this.setPlaying(false); return; }
        this.seek(this.position + 1);
      }, 1000 / rate);
    } else if (was) this.announceCursor();
    this.playbar.refresh();
    if (was !== this.playing) this.embed?.report('state');
  }

  private setGranularity(g: Granularity): void {
    if (!this.outcome?.ok) return;
    const at = this.stops[this.position];
    this.granularity = g;
    this.stops = stopsOf(this.outcome.run.trace, g, this.outcome.run.cursor);
    if (!this.stops.includes(at)) this.stops = [...this.stops, at].sort((a, b) => a - b);
    this.position = stopAt(this.stops, at);
    this.showCursor();
  }

  /** Draws the trace at the cursor: scene, narration's live values, formula, status, plots, θ-space. */
  private showCursor(): void {
    const o = this.outcome;
    if (!o || !o.ok) return;
    const { run, state } = o;
    const cursor = this.stops[this.position];
    const locked = new Set(state.lock);
    this.scene?.show(state, run, cursor, this.step!.own.highlight?.objects ?? [], !locked.has('target') && this.mode !== 'embed');
    this.narrationView?.update(liveValuesAt(run.trace, cursor));
    const f = lessonFormula({ state, trace: run.trace, cursor, skeleton: run.skeleton, problem: run.problem, terms: this.step!.own.highlight?.terms ?? [] });
    this.explainEl.textContent = f?.explain ?? '';
    this.formula.show(f?.rows ?? []);
    this.statusEl.innerHTML = statusHtml(run, cursor, state.view.formula === 'jacobian');
    if (run.trace.solve) this.plots.setCursor(plotX(run.trace.solve.events)[cursor] ?? 0);
    if (run.trace.race && !this.racePlotEl.hidden) this.racePlot?.setCursor(Number(run.trace.events[cursor]?.x ?? 0));
    this.theta?.setCursor(cursor);
    this.playbar.refresh();
    expose(this);
  }

  // ---- the student's changes ----

  private dragTarget(x: number, y: number, z: number, done: boolean): void {
    if (!this.outcome?.ok || this.outcome.state.lock.includes('target')) return;
    this.overrides = { ...this.overrides, target: [x, y, z], t: undefined };
    // While dragging, re-record once per frame; the trace of each position is not cached.
    if (!done) {
      if (this.dragTimer) return;
      this.dragTimer = requestAnimationFrame(() => {
        this.dragTimer = 0;
        if (this.disposed || !this.step) return;
        const out = runLessonStep(this.entry.file, this.step, this.overrides, new Map());
        if (!out.ok) return;
        this.outcome = out;
        this.stops = stopsOf(out.run.trace, this.granularity, out.run.cursor);
        this.position = stopAt(this.stops, out.run.cursor);
        this.showCursor();
      });
      return;
    }
    cancelAnimationFrame(this.dragTimer);
    this.dragTimer = 0;
    const q = (v: number) => Math.round(v * 1e4) / 1e4 + 0;
    this.setOverrides({ ...this.overrides, target: [q(x), q(y), q(z)], t: undefined });
  }

  // ---- plots and θ-space ----

  private updatePlots(wanted: readonly string[], run: StepRun): void {
    wanted = [...wanted];
    const solve = run.trace.solve;
    // An embed of the plots shows at least the error curve, whatever the step lists.
    if (this.mode === 'embed' && this.figure === 'plots' && wanted.length === 0) wanted = ['error'];
    const show = wanted.length > 0 && !!solve && (this.mode !== 'embed' || this.figure === 'plots');
    this.plotsEl.hidden = !show;
    this.updateRacePlot(wanted, run);
    if (!show || !solve) return;
    const trials = wanted.some((p) => p === 'lambda' || p === 'rho' || p === 'mu');
    this.plots.trialHost.parentElement!.hidden = !trials;
    this.plotsEl.classList.toggle('one', !trials);
    this.plots.errorHost.parentElement!.hidden = !wanted.includes('error') && trials;
    const xs = plotX(solve.events);
    const d: PlotSeries = { x: [], error: [], trialX: [], lambda: [], rho: [], accepted: [] };
    solve.events.forEach((e, i) => {
      if (e.endsIteration || i === 0) { d.x.push(xs[i]); d.error.push(e.error); }
      if (e.type === 'lm-trial') {
        d.trialX.push(xs[i]);
        d.lambda.push(typeof e.lambda === 'number' ? e.lambda : null);
        d.rho.push(typeof e.rho === 'number' && Number.isFinite(e.rho) ? e.rho : null);
        d.accepted.push(typeof e.accepted === 'boolean' ? e.accepted : null);
      }
    });
    this.plots.setData(d);
  }

  /** A race's error curves (event x of a race trace is position x on the shared axis). */
  private updateRacePlot(wanted: readonly string[], run: StepRun): void {
    const race = run.trace.race;
    const show = !!race && wanted.includes('error') && (this.mode !== 'embed' || this.figure === 'plots');
    this.racePlotEl.hidden = !show;
    if (!show || !race) return;
    if (!this.racePlot) {
      const wrap = el('div', 'plot');
      const h = el('h3');
      this.racePlotHost = el('div');
      wrap.append(h, this.racePlotHost);
      this.racePlotEl.append(wrap);
      this.racePlot = new RacePlot(this.racePlotHost, (x) => this.seekToRaceX(x));
    }
    const align = String(run.trace.summary.align ?? 'iteration') as AlignMeasure;
    const measure = align === 'function' ? 'function evaluations' : align === 'jacobian' ? 'Jacobian evaluations' : 'iterations';
    this.racePlotEl.querySelector('h3')!.textContent = `error ‖r‖ of every method against ${measure} (log scale)`;
    this.racePlot.setData(raceSeries(race, align), race.entries.map((e) => methodColors[e.kind]), race.entries.map((e) => methodShort[e.kind]), measure);
  }

  private seekToRaceX(x: number): void {
    if (!this.outcome?.ok) return;
    const ev = this.outcome.run.trace.events;
    let best = 0;
    for (let p = 0; p < this.stops.length; p++) if (Math.abs(Number(ev[this.stops[p]]?.x ?? 0) - x) < Math.abs(Number(ev[this.stops[best]]?.x ?? 0) - x)) best = p;
    this.setPlaying(false);
    this.seek(best);
  }

  private seekToX(x: number): void {
    if (!this.outcome?.ok || !this.outcome.run.trace.solve) return;
    const xs = plotX(this.outcome.run.trace.solve.events);
    let best = 0;
    for (let p = 0; p < this.stops.length; p++) if (Math.abs(xs[this.stops[p]] - x) < Math.abs(xs[this.stops[best]] - x)) best = p;
    this.setPlaying(false);
    this.seek(best);
  }

  private updateTheta(spec: boolean | { dofs: [string, string] }, run: StepRun): void {
    const problem = run.problem;
    const trace = run.trace.solve;
    // An embed of the θ-space shows it for any solve with two or more moving DOFs.
    const asked = spec !== false || (this.mode === 'embed' && this.figure === 'theta-space');
    const wanted = asked && !!problem && !!trace && problem.n >= 2 && (this.mode !== 'embed' || this.figure === 'theta-space');
    if (!wanted || !problem || !trace) { this.closeTheta(); return; }
    let dofs: [number, number] = [problem.dofs[0], problem.dofs[1]];
    if (typeof spec === 'object') {
      const a = run.skeleton.dofs.findIndex((d) => d.name === spec.dofs[0]);
      const b = run.skeleton.dofs.findIndex((d) => d.name === spec.dofs[1]);
      if (a >= 0 && b >= 0) dofs = [a, b];
    }
    const cursor = this.stops[this.position];
    const key = JSON.stringify([this.step!.state.scene, problem.effectors[0].target, dofs, Array.from(run.theta0)]);
    this.thetaHost.hidden = false;
    this.figures.classList.add('with-theta');
    if (this.theta && key === this.thetaKey) { this.theta.setTrace(trace, cursor); return; }
    this.closeTheta();
    this.thetaHost.hidden = false;
    this.figures.classList.add('with-theta');
    this.thetaKey = key;
    this.theta = mountThetaSpacePanel(this.thetaHost, {
      problem, trace, cursor, dofs, theta: run.theta0, resolution: 160,
      onStartPose: () => this.ctx.toast('In a lesson the start pose is the step\'s own: open the θ-space view (#/theta-space) to start from anywhere.'),
    });
  }

  private closeTheta(): void {
    this.theta?.dispose();
    this.theta = null;
    this.thetaKey = '';
    this.thetaHost.textContent = '';
    this.thetaHost.hidden = true;
    this.figures.classList.remove('with-theta');
  }

  private updateLegend(): void {
    if (!this.outcome?.ok) { this.legend.innerHTML = ''; return; }
    const { state, run } = this.outcome;
    const ov = new Set(state.view.overlays);
    const sw = (c: string, t: string) => `<span class="sw" style="background:${c}"></span>${t}`;
    if (run.trace.kind === 'race' && run.trace.race) {
      // The figure is one arm per method, in the method's colour (scene-host.ts): say which is which.
      const names = (run.trace.summary.contestants as string[] | undefined) ?? [];
      let race = '';
      run.trace.race.entries.forEach((e, i) => {
        const label = names[i] && names[i] !== e.kind.replace(/-/g, '_') ? `${methodShort[e.kind]} (${escapeHtml(names[i])})` : methodShort[e.kind];
        race += sw(methodColors[e.kind], label);
      });
      this.legend.innerHTML = race + (run.problem ? sw(palette.target, 'target x̃') : '');
      return;
    }
    if (run.trace.kind === 'batch' && run.trace.batch) {
      // The dots are the batch's targets so far, by outcome (scene-host.ts).
      const seen = new Set(batchDots(run.trace.batch).colours);
      let batch = sw(palette.target, 'target: every method converged');
      for (const sv of run.trace.batch.solvers) if (seen.has(methodColors[sv.kind])) batch += sw(methodColors[sv.kind], `missed by ${methodShort[sv.kind]} only`);
      if (seen.has(palette.step)) batch += sw(palette.step, 'missed by several');
      this.legend.innerHTML = sw(palette.effector, 'effector (start pose)') + batch;
      return;
    }
    let html = sw(palette.effector, 'effector');
    if (run.problem) html += sw(palette.target, 'target x̃');
    if (run.trace.kind === 'solve') {
      if (ov.has('residual')) html += sw(palette.residual, 'residual r');
      if (ov.has('jacobian')) html += sw(palette.jacobian, 'columns of J');
      if (ov.has('ghost') || ov.has('step')) html += sw(palette.step, 'ghost: the other end of the step Δθ');
      if (ov.has('ccd-vectors')) html += sw(palette.effector, 'e: joint → effector') + sw(palette.target, 't: joint → target');
    }
    if (ov.has('frames')) html += sw(palette.axisX, 'x') + sw(palette.axisY, 'y') + sw(palette.axisZ, 'z axes of each frame');
    if (ov.has('workspace')) html += sw(palette.reachable, 'reachable') + sw(palette.unreachable, 'unreachable');
    this.legend.innerHTML = html;
  }

  // ---- keys ----

  private key(e: KeyboardEvent): void {
    const t = e.target as HTMLElement | null;
    if (t && t.closest('input, select, textarea, [contenteditable="true"]')) return;
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (this.projector?.isBlank) {
      if (this.projector.handleKey(e)) e.preventDefault();
      return;
    }
    const present = this.mode === 'present';
    const trace = !(this.outcome?.state.lock.includes('playback'));
    const k = e.key;
    let handled = true;
    if ((k === 'ArrowRight' && e.shiftKey) || k === '.') { if (trace) this.seekBy(1); }
    else if ((k === 'ArrowLeft' && e.shiftKey) || k === ',') { if (trace) this.seekBy(-1); }
    else if (k === 'ArrowRight' || k === 'PageDown' || (k === ' ' && present)) this.goStep(this.index + 1);
    else if (k === 'ArrowLeft' || k === 'PageUp') this.goStep(this.index - 1);
    else if (k === ' ') { if (trace) this.setPlaying(!this.playing); }
    else if (k === 'Home') { if (trace) { this.setPlaying(false); this.seek(0); } }
    else if (k === 'End') { if (trace) { this.setPlaying(false); this.seek(this.stops.length - 1); } }
    else handled = this.projector?.handleKey(e) ?? false;
    if (handled) e.preventDefault();
  }

  private seekBy(d: number): void {
    this.setPlaying(false);
    this.seek(this.position + d);
  }

  // ---- for embeds and tests ----

  private embedState(): EmbedState {
    const s = this.step;
    const ev = this.outcome?.ok ? this.outcome.run.trace.events.length : 0;
    return {
      lesson: this.lesson.meta.id, step: this.index + 1, id: s?.id ?? null, title: s?.title ?? null,
      count: this.lesson.steps.length, t: this.stops[this.position] ?? 0, events: ev, playing: this.playing,
    };
  }

  probe() {
    const o = this.outcome;
    const cursor = this.stops[this.position] ?? 0;
    const e = o?.ok ? o.run.trace.events[cursor] : undefined;
    return {
      lesson: this.lesson.meta.id, step: this.index + 1, count: this.lesson.steps.length, id: this.step?.id ?? null,
      mode: this.mode, ok: !!o?.ok, fault: o && !o.ok ? o.message : null, cursor, stops: this.stops.length, position: this.position,
      events: o?.ok ? o.run.trace.events.length : 0, error: typeof e?.error === 'number' ? e.error : null,
      eventType: e?.type ?? null, playing: this.playing, announced: this.announcer.last,
      theta: !!this.theta, canvas: !!this.scene, title: this.step?.title ?? null, renderMs: this.renderMs,
      racePoses: this.scene?.racePosesShown ?? [], batchTargets: this.scene?.batchTargetsShown ?? 0, legend: this.legend.textContent ?? '',
      steps: this.lesson.steps.map((x) => ({ number: x.number, id: x.id ?? null, title: x.title ?? null })),
    };
  }

  dispose(): void {
    this.disposed = true;
    clearInterval(this.playTimer);
    clearTimeout(this.urlTimer);
    cancelAnimationFrame(this.dragTimer);
    document.removeEventListener('keydown', this.onKey);
    window.removeEventListener('hashchange', this.onHashChange);
    this.closeTheta();
    this.scene?.dispose();
    this.plots.dispose();
    this.racePlot?.dispose();
    this.playbar.dispose();
    this.projector?.dispose();
    this.embed?.dispose();
    this.announcer.dispose();
    this.root.remove();
    const w = window as unknown as { kinelab?: Record<string, unknown> };
    if (w.kinelab?.lesson === this) delete w.kinelab.lesson;
  }
}

function statusHtml(run: StepRun, cursor: number, jacobianStep = false): string {
  const trace = run.trace;
  const e = trace.events[cursor];
  if (!e) return '';
  // A step about J shows the pose J was taken at (scene-host.ts): the start of the
  // iteration, not the solver's result. The line names that pose and its error, not the solver.
  if (jacobianStep && trace.kind === 'solve' && cursor > 0 && e.J !== undefined && trace.solve) {
    const at = trace.solve.events[cursor - 1];
    const where = at.type === 'start' ? 'the start pose θ₀' : `the pose after iteration ${at.iteration}`;
    return `Jacobian J at ${where} · <span class="err">error ${textNumber(at.error, 3)}</span>`;
  }
  if (trace.kind === 'clip' || trace.kind === 'race' || trace.kind === 'batch') {
    const what = trace.kind === 'clip' ? 'BVH clip' : trace.kind === 'race' ? `race of ${((trace.summary.contestants as string[]) ?? []).join(', ')}` : 'batch';
    return `${what} · ${describeStop(trace, cursor)}`;
  }
  if (trace.kind !== 'solve') {
    const name = e.type === 'start' ? 'start' : `joint ${String(e.name)}`;
    const what = trace.kind === 'fk' ? 'FK root to leaf' : 'FK leaf to root';
    return `${what} · ${name}`;
  }
  const last = cursor === trace.events.length - 1;
  const status = String(trace.summary.status);
  const cls = status === 'converged' ? 'converged' : 'failed';
  const kind = String(trace.summary.solver) as keyof typeof methodLabels;
  return `${methodLabels[kind] ?? kind} · <span class="err">error ${textNumber(typeof e.error === 'number' ? e.error : NaN, 3)}</span> · `
    + (last ? `<span class="st ${cls}">${status}</span>` : `iteration ${String(e.iteration)} of ${String(trace.summary.iterations)}`);
}

function expose(v: LessonView): void {
  const w = window as unknown as { kinelab?: Record<string, unknown> };
  w.kinelab ??= {};
  w.kinelab.lesson = v;
}
