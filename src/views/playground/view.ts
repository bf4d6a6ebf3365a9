/**
 * #/playground: a chain, a target, a solver. Drag the target (or move it with the arrow keys) and the chosen
 * solver re-solves every frame; let go and the solve from the start pose θ₀ is recorded and can be played back
 * event by event, with the method's state drawn in the scene, its formula with numbers, and its plots.
 * FK mode instead gives a slider per DOF and shows Q_i and p_i.
 *
 * Everything on screen is in the link (url-state.ts, link-sync.ts), so a copied link reopens it. This file
 * puts the parts together: the page (layout.ts), the 3D view (scene-host.ts), moving the target (target-drag.ts,
 * keyboard.ts), the playback cursor (playback.ts), what is drawn at the cursor (cursor-drawing.ts), the plots
 * (plot-series.ts), the legend (legend.ts), the status line (status.ts), the formulas (formulas.ts), J's
 * conditioning (conditioning-view.ts), FK mode's sliders (fk-mode.ts) and the parameter panel (controls.ts).
 */
import type { ChainPreset } from '../../explain/chains';
import { chainKeyOf } from '../../explain/custom-chain';
import { mountBuilders, presetOfLink } from './builders';
import { applyExtraEffectors, showExtraTargets } from './effector-editor';
import { PLAYGROUND_OVERLAYS, type PlaygroundOverlay } from '../../explain/overlays';
import { FormulaPanel } from '../../ui/formula-panel';
import type { ParamsPanel } from '../../ui/params-panel';
import { PlaybackBar } from '../../ui/playback-bar';
import { TracePlots } from '../../ui/plots';
import type { Route } from '../../ui/route';
import type { View, ViewContext } from '../view';
import { ConditioningView } from './conditioning-view';
import { createControls } from './controls';
import { CursorDrawing } from './cursor-drawing';
import { FkMode } from './fk-mode';
import { Formulas } from './formulas';
import { targetNudge } from './keyboard';
import { buildLayout, showMode, type PlaygroundLayout } from './layout';
import { renderLegend } from '../../ui/legend';
import { legendItems } from './legend';
import { LinkSync } from './link-sync';
import { OrientationTarget } from './orientation-target';
import { PlaygroundPlayback } from './playback';
import { nearestStop } from '../../ui/plot-series';
import { playgroundPlotSeries } from './plot-series';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { playgroundProbe } from './probe';
import { startPoseDegrees } from './start-pose';
import { PlaygroundScene } from './scene-host';
import { PlaygroundSession, fromDegrees, toDegrees } from './session';
import { TargetDrag } from './target-drag';
import { panelOptions, withOption } from './unset-options';
import { ThetaSpaceHost } from './theta-host';
import { baseState, type Mode, type PlaygroundState } from './url-state';
import { t } from '../../i18n';

export function mount(ctx: ViewContext): View {
  let pg: Playground | null = new Playground(ctx, ctx.route);
  return {
    update(route: Route) {
      // A link for another chain rebuilds the scene; otherwise the state is applied in place.
      if (pg && chainKeyOf(route.query) === pg.key) pg.apply(route);
      else {
        pg?.dispose();
        pg = new Playground(ctx, route);
      }
    },
    // Before the view is mounted again in another language: the link takes what it has not yet written.
    persist: () => pg?.link.flush(),
    unmount() {
      pg?.dispose();
      pg = null;
    },
  };
}

class Playground {
  readonly preset: ChainPreset;
  readonly key: string;
  private state: PlaygroundState;
  readonly link: LinkSync;
  private readonly session: PlaygroundSession;
  private readonly layout: PlaygroundLayout;
  private readonly scene: PlaygroundScene;
  private readonly drag: TargetDrag;
  private readonly playback: PlaygroundPlayback;
  private readonly playbar: PlaybackBar;
  private readonly plots: TracePlots;
  private readonly drawing: CursorDrawing;
  private readonly formula = new FormulaPanel();
  private readonly formulas: Formulas;
  private readonly fkMode: FkMode;
  private readonly conditioning: ConditioningView;
  private readonly params: ParamsPanel;
  private readonly theta: ThetaSpaceHost;
  private readonly orient: OrientationTarget;
  private readonly unsubscribe: () => void;
  private keyStep = 0.05;
  private readonly restart = () => {
    this.state.cursor = -1;
    this.resolve();
  };

