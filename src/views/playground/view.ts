/**
 * #/playground: a chain, a target, a solver. Drag the target (or move it with the
 * arrow keys) and the chosen solver re-solves every frame; let go and the solve from
 * the start pose θ₀ is recorded and can be played back event by event, with the
 * method's state drawn in the scene, its formula with numbers, and its plots.
 * FK mode instead gives a slider per DOF and shows Q_i and p_i.
 *
 * Everything on screen is in the link (url-state.ts), so a copied link reopens it.
 */
import { createFkState, forwardKinematics, type FkState } from '../../kinematics/fk';
import type { SolverKind, TraceEvent } from '../../trace/trace';
import { chainPreset, chainPresets, chainReach, DEFAULT_CHAIN, type ChainPreset } from '../../explain/chains';
import { defaultState, readState, writeState, type PlaygroundState } from './url-state';
import type { Granularity } from '../../trace/player';
import { PLAYGROUND_OVERLAYS, type PlaygroundOverlay } from '../../explain/overlays';
import type { Route } from '../../ui/route';
import type { View, ViewContext } from '../view';
import { ChainScene } from '../../scene/chain-scene';
import { FkPanel } from '../../ui/fk-panel';
import { FormulaPanel } from '../../ui/formula-panel';
import { ParamsPanel } from '../../ui/params-panel';
import { PlaybackBar, type PlaybackModel } from '../../ui/playback-bar';
import { plotX, TracePlots, type PlotSeries } from '../../ui/plots';
import { textNumber } from '../../explain/tex';
import { palette } from '../../explain/palette';
import { PlaygroundSession, fromDegrees, toDegrees } from './session';
import { ThetaSpaceHost, thetaDofsFor } from './theta-host';
import { solverChoices } from './solver-host';
import { methodLabels } from '../../explain/method-colors';
import { describeConditioning, describeEvent, describeFk, eventName, eventLabel } from '../../explain/describe';
import { eventOverlay } from '../../explain/event-overlay';
import { methodPlot } from './method-plot';
import { poseConditioning, type PanelConditioning } from './conditioning';
import { ellipsoidStepFor } from '../../scene/chain-scene';
import { JointLabels } from '../../ui/joint-labels';

/** Cursor positions per second at 1× speed. */
const BASE_RATE = 3;

/** A chain with two DOFs (the lecture's planar arm) opens with its θ-space beside the 3D view. */
function baseState(preset: ChainPreset): PlaygroundState {
  return defaultState(preset.id, preset.target, preset.theta0Deg, preset.skeleton.dofCount === 2);
}

export function mount(ctx: ViewContext): View {
  let pg: Playground | null = new Playground(ctx, ctx.route);
  return {
    update(route: Route) {
      // A link for another chain rebuilds the scene; otherwise the state is applied in place.
      const chain = route.query.get('chain') ?? DEFAULT_CHAIN;
      if (pg && chain === pg.preset.id) pg.apply(route);
      else { pg?.dispose(); pg = new Playground(ctx, route); }
    },
    unmount() { pg?.dispose(); pg = null; },
  };
}

class Playground {
  readonly preset: ChainPreset;
  private state: PlaygroundState;
  private readonly base: PlaygroundState;
  private readonly el = document.createElement('div');
  private readonly scene: ChainScene;
  /** Joint names over the 3D view (the 'labels' overlay). */
  private readonly labels: JointLabels;
  private readonly unsubscribeLabels: () => void;
  private readonly session: PlaygroundSession;
  private readonly fk: FkState;
  private readonly fkGhost: FkState;
  private readonly ghostTheta: Float64Array;
  private readonly effectorTmp = new Float64Array(3);
  private readonly formula = new FormulaPanel();
  private readonly fkPanel: FkPanel;
  private readonly params: ParamsPanel;
  private readonly playbar: PlaybackBar;
  private readonly plots: TracePlots;
  private readonly statusEl = document.createElement('div');
  private readonly legend = document.createElement('div');
  private plotsEl!: HTMLElement;
  private readonly explainEl = document.createElement('p');
  private readonly explainTitle = document.createElement('h2');
  private readonly keyhint = document.createElement('div');
  private readonly modeButtons: Record<'ik' | 'fk', HTMLButtonElement>;
  private readonly fkHost = document.createElement('div');
  private readonly theta: ThetaSpaceHost;
  private readonly unsubscribe: () => void;
  private position = 0;
  private playing = false;
  private speed = 1;
  private lastAdvance = 0;
  private activeJoint = 0;
  private activeDof = -1;
  private dragging = false;
  private dragPending = false;
  private keyStep = 0.05;
  private urlTimer = 0;
  private liveError = 0;
  private liveIterations = 0;
  /** J's conditioning at the pose on screen (cursor or FK sliders); null while dragging. */
  private poseCond: PanelConditioning | null = null;
  /** ‖Δθ‖ the ellipsoid is drawn for: fixed per chain (from its own start pose), so links compare. */
  private readonly ellipsoidStep: number;
  private disposed = false;

