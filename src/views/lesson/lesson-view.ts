/**
 * One lesson on screen, in normal, presenter or embed mode: the step's narration (live values follow the cursor),
 * its 3D figure, trace playback, the formula panel with the numbers at the cursor, plots, θ-space, step navigation,
 * the embed API or the projector (embed-or-projector.ts). Each is a module of its own; this class puts them together
 * and keeps the step, its run and the reader's changes.
 */
import type { ViewContext } from '../view';
import type { Lesson, LessonStep, StepRun } from '../../lessons';
import { eventName } from '../../explain/describe';
import { PlaybackBar } from '../../ui/playback-bar';
import { mountNarration, liveValuesAt } from '../../ui/lesson/narration';
import { createAnnouncer, type Announcer } from '../../ui/a11y/announcer';
import { cursorAnnouncement, stepAnnouncement } from './announce';
import type { Projector } from '../../ui/presenter/projector';
import type { EmbedApi } from '../../ui/embed/api';
import type { LessonEntry } from '../../ui/lesson-catalog/library';
import { lessonHash, type LessonLink, type StepOverrides } from '../../ui/lesson-catalog/link';
import { prepareBvh, runLessonStep, type StepOutcome } from '../../ui/lesson-catalog/run-step';
import { connectEmbedOrProjector } from './embed-or-projector';
import { LessonScene } from './scene-host';
import { lessonFormula } from './formulas';
import { buildLayout, showFaults, showStepHead, type LessonLayout } from './layout';
import { listenLessonKeys } from './keys';
import { LinkSync } from './link-sync';
import { LessonPlayback } from './playback';
import { LessonPlots } from './lesson-plots';
import { LessonThetaHost } from './theta-host';
import { renderLegend } from '../../ui/legend';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { lessonLegend } from './legend';
import { statusHtml } from './status-line';
import { bvhLoadFault, missingStepFaults, stepFaults } from './step-faults';
import { LessonPredict } from './predict-panel';
import { t as words } from '../../i18n';

export class LessonView {
  private readonly lesson: Lesson;
  private readonly layout: LessonLayout;
  private readonly playback: LessonPlayback;
  private readonly playbar: PlaybackBar;
  private readonly plots: LessonPlots;
  private readonly theta: LessonThetaHost;
  private readonly link: LinkSync;
  private readonly announcer: Announcer;
  private readonly projector: Projector | null;
  private readonly embed: EmbedApi | null;
  private readonly cache = new Map<string, StepRun>();
  private readonly stopKeys: () => void;
  private readonly predict: LessonPredict;
  private scene: LessonScene | null = null;
  private narrationView: ReturnType<typeof mountNarration> | null = null;
  private index = 0;
  private step: LessonStep | null = null;
  private outcome: StepOutcome | null = null;
  private overrides: StepOverrides = {};
  private dragTimer = 0;
  private disposed = false;
  private reported = false;
  private generation = 0;
  /** JS time of the last step render (ms), for the budget in the tests. */
  private renderMs = 0;
  readonly mode: LessonLink['mode'];
  private readonly figure: LessonLink['figure'];