  constructor(
    private readonly ctx: ViewContext,
    route: Route,
  ) {
    const { preset, error: chainError } = presetOfLink(route, ctx);
    this.preset = preset;
    this.key = chainKeyOf(route.query);
    const { skeleton } = preset;
    this.link = new LinkSync(ctx, baseState(preset), skeleton.dofCount);
    const state = (this.state = this.link.read(route));
    this.session = new PlaygroundSession(preset, state.solver, state.options, state.limits, state.target);
    const effError = applyExtraEffectors(this.session, state);

    this.playback = new PlaygroundPlayback({
      onMove: () => this.onCursorMove(),
      onPlaying: () => this.onPlaying(),
      onGranularity: (g) => {
        this.state.granularity = g;
        this.drawing.show(this.state);
        this.saveUrl();
      },
    });
    this.playbar = new PlaybackBar(this.playback.model);
    this.theta = new ThetaSpaceHost({
      onStartPose: (theta) => {
        this.state.theta0Deg = toDegrees(preset, theta);
        this.state.cursor = -1;
        this.resolve();
      },
      onDofs: (d) => {
        this.state.thetaDofs = d;
        this.saveUrl();
        this.drawing.thetaSpace(this.state);
      },
      onError: (m) => ctx.toast(m, 'error'),
    });
    this.layout = buildLayout({
      theta: this.theta.element,
      playbar: this.playbar.element,
      formula: this.formula.element,
      onMode: (m) => this.setMode(m),
    });
    ctx.root.appendChild(this.layout.root);
    this.formulas = new Formulas(this.layout.explain, this.formula, preset);

    this.drag = new TargetDrag(this.session, {
      canMove: () => this.state.mode === 'ik',
      overlays: () => this.state.overlays,
      onBegin: () => {
        this.playback.pause();
        this.conditioning.clear();
      },
      onEnd: (theta0Deg, target) => {
        this.state.theta0Deg = theta0Deg;
        this.state.target = target;
        this.orient.endDrag();
        this.state.cursor = -1;
        this.resolve();
      },
      status: (html) => {
        this.layout.status.innerHTML = html;
      },
      toast: (m) => ctx.toast(m, 'error'),
    });
    this.scene = new PlaygroundScene(
      this.layout.stage,
      this.layout.hud,
      preset,
      fromDegrees(preset, state.theta0Deg),
      state.target,
      this.drag.handle,
    );
    this.drag.attach(this.scene);
    showExtraTargets(this.scene.chain, this.session.problem);
    this.scene.canvas.addEventListener('keydown', (e) => this.onCanvasKey(e));
    this.unsubscribe = this.scene.chain.onFrame(() => this.drag.frame());
    this.conditioning = new ConditioningView(this.scene, preset, this.session.problem);

    this.fkMode = new FkMode(this.layout.fk, preset, {
      scene: this.scene,
      conditioning: this.conditioning,
      status: this.layout.status,
      state: () => this.state,
      problem: () => this.session.problem,
      onStartPose: () => this.saveUrl(),
      refreshFormulas: () => this.drawing.formulas(this.state),
    });
    this.params = this.createParams();
    const { problem } = this.session;
    mountBuilders(this.layout.gui, ctx, { preset, chainError, effError, problem, state: () => this.state });
    this.plots = new TracePlots(this.layout.plots, (x) => this.seekToPlotX(x));
    this.drawing = new CursorDrawing({
      preset,
      session: this.session,
      layout: this.layout,
      scene: this.scene,
      playback: this.playback,
      playbar: this.playbar,
      plots: this.plots,
      formulas: this.formulas,
      fkMode: this.fkMode,
      conditioning: this.conditioning,
      theta: this.theta,
      jacobianHost: { gui: this.params.gui, guiHost: this.layout.gui, onChange: () => this.saveUrl() },
    });

    this.orient = new OrientationTarget(this.layout, this.scene, this.session, () => this.state, this.restart);
    this.applyOverlays();
    this.setMode(state.mode, false);
    this.resolve(state.cursor);
    exposeView('playground', this);
    // The budget script measures "interactive" as this mark: the chain is drawn and the target can be dragged.
    this.scene.chain.viewport.renderNow();
    performance.mark('kinelab:interactive');
  }

  private createParams(): ParamsPanel {
    const spec = {
      preset: this.preset,
      problem: this.session.problem,
      state: this.state,
      options: this.safeOptions(),
      keyStep: this.keyStep,
    };
    const { restart } = this;
    return createControls(this.layout.gui, this.ctx, spec, {
      onChain: (id) => this.ctx.navigate(`#/playground?chain=${encodeURIComponent(id)}`),
      onSolver: (kind) => {
        this.state.solver = kind;
        this.updateLegend();
        this.state.options = {};
        restart();
        this.params.setSolverOptions(this.safeOptions());
      },
      onOption: (name, value) => {
        this.state.options = withOption(this.state.solver, this.state.options, name, value);
        restart();
      },
      onLimits: (on) => {
        this.state.limits = on;
        restart();
      },
      onOverlay: (o, on) => this.setOverlay(o, on),
      onKeyStep: (s) => {
        this.keyStep = s;
      },
      onResetCamera: () => this.scene.chain.resetCamera(),
      onUseAsStart: () => {
        const e = this.playback.event;
        if (e) this.state.theta0Deg = startPoseDegrees(this.preset, e.theta);
        if (e) restart();
      },
      onThetaSpace: (on) => {
        this.state.thetaSpace = on;
        this.drawing.thetaSpace(this.state);
        this.saveUrl();
      },
    });
  }