  constructor(private readonly ctx: ViewContext, route: Route) {
    const chainId = route.query.get('chain') ?? DEFAULT_CHAIN;
    let preset: ChainPreset;
    try { preset = chainPreset(chainId); } catch (e) {
      ctx.toast(`chain: ${(e as Error).message}; showing ${DEFAULT_CHAIN}`, 'error');
      preset = chainPreset(DEFAULT_CHAIN);
    }
    this.preset = preset;
    this.base = baseState(preset);
    this.state = this.readRoute(route);
    const { skeleton } = preset;
    this.fk = createFkState(skeleton);
    this.fkGhost = createFkState(skeleton);
    this.ghostTheta = new Float64Array(skeleton.dofCount);
    this.session = new PlaygroundSession(preset, this.state.solver, this.state.options, this.state.limits, this.state.target);
    const reachOf = chainReach(skeleton, preset.base, preset.effector);
    this.ellipsoidStep = ellipsoidStepFor(poseConditioning(this.session.problem, fromDegrees(preset, preset.theta0Deg), preset.planar).sigmaMax, reachOf.rMax);

    // ---- layout ----
    this.el.className = 'playground';
    const stage = document.createElement('section');
    stage.className = 'stage';
    stage.setAttribute('aria-label', '3D view');
    const hud = document.createElement('div');
    hud.className = 'hud';
    const modebar = document.createElement('div');
    modebar.className = 'modebar';
    modebar.setAttribute('role', 'group');
    modebar.setAttribute('aria-label', 'Mode');
    const mk = (m: 'ik' | 'fk', label: string, title: string) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      b.title = title;
      b.dataset.mode = m;
      b.onclick = () => this.setMode(m);
      modebar.appendChild(b);
      return b;
    };
    this.modeButtons = { ik: mk('ik', 'IK: drag the target', 'Inverse kinematics: drag the target and the solver follows'), fk: mk('fk', 'FK: set the joints', 'Forward kinematics: a slider per joint') };
    this.statusEl.className = 'status';
    this.statusEl.setAttribute('aria-live', 'polite');
    this.legend.className = 'legend';
    hud.append(modebar, this.statusEl);
    const guiHost = document.createElement('div');
    guiHost.className = 'gui-host';
    const keyhint = this.keyhint;
    keyhint.className = 'keyhint';
    const foot = document.createElement('div');
    foot.className = 'foot';
    foot.append(this.legend, keyhint);
    stage.append(hud, foot);

    const plotsEl = this.plotsEl = document.createElement('section');
    plotsEl.className = 'plots';
    plotsEl.setAttribute('aria-label', 'Plots');
    const side = document.createElement('aside');
    side.className = 'sidebar';
    const h = this.explainTitle;
    this.explainEl.className = 'explain';
    const fh = document.createElement('h2');
    fh.textContent = 'Joints';
    this.fkHost.append(fh);
    // The sliders (FK mode only) come first: they are what FK mode is for.
    side.append(guiHost, this.fkHost, h, this.explainEl, this.formula.element);
    this.theta = new ThetaSpaceHost({
      onStartPose: (theta) => {
        this.state.theta0Deg = toDegrees(preset, theta);
        this.state.cursor = -1;
        this.resolve();
      },
      onDofs: (d) => { this.state.thetaDofs = d; this.saveUrl(); this.updateThetaSpace(); },
      onError: (m) => ctx.toast(m, 'error'),
    });
    this.el.append(stage, this.theta.element, plotsEl, side);
    ctx.root.appendChild(this.el);