  constructor(
    private readonly ctx: ViewContext,
    private readonly entry: LessonEntry,
    link: LessonLink,
  ) {
    this.lesson = entry.lesson!;
    this.mode = link.mode;
    this.figure = link.figure;
    const L = (this.layout = buildLayout(this.lesson, link, {
      goStep: (i) => this.goStep(i),
      index: () => this.index,
      togglePresent: () => {
        const mode = this.mode === 'present' ? 'normal' : 'present';
        this.ctx.navigate(lessonHash(this.lesson.meta.id, this.index + 1, mode, this.overrides));
      },
      openNotes: () => this.projector?.openNotes(),
      setSolver: (solver) => this.setOverrides({ ...this.overrides, solver, t: undefined }),
    }));
    this.playback = new LessonPlayback({
      onMove: (i, playing) => this.moved(i, playing),
      onPlaying: (on) => this.playingChanged(on),
      eventName: () => eventName(this.outcome?.ok ? this.outcome.state.solver?.kind : undefined),
    });
    // The bar's own keys are off (a detached target): this view maps the keys itself (keys.ts).
    this.playbar = new PlaybackBar(this.playback.model(), document.createElement('div'));
    this.playbar.element.classList.add('lv-playbar');
    L.figures.after(this.playbar.element);
    const pick = (stopAt: (stops: ArrayLike<number>) => number) => this.playback.seekStop(stopAt(this.playback.stops));
    this.plots = new LessonPlots(L.plotsEl, L.racePlotEl, link, pick);
    this.theta = new LessonThetaHost(L.thetaHost, L.figures, link, (m) => this.ctx.toast(m));
    this.predict = new LessonPredict(this.mode, L, {
      scene: () => this.scene?.scene,
      redraw: () => this.render(false),
    });
    this.ctx.root.appendChild(L.root);
    this.announcer = createAnnouncer(L.root);
    this.link = new LinkSync(this.lesson, link, (hash) => this.embed?.link(hash) ?? hash);

    const remote = connectEmbedOrProjector(this.mode, {
      lesson: this.lesson,
      index: () => this.index,
      step: () => this.step,
      goStep: (i, overrides) => this.goStep(i, overrides),
      cursor: () => ({
        t: this.playback.index,
        events: this.outcome?.ok ? this.outcome.run.trace.events.length : 0,
        playing: this.playback.playing,
      }),
      play: () => this.playback.play(),
      pause: () => this.playback.pause(),
      fit: { root: L.root, box: L.text, formulaBox: L.formulaBox, toggle: L.formulaToggle },
    });
    this.embed = remote.embed;
    this.projector = remote.projector;
    this.stopKeys = listenLessonKeys({
      present: this.mode === 'present',
      projector: this.projector,
      canPlay: () => !this.predict.held && !this.outcome?.state.lock.includes('playback'),
      nextStep: () => this.goStep(this.index + 1),
      prevStep: () => this.goStep(this.index - 1),
      stepTrace: (d) => this.playback.step(d),
      togglePlay: () => this.playback.setPlaying(!this.playback.playing),
      first: () => this.playback.first(),
      last: () => this.playback.last(),
    });
    exposeView('lesson', this);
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
      showFaults(this.layout, missingStepFaults(this.entry, ref));
      this.layout.stepTitle.textContent = words().lesson.noSuchStep;
      this.layout.narration.textContent = '';
      return;
    }
    const changedStep = this.step !== lesson.steps[index];
    this.index = index;
    this.step = lesson.steps[index];
    this.overrides = overrides;
    const mine = ++this.generation;
    const state = this.step.state;
    if (state.scene?.bvh) {
      this.layout.statusEl.textContent = words().lesson.loadingMotion;
      void prepareBvh(this.entry.file, state).then(
        () => {
          if (mine === this.generation) this.render(changedStep);
        },
        (err) => {
          if (mine === this.generation) this.render(changedStep, err instanceof Error ? err.message : String(err));
        },
      );
      return;
    }
    this.render(changedStep);
  }

  /** Everything for the current step and overrides. */
  private render(changedStep: boolean, loadError?: string): void {
    const t0 = performance.now();
    try {
      this.render_(changedStep, loadError);
    } finally {
      this.renderMs = performance.now() - t0;
    }
  }

  private render_(changedStep: boolean, loadError?: string): void {
    const step = this.step!;
    const lesson = this.lesson;
    const L = this.layout;
    this.playback.pause();
    this.outcome = loadError
      ? { ok: false, state: step.state, message: bvhLoadFault(this.entry.file, step, loadError) }
      : runLessonStep(this.entry.file, step, this.overrides, this.cache);
    const outcome = this.outcome;
    const { state } = outcome;

    // Header and narration.
    showStepHead(L, lesson, this.index);
    showFaults(L, stepFaults(this.entry, this.index, outcome.ok ? null : outcome.message));
    if (changedStep || !this.narrationView) {
      this.narrationView = mountNarration(L.narration, step.narration.text);
      if (changedStep && this.mode !== 'embed') L.text.scrollTop = 0;
    }

    const locked = new Set(state.lock);
    this.playbar.element.hidden = locked.has('playback') && this.mode !== 'embed';
    this.predict.showStep(String(this.index), step.own.predict, outcome.ok ? outcome.run : null);
    const contest = outcome.ok && (outcome.run.trace.kind === 'race' || outcome.run.trace.kind === 'batch');
    L.formulaBox.hidden = state.view.formula === 'none' && !contest;
    if (!outcome.ok) {
      this.scene?.dispose();
      this.scene = null;
      L.statusEl.textContent = words().lesson.cannotRun;
      this.playback.load(null, 'iteration', 0, 0);
      this.narrationView.update(() => undefined);
      L.formula.show([]);
      this.playbar.refresh();
      this.plots.update([], null);
      this.theta.close();
      this.afterStepChange(changedStep);
      return;
    }
    const { run } = outcome;

    // Scene: rebuilt only when the chain changes.
    const key = JSON.stringify(state.scene);
    if (!this.scene || this.scene.key !== key) {
      this.scene?.dispose();
      const onTarget = (x: number, y: number, z: number, done: boolean) => this.dragTarget(x, y, z, done);
      this.scene = new LessonScene(L.stage, key, run.skeleton, run, { onTarget });
      L.stage.insertBefore(this.scene.canvas, L.stage.firstChild);
    }
    L.solverSel.hidden = run.trace.kind !== 'solve' || locked.has('solver') || this.mode === 'embed';
    if (state.solver) L.solverSel.value = state.solver.kind;

    // The cursor: the link's position, else the step's own.
    const t = this.overrides.t;
    const cursor = this.predict.held ? 0 : t === undefined ? run.cursor : Math.min(t, run.trace.events.length - 1);
    this.playback.load(run.trace, state.run.granularity === 'iteration' ? 'iteration' : 'event', run.cursor, cursor);

    this.plots.update(state.view.plots, run, state.view.raceAxis);
    this.theta.update(state.view.thetaSpace, step, run, this.playback.index);
    renderLegend(L.legend, lessonLegend(state, run));
    this.showCursor();
    this.predict.holdBack(this.playbar.element);
    this.afterStepChange(changedStep);
  }

  private afterStepChange(changedStep: boolean): void {
    if (changedStep) {
      const events = this.outcome?.ok ? this.outcome.run.trace.events : null;
      this.announcer.announce(stepAnnouncement(this.step!, this.lesson.steps.length, events, this.playback.index));
      this.projector?.stepChanged();
      this.embed?.report(this.reported ? 'step' : 'ready');
      this.reported = true;
    }
    exposeView('lesson', this);
  }

  /** Moves to step `index`: a new link (a history entry), shown by open() → show(). */
  goStep(index: number, overrides: StepOverrides = {}): void {
    const n = this.lesson.steps.length;
    const i = Math.max(0, Math.min(n - 1, index));
    if (i === this.index && overrides.t === this.overrides.t && this.step) return;
    const hash = this.link.hash(i, overrides);
    if (this.mode === 'embed') {
      // An embed keeps no history: the slide deck's back button is not ours.
      this.link.replace(hash);
      this.show(i, String(i + 1), overrides);
    } else this.ctx.navigate(hash);
  }

  private setOverrides(o: StepOverrides): void {
    this.overrides = o;
    this.link.write(this.index, o);
    this.render(false);
  }

  /** Writes the step and the cursor (`moved` keeps it in the overrides) into the link now, not 150 ms later. */
  persist(): void {
    if (this.step) this.link.write(this.index, this.overrides);
  }

  // ---- cursor and playback ----

  /** The cursor moved: the link's `t` follows it (the step's own cursor needs none). */
  private moved(index: number, playing: boolean): void {
    const own = this.outcome?.ok ? this.outcome.run.cursor : -1;
    this.overrides = { ...this.overrides, t: index === own ? undefined : index };
    this.showCursor();
    if (!playing) this.announceCursor();
    this.link.later(() => ({ index: this.index, overrides: this.overrides }));
  }

  private playingChanged(playing: boolean): void {
    if (!playing) this.announceCursor();
    this.playbar.refresh();
    this.embed?.report('state');
  }

  private announceCursor(): void {
    if (this.outcome?.ok)
      this.announcer.announce(cursorAnnouncement(this.outcome.run.trace.events, this.playback.index));
  }

  /** Draws the trace at the cursor: scene, narration's live values, formula, status, plots, θ-space. */
  private showCursor(): void {
    const o = this.outcome;
    if (!o || !o.ok) return;
    const { run, state } = o;
    const L = this.layout;
    const cursor = this.playback.index;
    const step = this.step!;
    const locked = new Set(state.lock);
    const editable = !locked.has('target') && this.mode !== 'embed' && !this.predict.held;
    this.scene?.show(state, run, cursor, step.own.highlight?.objects ?? [], editable);
    this.narrationView?.update(liveValuesAt(run.trace, cursor));
    const terms = step.own.highlight?.terms ?? [];
    const f = lessonFormula({ state, trace: run.trace, cursor, skeleton: run.skeleton, problem: run.problem, terms });
    L.explainEl.textContent = f?.explain ?? '';
    L.formula.show(f?.rows ?? []);
    L.statusEl.innerHTML = statusHtml(run, cursor, state.view.formula === 'jacobian');
    this.plots.setCursor(cursor);
    this.theta.setCursor(cursor);
    this.playbar.refresh();
    exposeView('lesson', this);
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
        this.playback.load(out.run.trace, this.playback.granularity, out.run.cursor, out.run.cursor);
        this.showCursor();
      });
      return;
    }
    cancelAnimationFrame(this.dragTimer);
    this.dragTimer = 0;
    const q = (v: number) => Math.round(v * 1e4) / 1e4 + 0;
    this.setOverrides({ ...this.overrides, target: [q(x), q(y), q(z)], t: undefined });
  }

  // ---- for tests ----

  probe() {
    const o = this.outcome;
    const cursor = this.playback.index;
    const e = o?.ok ? o.run.trace.events[cursor] : undefined;
    return {
      lesson: this.lesson.meta.id,
      step: this.index + 1,
      count: this.lesson.steps.length,
      id: this.step?.id ?? null,
      mode: this.mode,
      ok: !!o?.ok,
      fault: o && !o.ok ? o.message : null,
      cursor,
      stops: this.playback.stopCount,
      position: this.playback.stop,
      events: o?.ok ? o.run.trace.events.length : 0,
      error: typeof e?.error === 'number' ? e.error : null,
      eventType: e?.type ?? null,
      playing: this.playback.playing,
      announced: this.announcer.last,
      theta: this.theta.shown,
      canvas: !!this.scene,
      title: this.step?.title ?? null,
      renderMs: this.renderMs,
      racePoses: this.scene?.racePosesShown ?? [],
      predict: this.predict.probe(),
      batchTargets: this.scene?.batchTargetsShown ?? 0,
      legend: this.layout.legend.textContent ?? '',
      steps: this.lesson.steps.map((x) => ({ number: x.number, id: x.id ?? null, title: x.title ?? null })),
    };
  }

  dispose(): void {
    this.disposed = true;
    this.playback.dispose();
    this.link.dispose();
    cancelAnimationFrame(this.dragTimer);
    this.stopKeys();
    this.theta.close();
    this.predict.dispose();
    this.scene?.dispose();
    this.plots.dispose();
    this.playbar.dispose();
    this.projector?.dispose();
    this.embed?.dispose();
    this.announcer.dispose();
    this.layout.root.remove();
    withdrawView('lesson', this);
  }
}