  // ---- state and links ----

  /** A link for the same chain was opened: take its state. */
  apply(route: Route): void {
    const next = this.link.read(route);
    if (this.link.same(next, this.state)) return;
    this.state = next;
    this.scene.chain.setTarget(...next.target);
    this.session.setTarget(...next.target);
    this.applyOverlays();
    this.setMode(next.mode, false);
    this.resolve(next.cursor);
    // The panel shows what the link asks for: the next pick in it is a change from that.
    this.params.sync({ solver: next.solver, limits: next.limits, options: this.safeOptions() });
  }

  private saveUrl(): void {
    this.link.save(() => this.state);
  }

  private safeOptions(): Record<string, unknown> {
    try {
      return panelOptions(this.state.solver, this.session.resolvedOptions());
    } catch {
      return {};
    }
  }

  // ---- solving ----

  /** Re-records the trace from θ₀ to the target with the current solver; the cursor goes to `cursor` (−1: the end). */
  private resolve(cursor = -1): void {
    this.session.setSolver(this.state.solver, this.state.options, this.state.limits);
    this.session.setTarget(...this.state.target);
    try {
      if (!this.orient.sync()) this.session.recordFrom(this.state.theta0Deg);
    } catch (e) {
      this.session.trace = null;
      this.ctx.toast(t().playground.couldNotSolve(e instanceof Error ? e.message : String(e)), 'error');
    }
    this.playback.load(this.session.trace, this.state.granularity, cursor);
    const { series, xs } = playgroundPlotSeries(this.session.trace);
    this.drawing.plotXs = xs;
    this.plots.setData(series);
    this.drawing.show(this.state);
    this.drawing.thetaSpace(this.state);
    this.saveUrl();
    this.orient.showRefusal();
  }

  private onCanvasKey(e: KeyboardEvent): void {
    if (this.state.mode !== 'ik') return;
    const d = targetNudge(e, this.keyStep, this.preset.planar);
    if (!d) return;
    e.preventDefault();
    this.drag.nudge(d);
  }

  // ---- playback ----

  /** The cursor moved: the link records where it is, and the moment is drawn. */
  private onCursorMove(): void {
    this.state.cursor = this.playback.atEnd ? -1 : (this.playback.index ?? -1);
    this.drawing.show(this.state);
    this.saveUrl();
  }

  /** Playing started or stopped; once paused, the link holds the moment on screen at once. */
  private onPlaying(): void {
    this.playbar.refresh();
    if (!this.playback.model.playing()) this.link.flush();
  }

  /** A click on the plots: the cursor goes to the stop nearest to that iteration. */
  private seekToPlotX(x: number): void {
    this.playback.pause();
    this.playback.seekStop(nearestStop(this.playback.stops, (i) => this.drawing.plotXs[i], x));
    this.playbar.refresh();
  }

  // ---- mode and overlays ----

  private setMode(m: Mode, save = true): void {
    this.state.mode = m;
    showMode(this.layout, m, this.preset.planar);
    this.playbar.element.hidden = m === 'fk';
    this.drawing.thetaSpace(this.state);
    this.updateLegend();
    this.scene.setHandle(m === 'ik');
    this.playback.pause();
    if (m === 'fk') this.fkMode.show();
    else if (save) this.resolve();
    else this.drawing.show(this.state);
    if (save) this.saveUrl();
  }

  private setOverlay(o: PlaygroundOverlay, on: boolean): void {
    const set = new Set(this.state.overlays);
    if (on) set.add(o);
    else set.delete(o);
    this.state.overlays = PLAYGROUND_OVERLAYS.filter((x) => set.has(x));
    this.applyOverlays();
    this.drawing.show(this.state);
    this.saveUrl();
  }

  /** The legend names only what is on screen. */
  private updateLegend(): void {
    const { mode, solver, overlays } = this.state;
    renderLegend(this.layout.legend, legendItems({ mode, solver, overlays, ellipsoidStep: this.conditioning.step }));
  }

  private applyOverlays(): void {
    this.updateLegend();
    this.scene.applyOverlays(this.state.overlays);
  }

  /** For the browser tests and for instructors' scripts: read-only facts about the view. */
  probe() {
    return playgroundProbe({
      preset: this.preset,
      state: this.state,
      session: this.session,
      scene: this.scene,
      playback: this.playback,
      theta: this.theta,
      conditioning: this.conditioning.current,
      liveError: this.drag.liveError,
    });
  }

  dispose(): void {
    this.link.dispose();
    this.unsubscribe();
    this.playback.dispose();
    this.playbar.dispose();
    this.drawing.jacobians.dispose();
    this.params.dispose();
    this.plots.dispose();
    this.theta.dispose();
    this.scene.dispose();
    this.layout.root.remove();
    withdrawView('playground', this);
  }
}