    // ---- scene ----
    const reach = chainReach(skeleton, preset.base, preset.effector);
    forwardKinematics(skeleton, fromDegrees(preset, this.state.theta0Deg), this.fk);
    const b = preset.base;
    this.scene = new ChainScene(stage, {
      skeleton, planar: preset.planar, effector: preset.effector,
      base: [this.fk.p[3 * b], this.fk.p[3 * b + 1], this.fk.p[3 * b + 2]], rMin: reach.rMin, rMax: reach.rMax,
      target: this.state.target,
      handle: {
        onDragStart: () => this.beginMove(),
        onMove: (x, y, z) => { this.session.setTarget(x, y, z); this.dragPending = true; },
        onDragEnd: () => this.endMove(),
      },
    });
    stage.insertBefore(this.scene.viewport.canvas, hud);
    this.labels = new JointLabels(stage, skeleton, preset.effector, this.scene);
    this.scene.viewport.canvas.addEventListener('keydown', (e) => this.onCanvasKey(e));
    this.unsubscribe = this.scene.onFrame((now) => this.frame(now));
    // Runs on every animation-frame tick, drawn or not: the names follow the joints after a
    // camera move or a new pose, and place returns at once when neither changed.
    this.unsubscribeLabels = this.scene.onFrame(() => { this.labels.place(this.fk.p); return false; });

    // ---- panels ----
    this.fkPanel = new FkPanel(skeleton, {
      onChange: (k, v) => {
        this.state.theta0Deg[k] = v;
        this.activeDof = k;
        this.activeJoint = skeleton.dofs[k].joint;
        this.state.cursor = -1;
        this.refreshPose();
        this.saveUrl();
      },
      onActivate: (j) => { this.activeJoint = j; this.refreshFormulas(); this.fkPanel.setFk(this.fk, j); },
    });
    this.fkHost.appendChild(this.fkPanel.element);

    // The registry's solvers that can take this chain's problem (two-joint needs a grandparent base, …).
    const choices = solverChoices(this.session.problem);
    const solvers = choices.filter((c) => c.unsupported === null || c.kind === this.state.solver).map((c) => ({ kind: c.kind, title: c.title }));
    const cannot = choices.find((c) => c.kind === this.state.solver)?.unsupported;
    if (cannot) ctx.toast(`${methodLabels[this.state.solver]}: ${cannot}`, 'error');
    this.params = new ParamsPanel(guiHost, {
      chains: chainPresets().map((c) => ({ id: c.id, title: c.title })), chain: preset.id,
      solvers: solvers.length ? solvers : [{ kind: this.state.solver, title: methodLabels[this.state.solver] }],
      solver: this.state.solver, options: this.safeOptions(), limits: this.state.limits,
      overlays: this.state.overlays, keyStep: this.keyStep,
      thetaSpace: skeleton.dofCount >= 2 ? this.state.thetaSpace : undefined,
    }, {
      onChain: (id) => this.ctx.navigate(`#/playground?chain=${encodeURIComponent(id)}`),
      onSolver: (kind) => { this.state.solver = kind; this.updateLegend(); this.state.options = {}; this.state.cursor = -1; this.resolve(); this.params.setSolverOptions(this.safeOptions()); },
      onOption: (name, value) => { this.state.options[name] = value; this.state.cursor = -1; this.resolve(); },
      onLimits: (on) => { this.state.limits = on; this.state.cursor = -1; this.resolve(); },
      onOverlay: (o, on) => this.setOverlay(o, on),
      onKeyStep: (s) => { this.keyStep = s; },
      onResetCamera: () => this.scene.resetCamera(),
      onUseAsStart: () => this.useCurrentAsStart(),
      onThetaSpace: (on) => { this.state.thetaSpace = on; this.updateThetaSpace(); this.saveUrl(); },
    });

    const model: PlaybackModel = {
      count: () => Math.max(1, this.positions().length),
      position: () => this.position,
      seek: (i) => this.seek(i),
      playing: () => this.playing,
      setPlaying: (on) => { this.playing = on; this.lastAdvance = performance.now(); if (on) this.scene.requestRender(); },
      speed: () => this.speed,
      setSpeed: (s) => { this.speed = s; },
      granularity: () => this.state.granularity,
      setGranularity: (g) => this.setGranularity(g),
      describe: () => this.describePosition(),
      hasFinerEvents: () => this.hasFinerEvents(),
      eventName: () => eventName(this.state.solver),
    };
    this.playbar = new PlaybackBar(model);
    this.el.insertBefore(this.playbar.element, plotsEl);
    this.plots = new TracePlots(plotsEl, (x) => this.seekToIterationX(x));

    this.applyOverlays();
    this.setMode(this.state.mode, false);
    this.resolve(this.state.cursor);
    exposeForTests(this);
    // The budget script measures "interactive" as this mark: the chain is drawn and the target can be dragged.
    this.scene.viewport.renderNow();
    performance.mark('kinelab:interactive');
  }

  // ---- state and links ----

  private readRoute(route: Route): PlaygroundState {
    const { state, problems } = readState(route.query, this.base, this.preset.skeleton.dofCount);
    for (const p of problems) this.ctx.toast(`Link: ${p}`, 'error');
    return state;
  }

  /** A link for the same chain was opened: take its state. */
  apply(route: Route): void {
    const next = this.readRoute(route);
    const same = JSON.stringify(writeState(next, this.base).toString()) === JSON.stringify(writeState(this.state, this.base).toString());
    if (same) return;
    const solverChanged = next.solver !== this.state.solver;
    this.state = next;
    this.scene.setTarget(...next.target);
    this.session.setTarget(...next.target);
    this.applyOverlays();
    this.setMode(next.mode, false);
    this.resolve(next.cursor);
    if (solverChanged) this.params.setSolverOptions(this.safeOptions());
  }

  private saveUrl(): void {
    clearTimeout(this.urlTimer);
    this.urlTimer = window.setTimeout(() => {
      if (!this.disposed) this.ctx.replaceQuery(writeState(this.state, this.base));
    }, 120);
  }

  private safeOptions(): Record<string, unknown> {
    try { return this.session.resolvedOptions(); } catch { return {}; }
  }

  // ---- solving ----

  /** Re-records the trace from θ₀ to the target with the current solver and puts the cursor at `cursor` (−1: the end). */
  private resolve(cursor = -1): void {
    this.session.setSolver(this.state.solver, this.state.options, this.state.limits);
    this.session.setTarget(...this.state.target);
    try {
      this.session.recordFrom(this.state.theta0Deg);
    } catch (e) {
      this.session.trace = null;
      this.ctx.toast(`Could not solve: ${(e as Error).message}`, 'error');
    }
    const pos = this.positions();
    if (cursor >= 0) {
      // The link's cursor is an event index: the position at or after it.
      let p = pos.findIndex((i) => i >= cursor);
      if (p < 0) p = pos.length - 1;
      this.position = Math.max(0, p);
    } else this.position = Math.max(0, pos.length - 1);
    this.updatePlots();
    this.showCursor();
    this.updateThetaSpace();
    this.saveUrl();
  }

  /** Shows or hides the θ-space panel and gives it the current problem, trace and cursor. */
  private updateThetaSpace(): void {
    const on = this.state.thetaSpace && this.state.mode === 'ik' && this.session.problem.n >= 2;
    this.el.classList.toggle('with-theta', on);
    if (!on) { this.theta.hide(); return; }
    this.theta.show({
      problem: this.session.problem,
      trace: this.session.trace,
      cursor: this.positions()[this.position] ?? 0,
      theta0: fromDegrees(this.preset, this.state.theta0Deg),
      dofs: thetaDofsFor(this.session.problem, this.state.thetaDofs),
    });
  }

  private positions(): readonly number[] {
    return this.session.positions(this.hasFinerEvents() ? this.state.granularity : 'iteration');
  }

  private hasFinerEvents(): boolean {
    const t = this.session.trace;
    return !!t && t.events.some((e) => !e.endsIteration);
  }

  private beginMove(): void {
    if (this.state.mode !== 'ik') return;
    this.dragging = true;
    this.playing = false;
    // The pose on screen is where the move starts (and becomes θ₀ when it ends).
    this.session.beginDrag();
    this.scene.overlays.hideAll();
    this.scene.setGhost(null);
    this.scene.setEllipsoid(null);
    this.poseCond = null;
  }

  private endMove(): void {
    if (!this.dragging) return;
    this.dragging = false;
    if (this.dragPending) this.liveSolve();
    const { theta0Deg, target } = this.session.endDrag();
    this.state.theta0Deg = theta0Deg;
    this.state.target = target;
    this.state.cursor = -1;
    this.scene.setTarget(...target);
    this.resolve();
  }

  /** One live solve at the current target (the fast path), drawn at once. */
  private liveSolve(): void {
    this.dragPending = false;
    try {
      const r = this.session.solveLive();
      this.liveError = r.error;
      this.liveIterations = r.iterations;
    } catch (e) {
      this.ctx.toast(`Could not solve: ${(e as Error).message}`, 'error');
      return;
    }
    forwardKinematics(this.preset.skeleton, this.session.theta, this.fk);
    this.scene.setPose(this.fk);
    if (this.state.overlays.includes('residual')) this.scene.overlays.setResidual(this.effectorPos(), this.session.target);
    this.statusEl.innerHTML = `dragging · <span class="err">error ${textNumber(this.liveError, 3)}</span> after ${this.liveIterations} iterations`;
  }

  private frame(now: number): boolean {
    if (this.dragging && this.dragPending) {
      this.liveSolve();
      return true;
    }
    if (this.playing) {
      const n = this.positions().length;
      const dt = now - this.lastAdvance;
      const every = 1000 / (BASE_RATE * this.speed);
      if (dt >= every) {
        this.lastAdvance = now;
        if (this.position >= n - 1) { this.playing = false; this.playbar.refresh(); return false; }
        this.position++;
        this.showCursor();
        this.playbar.refresh();
      }
      return true;
    }
    return false;
  }

  private onCanvasKey(e: KeyboardEvent): void {
    if (this.state.mode !== 'ik' || e.altKey || e.ctrlKey || e.metaKey) return;
    const s = this.keyStep * (e.shiftKey ? 0.2 : 1);
    let dx = 0, dy = 0, dz = 0;
    if (e.key === 'ArrowLeft') dx = -s;
    else if (e.key === 'ArrowRight') dx = s;
    else if (e.key === 'ArrowUp') dy = s;
    else if (e.key === 'ArrowDown') dy = -s;
    else if (e.key === 'PageUp' && !this.preset.planar) dz = -s;
    else if (e.key === 'PageDown' && !this.preset.planar) dz = s;
    else return;
    e.preventDefault();
    const t = this.session.target;
    this.beginMove();
    this.session.setTarget(t[0] + dx, t[1] + dy, t[2] + dz);
    this.scene.setTarget(t[0], t[1], t[2]);
    this.dragPending = true;
    this.endMove();
  }

  private useCurrentAsStart(): void {
    const e = this.currentEvent();
    if (!e) return;
    this.state.theta0Deg = this.preset.skeleton.dofs.map((d, k) => Math.round((d.kind === 'rotation' ? (e.theta[k] * 180) / Math.PI : e.theta[k]) * 100) / 100);
    this.state.cursor = -1;
    this.resolve();
  }

  // ---- playback ----

  private currentEvent(): TraceEvent | null {
    const idx = this.positions()[this.position];
    return idx === undefined ? null : this.session.trace?.events[idx] ?? null;
  }

  private seek(i: number): void {
    const n = this.positions().length;
    this.position = Math.max(0, Math.min(n - 1, i));
    this.state.cursor = this.position >= n - 1 ? -1 : this.positions()[this.position];
    this.showCursor();
    this.saveUrl();
  }

  private seekToIterationX(x: number): void {
    const pos = this.positions();
    const xs = this.plotX();
    let best = 0;
    for (let p = 0; p < pos.length; p++) if (Math.abs(xs[pos[p]] - x) < Math.abs(xs[pos[best]] - x)) best = p;
    this.playing = false;
    this.seek(best);
    this.playbar.refresh();
  }

  private setGranularity(g: Granularity): void {
    const idx = this.positions()[this.position] ?? 0;
    this.state.granularity = g;
    const pos = this.positions();
    let p = pos.findIndex((i) => i >= idx);
    if (p < 0) p = pos.length - 1;
    this.position = Math.max(0, p);
    this.showCursor();
    this.saveUrl();
  }

  private describePosition(): string {
    const t = this.session.trace;
    const e = this.currentEvent();
    if (!t || !e) return 'no trace';
    return `${eventLabel(e)} · iteration ${e.iteration} of ${t.iterations}`;
  }

  /** x of every event on the plots (plotX). */
  private plotX(): number[] {
    return this.session.trace ? plotX(this.session.trace.events) : [];
  }

  private updatePlots(): void {
    const t = this.session.trace;
    const xs = this.plotX();
    const d = { x: [] as number[], error: [] as number[], trialX: [] as number[], lambda: [] as (number | null)[], rho: [] as (number | null)[], accepted: [] as (boolean | null)[] };
    if (t) {
      t.events.forEach((e, i) => {
        if (e.endsIteration) { d.x.push(xs[i]); d.error.push(e.error); }
        if (e.type === 'lm-trial') {
          d.trialX.push(xs[i]);
          d.lambda.push(typeof e.lambda === 'number' ? e.lambda : null);
          d.rho.push(typeof e.rho === 'number' && Number.isFinite(e.rho) ? e.rho : null);
          d.accepted.push(typeof e.accepted === 'boolean' ? e.accepted : null);
        }
      });
    }
    const series: PlotSeries = { ...d, ...(t ? methodPlot(t, xs) : {}) };
    this.plots.setData(series);
  }

  /** Draws the trace at the cursor: pose, overlays, formula, status, plot cursor. */
  private showCursor(): void {
    if (this.state.mode === 'fk') { this.refreshPose(); return; }
    const e = this.currentEvent();
    const { skeleton } = this.preset;
    if (!e) {
      forwardKinematics(skeleton, fromDegrees(this.preset, this.state.theta0Deg), this.fk);
      this.scene.setPose(this.fk);
      this.scene.setEllipsoid(null);
      this.poseCond = null;
      this.statusEl.textContent = 'No trace recorded.';
      return;
    }
    const idx = this.positions()[this.position];
    this.session.showEvent(idx);
    forwardKinematics(skeleton, this.session.theta, this.fk);
    this.scene.setPose(this.fk);
    const prev = idx > 0 ? this.session.trace!.events[idx - 1] : null;
    const ov = eventOverlay(e, prev, this.session.problem, this.fk, this.session.target);
    const show = (o: PlaygroundOverlay) => this.state.overlays.includes(o);
    const o = this.scene.overlays;
    if (show('residual')) o.setResidual(ov.effector, this.session.target); else o.hideResidual();
    if (show('jacobian') && ov.columns) o.setColumns(ov.columns.origin, ov.columns.cols, ov.columns.n, ov.columns.highlight);
    else o.hideColumns();
    if (ov.ccd) o.setCcd(ov.ccd.pivot, ov.ccd.effector, ov.ccd.target, ov.ccd.axis); else o.hideCcd();
    if (show('ghost') && ov.ghostTheta) {
      this.ghostTheta.set(ov.ghostTheta);
      forwardKinematics(skeleton, this.ghostTheta, this.fkGhost);
      this.scene.setGhost(this.fkGhost);
    } else this.scene.setGhost(null);
    this.updateConditioning(this.session.theta);

    const t = this.session.trace!;
    const final = idx === t.events.length - 1;
    const st = final ? t.status : 'running';
    const cls = st === 'converged' ? 'converged' : st === 'running' ? '' : 'failed';
    this.statusEl.innerHTML = `${methodLabels[t.solver]} · <span class="err">error ${textNumber(e.error, 3)}</span> · `
      + `<span class="st ${cls}">${final ? t.status : `iteration ${e.iteration} of ${t.iterations}`}</span>`;
    this.plots.setCursor(this.plotX()[idx]);
    this.theta.setCursor(idx);
    this.refreshFormulas();
    this.playbar.refresh();
  }

  /** The effector's position from the FK on screen, in a buffer reused every frame. */
  private effectorPos(): Float64Array {
    const j = this.preset.effector, e = this.effectorTmp;
    e[0] = this.fk.p[3 * j]; e[1] = this.fk.p[3 * j + 1]; e[2] = this.fk.p[3 * j + 2];
    return e;
  }

  private refreshFormulas(): void {
    if (this.state.mode === 'fk') {
      this.explainEl.textContent = 'Forward kinematics, root to leaf: each joint’s orientation is its parent’s turned by the joint’s own rotation, and each joint sits at its parent’s position plus the parent’s bone, turned into the world.';
      this.formula.show([...describeFk(this.preset.skeleton, this.fk, this.activeJoint, this.activeDof), ...this.conditioningRows()]);
      return;
    }
    const e = this.currentEvent();
    const t = this.session.trace;
    if (!e || !t) { this.formula.show([]); return; }
    const idx = this.positions()[this.position];
    const prev = idx > 0 ? t.events[idx - 1] : null;
    const d = describeEvent(t, e, prev, this.session.problem);
    this.explainEl.textContent = d.explain;
    this.formula.show([...d.rows, ...this.conditioningRows()]);
  }

  private conditioningRows() {
    return this.poseCond ? describeConditioning(this.poseCond, this.state.mode === 'ik' ? this.state.solver : undefined) : [];
  }

  /** σ_min, cond(J) and the manipulability ellipsoid at pose θ (the pose on screen). */
  private updateConditioning(theta: ArrayLike<number>): void {
    try {
      this.poseCond = poseConditioning(this.session.problem, theta, this.preset.planar);
    } catch {
      // A pose the Jacobian cannot take (it should not happen for the presets): show no numbers rather than wrong ones.
      this.poseCond = null;
    }
    this.scene.setEllipsoid(this.state.overlays.includes('manipulability') ? this.poseCond?.ellipsoid ?? null : null, this.ellipsoidStep);
  }

  /** FK mode: θ₀ from the sliders, drawn with its frames and table. */
  private refreshPose(): void {
    const theta = fromDegrees(this.preset, this.state.theta0Deg);
    forwardKinematics(this.preset.skeleton, theta, this.fk);
    this.scene.setPose(this.fk);
    this.scene.overlays.hideAll();
    this.scene.setGhost(null);
    this.updateConditioning(theta);
    this.fkPanel.setValues(this.state.theta0Deg);
    this.fkPanel.setFk(this.fk, this.activeJoint);
    const j = this.preset.effector;
    this.statusEl.innerHTML = `FK · effector at (${textNumber(this.fk.p[3 * j], 3)}, ${textNumber(this.fk.p[3 * j + 1], 3)}, ${textNumber(this.fk.p[3 * j + 2], 3)})`;
    this.refreshFormulas();
  }

  private setMode(m: 'ik' | 'fk', save = true): void {
    this.state.mode = m;
    for (const k of ['ik', 'fk'] as const) this.modeButtons[k].setAttribute('aria-pressed', String(k === m));
    this.fkHost.hidden = m !== 'fk';
    this.playbar.element.hidden = m === 'fk';
    this.explainTitle.textContent = m === 'fk' ? 'What forward kinematics does' : 'What the solver does';
    this.keyhint.textContent = m === 'fk' ? 'Move the joint sliders on the right. Drag the empty space to orbit.'
      : this.preset.planar ? 'Click the view, then arrow keys move the target. Drag the empty space to orbit.'
        : 'Click the view, then arrow keys move the target (PageUp/PageDown: z). Drag the empty space to orbit.';
    this.plotsEl.hidden = m === 'fk';
    this.updateThetaSpace();
    this.updateLegend();
    this.scene.handle.enabled = m === 'ik';
    // FK has no target: drawing one would suggest a goal the sliders do not have.
    this.scene.handle.object.visible = m === 'ik';
    this.scene.requestRender();
    this.playing = false;
    if (m === 'fk') this.refreshPose();
    else if (save) this.resolve();
    else this.showCursor();
    if (save) this.saveUrl();
  }

  private setOverlay(o: PlaygroundOverlay, on: boolean): void {
    const set = new Set(this.state.overlays);
    if (on) set.add(o); else set.delete(o);
    this.state.overlays = PLAYGROUND_OVERLAYS.filter((x) => set.has(x));
    this.applyOverlays();
    this.showCursor();
    this.saveUrl();
  }

  /** The legend names only what is on screen. */
  private updateLegend(): void {
    const has = (o: PlaygroundOverlay) => this.state.overlays.includes(o);
    const sw = (c: string, t: string) => `<span class="sw" style="background:${c}"></span>${t}`;
    let html = sw(palette.effector, 'effector f(θ)');
    if (this.state.mode === 'ik') {
      html += sw(palette.target, 'target x̃');
      if (has('residual')) html += sw(palette.residual, '−r = x̃ − f(θ)');
      if (has('jacobian') && ['gd', 'gn', 'lm'].includes(this.state.solver)) html += sw(palette.jacobian, 'columns of J');
      if (has('ghost')) html += sw(palette.step, 'ghost: other end of the step Δθ');
      if (this.state.solver === 'ccd') html += sw(palette.effector, 'e: joint → effector') + sw(palette.target, 't: joint → target');
    }
    if (has('manipulability')) html += sw(palette.ellipsoid, `ellipsoid: f + JΔθ for ‖Δθ‖ ≤ ${this.ellipsoidStep} rad`);
    if (has('workspace')) html += '<br>' + sw(palette.reachable, 'reachable band') + sw(palette.unreachable, 'unreachable (outside, inner hole); joint limits ignored');
    this.legend.innerHTML = html;
  }

  private applyOverlays(): void {
    this.updateLegend();
    const has = (o: PlaygroundOverlay) => this.state.overlays.includes(o);
    this.scene.showFrames = has('frames');
    this.scene.showHinges = has('hinge-axes');
    this.scene.showWorkspace = has('workspace');
    this.labels.visible = has('labels');
    this.labels.place(this.fk.p);
  }

  /** For the browser tests and for instructors' scripts: read-only facts about the view. */
  probe() {
    const j = this.preset.effector;
    const e = this.currentEvent();
    return {
      chain: this.preset.id,
      mode: this.state.mode,
      solver: this.state.solver,
      target: [...this.session.target],
      theta0Deg: [...this.state.theta0Deg],
      effector: [this.fk.p[3 * j], this.fk.p[3 * j + 1], this.fk.p[3 * j + 2]],
      error: e?.error ?? null,
      liveError: this.liveError,
      position: this.position,
      positions: this.positions().length,
      eventIndex: this.positions()[this.position] ?? null,
      iterations: this.session.trace?.iterations ?? null,
      status: this.session.trace?.status ?? null,
      stats: { ...this.scene.stats },
      targetOnScreen: this.scene.toScreen(...this.session.target),
      handleAxis: this.scene.handle.controls.axis,
      frameTimes: [...this.scene.viewport.updateTimes],
      effectorOnScreen: this.scene.toScreen(this.fk.p[3 * j], this.fk.p[3 * j + 1], this.fk.p[3 * j + 2]),
      thetaSpace: this.theta.visible ? {
        state: (this.theta.element.querySelector('.theta-space') as HTMLElement | null)?.dataset.state ?? 'loading',
        pathPoints: Number((this.theta.element.querySelector('.ts-overlay') as HTMLElement | null)?.dataset.pathPoints ?? 0),
        cursorPx: (this.theta.element.querySelector('.ts-overlay') as HTMLElement | null)?.dataset.cursorPx ?? null,
      } : null,
      conditioning: this.poseCond && {
        sigmaMin: this.poseCond.sigmaMin, cond: this.poseCond.cond,
        radii: this.poseCond.ellipsoid ? [...this.poseCond.ellipsoid.radii] : null,
        ellipsoidShown: this.scene.ellipsoid.visible,
      },
      jointLabels: this.labels.names,
      distinctColours: () => this.scene.distinctColours(),
    };
  }

  dispose(): void {
    this.disposed = true;
    clearTimeout(this.urlTimer);
    this.unsubscribe();
    this.unsubscribeLabels();
    this.labels.dispose();
    this.playbar.dispose();
    this.params.dispose();
    this.plots.dispose();
    this.theta.dispose();
    this.scene.dispose();
    this.el.remove();
    if ((window as unknown as { kinelab?: { playground?: unknown } }).kinelab?.playground === this) delete (window as unknown as { kinelab: { playground?: unknown } }).kinelab.playground;
  }
}

function exposeForTests(pg: Playground): void {
  const w = window as unknown as { kinelab?: Record<string, unknown> };
  w.kinelab ??= {};
  w.kinelab.playground = pg;
}

export type { SolverKind };
