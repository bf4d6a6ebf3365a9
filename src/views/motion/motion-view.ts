/**
 * The motion view: open and play BVH files, drag a character's hands and feet with
 * IK, hold targets over a whole clip, export the edited motion.
 *
 * A self-contained module. Mount it into any element:
 *
 *   const view = mountMotionView(container, { bvhUrl, onError });
 *   await view.openFile(file);     // a File from a picker or a drop
 *   await view.openUrl(url);       // same site or any CORS-enabled host
 *   view.openBuiltIn('wave');      // the project's own humanoid clips
 *   view.exportBvh();              // the edited motion as BVH text (also a download button)
 *   view.dispose();
 *
 * Without a URL it opens the built-in walk (made and written by the project itself).
 * A file that fails to load shows "name:line:column: message" in the view and goes
 * to `onError`; the previous motion stays loaded. Files over 2 MB are parsed in a
 * Web Worker with a progress bar. For tests, `window.kinelab.motion` exposes the
 * same handle plus `probe()`, a read-only summary of what is on screen.
 */
import { createFkState, forwardKinematics, type FkState } from '../../kinematics/fk';
import type { Skeleton } from '../../kinematics/skeleton';
import { skeletonSize } from '../../bvh/bounds';
import { writeBvh } from '../../bvh/write';
import { clipFromMotion } from '../../motion/bvh-motion';
import { builtInMotion, BUILT_IN_IDS, type BuiltInId } from '../../motion/builtins';
import { IkSession, resolveBase, type SolverChoice } from '../../motion/character-ik';
import { ClipTargetSolver, solveClipTargets, type AxisMode, type ClipTargetSetup } from '../../motion/clip-targets';
import { blendEditIntoRange, rangeSpan, type BlendMode } from '../../motion/blend';
import { canRedo, canUndo, commit, EMPTY_HISTORY, makeEdit, redo, undo, type History } from '../../motion/edits';
import { defaultBase, effectorCandidates, jointInfo } from '../../motion/joint-roles';
import { LAB_PRESETS, resolvePreset, type LabPresetId } from '../../motion/lab-presets';
import { describeFailure, type LoadFailure } from '../../motion/bvh-load';
import { clampFrame, frameView, type Motion } from '../../motion/motion';
import { MotionSampler } from '../../motion/sampling';
import { MotionScene, type MotionBounds } from '../../scene/motion/motion-scene';
import { createBvhClient, type LoadResult } from './bvh-client';
import { HierarchyPanel } from './hierarchy-panel';
import { MOTION_SOLVERS, solverByKind } from './solvers';
import { methodLabels } from '../../explain/method-colors';
import { TransportBar, type Transport } from './transport';
import './motion.css';
import { el } from '../../ui/el';

export interface MotionViewOptions {
  /** Open this URL instead of the built-in walk. */
  readonly bvhUrl?: string;
  /** Open this built-in clip when there is no URL (default 'walk'). */
  readonly builtIn?: BuiltInId;
  /** Called with "name:line:column: message" when a file fails to load. */
  readonly onError?: (message: string, failure: LoadFailure) => void;
}

export interface MotionViewHandle {
  openFile(file: File): Promise<boolean>;
  openUrl(url: string): Promise<boolean>;
  openBuiltIn(id: BuiltInId): void;
  exportBvh(): string;
  dispose(): void;
}

/** Pins offered as check boxes: the hands and feet. */
const PIN_ROLES = new Set(['hand', 'foot']);

function labelled(text: string, control: HTMLElement): HTMLLabelElement {
  const l = el('label', 'field');
  l.append(el('span', 'field-label', text), control);
  return l;
}

function numberInput(value: number, step: number, min?: number): HTMLInputElement {
  const i = el('input');
  i.type = 'number';
  i.step = String(step);
  if (min !== undefined) i.min = String(min);
  i.value = String(value);
  return i;
}

function motionBounds(motion: Motion): MotionBounds {
  const { skeleton, frameCount } = motion;
  const fk = createFkState(skeleton);
  const min: [number, number, number] = [Infinity, Infinity, Infinity], max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  // Every frame for an ordinary clip; a sample of about 2,000 frames for a huge one.
  const stride = Math.max(1, Math.floor(frameCount / 2000));
  for (let f = 0; f < frameCount; f += stride) {
    forwardKinematics(skeleton, frameView(motion, f), fk);
    for (let i = 0; i < skeleton.jointCount; i++) {
      for (let a = 0; a < 3; a++) {
        const v = fk.p[3 * i + a];
        if (v < min[a]) min[a] = v;
        if (v > max[a]) max[a] = v;
      }
    }
  }
  return { min, max, size: skeletonSize(skeleton) };
}

class MotionView implements Transport {
  private readonly root = el('div', 'motion-view');
  private readonly stage = el('div', 'stage motion-stage');
  private readonly sidebar = el('aside', 'sidebar motion-sidebar');
  private readonly nameLabel = el('span', 'motion-name');
  private readonly status = el('div', 'motion-status');
  private readonly progress = el('progress', 'motion-progress');
  private readonly progressText = el('span', 'motion-progress-text');
  private readonly errorBox = el('div', 'motion-error');
  private readonly hoverLabel = el('div', 'joint-label');
  private readonly fileInput = el('input');
  private readonly builtInSel = el('select');
  private readonly undoBtn = el('button', '', 'Undo');
  private readonly redoBtn = el('button', '', 'Redo');
  private readonly exportBtn = el('button', '', 'Export BVH');
  private readonly effectorSel = el('select');
  private readonly baseSel = el('select');
  private readonly solverSel = el('select');
  private readonly pinBox = el('div', 'pin-boxes');
  private readonly ikStatus = el('p', 'ik-status');
  private readonly rangeFrom = numberInput(0, 1, 0);
  private readonly rangeTo = numberInput(0, 1, 0);
  private readonly rangeFade = numberInput(8, 1, 0);
  private readonly rangeMode = el('select');
  private readonly rangeBtn = el('button', '', 'Apply last edit to range');
  private readonly presetSel = el('select');
  private readonly axisModes: HTMLSelectElement[] = [];
  private readonly axisValues: HTMLInputElement[] = [];
  private readonly liveBox = el('input');
  private readonly bakeBtn = el('button', '', 'Solve whole clip');
  private readonly clipStatus = el('p', 'ik-status');
  private readonly hierarchyHost = el('div');
  private readonly scene: MotionScene;
  private readonly transport: TransportBar;
  private readonly client = createBvhClient();
  /** Downloads started (for tests). */
  private exported = 0;
  private hierarchy: HierarchyPanel | null = null;

  private motion!: Motion;
  private sampler!: MotionSampler;
  private fk!: FkState;
  private theta!: Float64Array;
  private history: History = EMPTY_HISTORY;
  private time = 0;
  private isPlaying = true;
  private rate = 1;
  private looping = true;
  private follow = false;
  private lastNow = -1;
  private selected = -1;
  private effector = -1;
  private baseChoice: number | 'auto' = 'auto';
  private pins = new Set<number>();
  private session: IkSession | null = null;
  private sessionFrame = 0;
  /** The last committed frame edit, for "apply to range". */
  private lastFrameEdit: { frame: number; before: Float64Array; after: Float64Array; label: string } | null = null;
  private liveSolver: ClipTargetSolver | null = null;
  private liveFrame = -2;
  private lastStatus = -Infinity;
  private readonly pinPoints: number[][] = [];
  private readonly targetPoints: number[][] = [];
  private readonly handleAt = [0, 0, 0];
  private errorText = '';
  private loadToken = 0;
  private readonly offFrame: () => void;
  private readonly disposers: (() => void)[] = [];

  constructor(private readonly host: HTMLElement, private readonly options: MotionViewOptions) {
    host.appendChild(this.root);
    this.root.append(this.toolbar(), this.status, this.stage, this.sidebar);
    this.status.append(this.progress, this.progressText, this.errorBox);
    this.status.hidden = true;
    this.errorBox.setAttribute('role', 'alert');
    this.stage.appendChild(this.hoverLabel);
    this.hoverLabel.hidden = true;
    this.scene = new MotionScene(this.stage, {
      onDragStart: () => this.dragStart(),
      onDragMove: (x, y, z) => this.dragMove(x, y, z),
      onDragEnd: () => this.dragEnd(),
    });
    this.sidebar.append(this.ikSection(), this.clipSection(), this.hierarchyHost);
    this.openBuiltIn(options.builtIn ?? 'walk');
    // The bar reads the motion, so it comes after the first one is loaded.
    this.transport = new TransportBar(this);
    this.root.insertBefore(this.transport.element, this.sidebar);
    this.wireDrop();
    this.wirePointer();
    this.offFrame = this.scene.viewport.onFrame((now) => this.tick(now));
  }

  // ---- Loading ---------------------------------------------------------------------------

  private toolbar(): HTMLElement {
    const bar = el('div', 'motion-toolbar');
    this.fileInput.type = 'file';
    this.fileInput.accept = '.bvh,text/plain';
    this.fileInput.className = 'motion-file';
    this.fileInput.setAttribute('aria-label', 'Open a BVH file');
    this.fileInput.addEventListener('change', () => {
      const f = this.fileInput.files?.[0];
      if (f) void this.openFile(f);
      this.fileInput.value = '';
    });
    // The browser's own file control reads "Choose File · No file chosen", cut short in a
    // toolbar: a plain button opens it instead, and the input itself stays out of sight.
    const openBtn = el('button', 'motion-open', 'Open BVH file…');
    openBtn.type = 'button';
    openBtn.dataset.action = 'open';
    openBtn.onclick = () => this.fileInput.click();
    this.fileInput.tabIndex = -1;
    const open = el('span', 'motion-open-wrap');
    open.append(openBtn, this.fileInput);
    this.builtInSel.add(new Option('built-in…', ''));
    for (const id of BUILT_IN_IDS) this.builtInSel.add(new Option(id === 'walk' ? 'Walk (built in)' : 'Wave (built in)', id));
    this.builtInSel.addEventListener('change', () => {
      if (this.builtInSel.value) this.openBuiltIn(this.builtInSel.value as BuiltInId);
      this.builtInSel.value = '';
    });
    this.builtInSel.setAttribute('aria-label', 'Open a built-in motion');
    this.undoBtn.onclick = () => this.undoRedo(-1);
    this.redoBtn.onclick = () => this.undoRedo(1);
    this.exportBtn.onclick = () => { void this.download(); };
    for (const b of [this.undoBtn, this.redoBtn, this.exportBtn]) b.type = 'button';
    this.undoBtn.dataset.action = 'undo';
    this.redoBtn.dataset.action = 'redo';
    this.exportBtn.dataset.action = 'export';
    const hint = el('span', 'muted', 'or drop a .bvh file on the view');
    bar.append(this.nameLabel, open, this.builtInSel, hint, el('span', 'spacer'), this.undoBtn, this.redoBtn, this.exportBtn);
    const onKey = (e: KeyboardEvent) => {
      if ((e.target as HTMLElement | null)?.closest('input, select, textarea')) return;
      if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') { e.preventDefault(); this.undoRedo(e.shiftKey ? 1 : -1); }
      else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'y') { e.preventDefault(); this.undoRedo(1); }
    };
    document.addEventListener('keydown', onKey);
    this.disposers.push(() => document.removeEventListener('keydown', onKey));
    return bar;
  }

  private wireDrop(): void {
    const r = this.root;
    const over = (e: DragEvent) => {
      if (!e.dataTransfer?.types.includes('Files')) return;
      e.preventDefault();
      r.classList.add('dropping');
    };
    const leave = () => r.classList.remove('dropping');
    const drop = (e: DragEvent) => {
      r.classList.remove('dropping');
      const f = e.dataTransfer?.files?.[0];
      if (!f) return;
      e.preventDefault();
      void this.openFile(f);
    };
    r.addEventListener('dragover', over);
    r.addEventListener('dragleave', leave);
    r.addEventListener('drop', drop);
  }

  openBuiltIn(id: BuiltInId): void {
    this.loadToken++;
    this.setMotion(builtInMotion(id).motion);
    this.clearStatus();
  }

  async openFile(file: File): Promise<boolean> {
    return this.finishLoad(file.name, this.client.openFile(file, { onProgress: (ph, l, t) => this.showProgress(file.name, ph, l, t) }));
  }

  async openUrl(url: string): Promise<boolean> {
    return this.finishLoad(url, this.client.openUrl(url, { onProgress: (ph, l, t) => this.showProgress(url, ph, l, t) }));
  }

  private async finishLoad(what: string, pending: Promise<LoadResult>): Promise<boolean> {
    const token = ++this.loadToken;
    this.showProgress(what, 'reading', 0, 0);
    const result = await pending;
    // A newer load (or a built-in) started meanwhile: this result is stale.
    if (token !== this.loadToken) return false;
    if (!result.ok) {
      this.showError(result.failure);
      return false;
    }
    // Measured so that the load's main-thread cost can be read from the performance timeline.
    const t0 = performance.now();
    this.setMotion(result.motion);
    this.clearStatus();
    performance.measure('kinelab:motion-show', { start: t0, end: performance.now() });
    return true;
  }

  private showProgress(what: string, phase: string, loaded: number, total: number): void {
    this.status.hidden = false;
    this.progress.hidden = false;
    if (phase === 'parsing' || total <= 0) this.progress.removeAttribute('value');
    else { this.progress.max = total; this.progress.value = loaded; }
    const mb = (b: number) => (b / 1048576).toFixed(1);
    this.progressText.textContent = phase === 'parsing' ? `Parsing ${what}…` : total > 0 ? `Reading ${what}: ${mb(loaded)} of ${mb(total)} MB` : `Opening ${what}…`;
  }

  private clearStatus(): void {
    this.progress.hidden = true;
    this.progressText.textContent = '';
    if (!this.errorText) this.status.hidden = true;
  }

  private showError(f: LoadFailure): void {
    const text = describeFailure(f);
    this.errorText = text;
    this.progress.hidden = true;
    this.progressText.textContent = '';
    this.status.hidden = false;
    this.errorBox.innerHTML = '';
    const pre = el('pre', 'motion-error-text', text);
    const keep = el('p', '', this.motion ? `“${this.motion.name}” is still loaded.` : '');
    const close = el('button', '', 'Dismiss');
    close.type = 'button';
    close.onclick = () => { this.errorText = ''; this.errorBox.innerHTML = ''; this.clearStatus(); };
    this.errorBox.append(pre, keep, close);
    this.options.onError?.(text, f);
  }

  private setMotion(motion: Motion): void {
    this.motion = motion;
    this.sampler = new MotionSampler(motion);
    this.fk = createFkState(motion.skeleton);
    this.theta = new Float64Array(motion.skeleton.dofCount);
    this.history = EMPTY_HISTORY;
    this.lastFrameEdit = null;
    this.session = null;
    this.liveSolver = null;
    this.liveBox.checked = false;
    this.time = 0;
    this.isPlaying = motion.frameCount > 1;
    this.selected = -1;
    this.pins = new Set();
    this.baseChoice = 'auto';
    this.nameLabel.textContent = motion.name;
    this.nameLabel.title = `${motion.skeleton.jointCount} joints, ${motion.skeleton.dofCount} DOFs, ${motion.frameCount} frames at ${(1 / motion.frameTime).toFixed(1)} fps`;
    this.scene.setCharacter(motion.skeleton, motionBounds(motion));
    this.scene.setFollowRoot(this.follow);
    this.hierarchy?.dispose();
    this.hierarchy = new HierarchyPanel(motion.skeleton, (j) => this.select(j));
    this.hierarchyHost.appendChild(this.hierarchy.element);
    this.fillIkControls(motion.skeleton);
    this.rangeTo.value = String(motion.frameCount - 1);
    this.rangeFrom.max = this.rangeTo.max = String(motion.frameCount - 1);
    this.updateButtons();
    this.scene.viewport.requestRender();
  }

  // ---- Transport -------------------------------------------------------------------------

  frameCount(): number { return this.motion.frameCount; }
  frame(): number { return clampFrame(this.motion, Math.round(this.sampler.framePosition(this.time, this.looping)) % this.motion.frameCount); }
  frameTime(): number { return this.motion.frameTime; }
  seekFrame(k: number): void { this.time = clampFrame(this.motion, k) * this.motion.frameTime; this.scene.viewport.requestRender(); }
  playing(): boolean { return this.isPlaying; }
  setPlaying(on: boolean): void {
    // Paused, the view rests on a whole frame: the one IK edits and the scrubber shows.
    if (!on) this.time = this.frame() * this.motion.frameTime;
    this.isPlaying = on && this.motion.frameCount > 1;
    this.lastNow = -1;
    this.scene.viewport.requestRender();
  }
  speed(): number { return this.rate; }
  setSpeed(s: number): void { this.rate = s; }
  loop(): boolean { return this.looping; }
  setLoop(on: boolean): void { this.looping = on; }
  followRoot(): boolean { return this.follow; }
  setFollowRoot(on: boolean): void {
    this.follow = on;
    this.scene.setFollowRoot(on);
    if (on) this.scene.frameAt(this.fk, this.motion.skeleton.roots[0] ?? 0);
    else this.scene.frameAll(motionBounds(this.motion));
  }

  // ---- The frame loop --------------------------------------------------------------------

  private tick(now: number): boolean {
    const m = this.motion;
    if (this.session) {
      // While dragging, the pose is the session's (drawn on each move).
      this.transport.refresh();
      return false;
    }
    if (this.isPlaying) {
      const dt = this.lastNow < 0 ? 0 : Math.min(0.25, (now - this.lastNow) / 1000);
      this.time += dt * this.rate;
      const end = (m.frameCount - 1) * m.frameTime;
      if (!this.looping && this.time >= end) { this.time = end; this.isPlaying = false; }
      if (this.looping) this.time %= m.frameCount * m.frameTime;
    }
    this.lastNow = now;
    const root = m.skeleton.roots[0] ?? 0;
    if (this.liveSolver) {
      // Live clip targets: solve the shown frame, warm-started from the previous one while playback runs forward.
      const k = clampFrame(m, Math.floor(this.sampler.framePosition(this.time, this.looping)));
      if (k !== this.liveFrame) {
        if (k !== this.liveFrame + 1) this.liveSolver.reset();
        let r;
        try {
          r = this.liveSolver.solveFrame(frameView(m, k), this.theta);
        } catch (err) {
          this.liveBox.checked = false;
          this.liveSolver = null;
          this.clipStatus.textContent = err instanceof Error ? err.message : String(err);
          return false;
        }
        this.liveFrame = k;
        // The status line changes a few times a second, not every frame (it is for reading).
        if (!this.isPlaying || now - this.lastStatus > 250) {
          this.lastStatus = now;
          this.clipStatus.textContent = `frame ${k}: error ${r.error.toExponential(2)} m, ${r.iterations} iterations (${r.status})`;
        }
        forwardKinematics(m.skeleton, this.theta, this.fk);
      }
    } else {
      this.sampler.sample(this.time, this.looping);
      this.fk.Q.set(this.sampler.fk.Q);
      this.fk.p.set(this.sampler.fk.p);
      this.theta.set(frameView(m, this.frame()));
    }
    this.scene.draw(this.fk, root);
    this.placeHandleAndMarkers();
    this.transport.refresh();
    this.hierarchy?.refresh(this.theta, this.fk, now, !this.isPlaying);
    return this.isPlaying;
  }

  /** The handle sits on the effector when paused; pins show where their joints are. */
  private placeHandleAndMarkers(): void {
    const p = this.fk.p;
    const show = !this.isPlaying && this.effector >= 0 && !this.liveSolver;
    if (show) { const e = this.effector; this.handleAt[0] = p[3 * e]; this.handleAt[1] = p[3 * e + 1]; this.handleAt[2] = p[3 * e + 2]; }
    this.scene.showHandle(show ? this.handleAt : null);
    // Reused point arrays: this runs every frame while playing.
    const pins = this.pinPoints, targets = this.targetPoints;
    let i = 0;
    for (const j of this.pins) {
      const q = (pins[i] ??= [0, 0, 0]);
      q[0] = p[3 * j]; q[1] = p[3 * j + 1]; q[2] = p[3 * j + 2];
      i++;
    }
    pins.length = i;
    targets.length = 0;
    if (this.liveSolver) for (const e of this.liveSolver.problem.effectors) targets.push(e.target);
    this.scene.setMarkers(pins, targets);
  }

  // ---- Picking and hover -----------------------------------------------------------------

  private wirePointer(): void {
    const canvas = this.scene.viewport.canvas;
    let downAt: { x: number; y: number } | null = null;
    const move = (e: PointerEvent) => {
      if (this.scene.dragging) { this.hoverLabel.hidden = true; return; }
      const j = this.scene.pick(e.clientX, e.clientY);
      if (j < 0) { this.hoverLabel.hidden = true; canvas.style.cursor = ''; return; }
      const r = canvas.getBoundingClientRect();
      this.hoverLabel.hidden = false;
      this.hoverLabel.textContent = this.motion.skeleton.joints[j].name;
      this.hoverLabel.style.left = `${e.clientX - r.left + 12}px`;
      this.hoverLabel.style.top = `${e.clientY - r.top - 8}px`;
      canvas.style.cursor = 'pointer';
    };
    const down = (e: PointerEvent) => { downAt = { x: e.clientX, y: e.clientY }; };
    const up = (e: PointerEvent) => {
      // A click, not the end of an orbit drag or a handle drag.
      if (!downAt || Math.hypot(e.clientX - downAt.x, e.clientY - downAt.y) > 4 || this.scene.dragging) { downAt = null; return; }
      downAt = null;
      const j = this.scene.pick(e.clientX, e.clientY);
      if (j >= 0) this.select(j, true);
    };
    canvas.addEventListener('pointermove', move);
    canvas.addEventListener('pointerdown', down);
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointerleave', () => { this.hoverLabel.hidden = true; });
  }

  /** Selects a joint (hierarchy and scene); a click in the scene also makes it the effector. */
  private select(j: number, asEffector = false): void {
    if (this.selected >= 0 && this.scene.markOf(this.selected) === 'selected') this.scene.mark(this.selected, 'none');
    this.selected = j;
    this.hierarchy?.select(j);
    if (asEffector && this.motion.skeleton.parents[j] >= 0) this.setEffector(j);
    this.refreshMarks();
    this.scene.viewport.requestRender();
  }

  private refreshMarks(): void {
    const s = this.motion.skeleton;
    const base = this.effector >= 0 ? this.resolvedBase() : -1;
    for (let j = 0; j < s.jointCount; j++) {
      const m = j === this.effector ? 'effector' : this.pins.has(j) ? 'pinned' : j === base ? 'base' : j === this.selected ? 'selected' : 'none';
      this.scene.mark(j, m);
    }
  }

  // ---- Character IK ----------------------------------------------------------------------

  private ikSection(): HTMLElement {
    const sec = el('section', 'motion-ik');
    sec.append(el('h3', '', 'Character IK'));
    const p = el('p', 'muted', 'Pause, click a joint (or pick one here), then drag the handle. Pinned joints hold still; the edit goes into the undo history.');
    this.effectorSel.addEventListener('change', () => this.setEffector(Number(this.effectorSel.value)));
    this.baseSel.addEventListener('change', () => {
      this.baseChoice = this.baseSel.value === 'auto' ? 'auto' : Number(this.baseSel.value);
      this.refreshMarks();
      this.describeBase();
    });
    for (const s of MOTION_SOLVERS) this.solverSel.add(new Option(methodLabels[s.kind] ?? s.kind, s.kind));
    this.solverSel.value = 'lm';
    this.effectorSel.setAttribute('aria-label', 'End effector');
    this.baseSel.setAttribute('aria-label', 'Base');
    this.solverSel.setAttribute('aria-label', 'Solver');
    for (const o of [['offset', 'as an offset (the motion plays on)'], ['pose', 'as the pose (hold it)']]) this.rangeMode.add(new Option(o[1], o[0]));
    this.rangeBtn.type = 'button';
    this.rangeBtn.onclick = () => this.applyRange();
    const range = el('div', 'range-row');
    range.append(labelled('from', this.rangeFrom), labelled('to', this.rangeTo), labelled('fade', this.rangeFade));
    sec.append(p, labelled('Effector', this.effectorSel), labelled('Base', this.baseSel), labelled('Solver', this.solverSel),
      el('div', 'field-label', 'Pins'), this.pinBox, this.ikStatus, el('h4', '', 'Apply the edit to frames'), range, labelled('blend', this.rangeMode), this.rangeBtn);
    return sec;
  }

  private fillIkControls(s: Skeleton): void {
    const cands = effectorCandidates(s);
    this.effectorSel.textContent = '';
    this.effectorSel.add(new Option('(none)', '-1'));
    const limbs = el('optgroup');
    limbs.label = 'Hands and feet';
    const rest = el('optgroup');
    rest.label = 'Other joints';
    for (const c of cands) ((c.role === 'hand' || c.role === 'foot') && !c.endSite ? limbs : rest).appendChild(new Option(c.name, String(c.joint)));
    this.effectorSel.append(limbs, rest);
    this.baseSel.textContent = '';
    this.baseSel.add(new Option('auto', 'auto'));
    for (const j of s.joints) this.baseSel.add(new Option(j.name, String(j.index)));
    this.pinBox.textContent = '';
    for (const c of cands) {
      if (!PIN_ROLES.has(c.role) || c.endSite) continue;
      const box = el('input');
      box.type = 'checkbox';
      box.dataset.joint = String(c.joint);
      box.addEventListener('change', () => {
        if (box.checked) this.pins.add(c.joint); else this.pins.delete(c.joint);
        this.refreshMarks();
        this.describeBase();
        this.scene.viewport.requestRender();
      });
      const l = el('label', 'pin');
      l.append(box, ` ${c.name}`);
      this.pinBox.appendChild(l);
    }
    const hand = cands.find((c) => c.role === 'hand' && !c.endSite);
    this.setEffector(hand ? hand.joint : -1);
  }

  private setEffector(j: number): void {
    this.effector = j;
    this.effectorSel.value = String(j);
    this.pins.delete(j);
    for (const box of this.pinBox.querySelectorAll('input')) {
      const pj = Number(box.dataset.joint);
      box.checked = this.pins.has(pj);
      box.disabled = pj === j;
    }
    this.refreshMarks();
    this.describeBase();
    this.scene.viewport.requestRender();
  }

  private resolvedBase(): number {
    return resolveBase(this.motion.skeleton, this.effector, [...this.pins], this.baseChoice);
  }

  private describeBase(): void {
    const s = this.motion.skeleton;
    const auto = this.baseSel.options[0];
    if (this.effector < 0) { auto.text = 'auto'; this.ikStatus.textContent = 'Choose an effector to drag.'; return; }
    const b = this.resolvedBase();
    const planted = !jointInfo(s, b).endSite && b !== defaultBase(s, this.effector) && [...this.pins].includes(b);
    auto.text = `auto (${s.joints[b].name}${planted ? ', planted' : ''})`;
    this.ikStatus.textContent = `Drag ${s.joints[this.effector].name}; the path from ${s.joints[b].name} moves.`;
  }

  private choice(): SolverChoice {
    return { solver: solverByKind(this.solverSel.value) };
  }

  private dragStart(): void {
    if (this.effector < 0) return;
    this.isPlaying = false;
    const k = this.frame();
    this.seekFrame(k);
    try {
      this.session = new IkSession(this.motion.skeleton, frameView(this.motion, k), {
        effector: this.effector, base: this.baseChoice, pins: [...this.pins],
      }, this.choice());
      this.sessionFrame = k;
    } catch (err) {
      this.session = null;
      this.ikStatus.textContent = err instanceof Error ? err.message : String(err);
    }
  }

  private dragMove(x: number, y: number, z: number): void {
    const session = this.session;
    if (!session) return;
    const t0 = performance.now();
    let r;
    try {
      r = session.dragTo([x, y, z]);
    } catch (err) {
      // e.g. the two-joint method asked for a chain it cannot solve: say so, keep the pose.
      this.ikStatus.textContent = `${methodLabels[session.choice.solver.kind] ?? 'The solver'}: ${err instanceof Error ? err.message : String(err)}`;
      return;
    }
    forwardKinematics(this.motion.skeleton, session.theta, this.fk);
    this.theta.set(session.theta);
    this.scene.draw(this.fk, this.motion.skeleton.roots[0] ?? 0);
    const pins: number[][] = session.pins.map((p) => p.target);
    this.scene.setMarkers(pins, []);
    this.hierarchy?.refresh(this.theta, this.fk, t0, true);
    this.ikStatus.textContent = `${r.status} in ${r.iterations} iterations · error ${r.error.toExponential(2)}${session.pins.length ? ` · pins within ${r.pinError.toExponential(1)}` : ''} · ${(performance.now() - t0).toFixed(2)} ms`;
  }

  private dragEnd(): void {
    const session = this.session;
    this.session = null;
    if (!session) return;
    const k = this.sessionFrame;
    const before = Float64Array.from(frameView(this.motion, k));
    let changed = false;
    for (let i = 0; i < before.length; i++) if (before[i] !== session.theta[i]) { changed = true; break; }
    if (!changed) return;
    const label = `IK on ${this.motion.skeleton.joints[session.effector].name}, frame ${k}`;
    this.history = commit(this.history, this.motion, makeEdit(this.motion, label, k, session.theta.slice()));
    this.lastFrameEdit = { frame: k, before, after: session.theta.slice(), label };
    this.rangeFrom.value = String(Math.max(0, k - 10));
    this.rangeTo.value = String(Math.min(this.motion.frameCount - 1, k + 10));
    this.updateButtons();
    this.scene.viewport.requestRender();
  }

  /** Replaces the last frame edit by the same edit laid over a range with a smooth blend. */
  private applyRange(): void {
    const e = this.lastFrameEdit;
    if (!e) { this.ikStatus.textContent = 'Drag an effector first: the range takes the last edited frame.'; return; }
    const last = this.history.edits[this.history.cursor - 1];
    if (!last || last.label !== e.label) { this.ikStatus.textContent = 'The last edit is no longer the frame edit; drag again.'; return; }
    // Back to the clip without the frame edit, then one edit for the whole range.
    this.history = undo(this.history, this.motion);
    const opts = { from: Number(this.rangeFrom.value), to: Number(this.rangeTo.value), fade: Number(this.rangeFade.value), mode: this.rangeMode.value as BlendMode };
    const [first, lastFrame] = rangeSpan(this.motion, opts);
    const rows = blendEditIntoRange(this.motion, e.frame, e.after, opts);
    this.history = commit(this.history, this.motion, makeEdit(this.motion, `${e.label} → frames ${first}–${lastFrame}`, first, rows));
    this.lastFrameEdit = null;
    this.ikStatus.textContent = `Applied to frames ${first}–${lastFrame} (${opts.mode}, fade ${opts.fade}).`;
    this.updateButtons();
    this.scene.viewport.requestRender();
  }

  // ---- Clip targets ----------------------------------------------------------------------

  private clipSection(): HTMLElement {
    const sec = el('section', 'motion-clip-targets');
    sec.append(el('h3', '', 'Targets over the whole clip'));
    this.presetSel.add(new Option('Custom: the effector above', ''));
    for (const p of LAB_PRESETS) this.presetSel.add(new Option(`GAMES-105: ${p.title}`, p.id));
    this.presetSel.setAttribute('aria-label', 'Clip target preset');
    const desc = el('p', 'muted');
    this.presetSel.addEventListener('change', () => {
      const p = LAB_PRESETS.find((x) => x.id === this.presetSel.value);
      desc.textContent = p ? p.description : 'Each axis: fixed in the world, relative to the root, or where the clip has it, plus the value.';
      this.restartLive();
    });
    desc.textContent = 'Each axis: fixed in the world, relative to the root, or where the clip has it, plus the value.';
    const axes = el('div', 'axis-rows');
    ['x', 'y', 'z'].forEach((a, i) => {
      const mode = el('select');
      for (const m of ['world', 'root', 'clip']) mode.add(new Option(m === 'world' ? 'world' : m === 'root' ? 'root +' : 'clip +', m));
      mode.value = i === 1 ? 'world' : 'root';
      const value = numberInput(i === 1 ? 1.4 : i === 0 ? 0.1 : 0.3, 0.01);
      mode.setAttribute('aria-label', `${a} axis`);
      value.setAttribute('aria-label', `${a} value`);
      mode.addEventListener('change', () => this.restartLive());
      value.addEventListener('change', () => this.restartLive());
      this.axisModes.push(mode);
      this.axisValues.push(value);
      const row = el('div', 'axis-row');
      row.append(el('span', 'field-label', a), mode, value);
      axes.appendChild(row);
    });
    this.liveBox.type = 'checkbox';
    this.liveBox.addEventListener('change', () => this.restartLive());
    const live = el('label', 'pin');
    live.append(this.liveBox, ' solve live while playing');
    this.bakeBtn.type = 'button';
    this.bakeBtn.onclick = () => this.bake();
    sec.append(labelled('Preset', this.presetSel), desc, axes, live, this.bakeBtn, this.clipStatus);
    return sec;
  }

  private clipSetup(): ClipTargetSetup {
    const s = this.motion.skeleton;
    const id = this.presetSel.value as LabPresetId | '';
    if (id) return resolvePreset(s, id);
    if (this.effector < 0) throw new Error('choose an effector in Character IK first');
    return {
      base: this.resolvedBase(),
      targets: [{
        joint: this.effector,
        modes: this.axisModes.map((m) => m.value as AxisMode) as [AxisMode, AxisMode, AxisMode],
        values: this.axisValues.map((v) => Number(v.value) || 0) as [number, number, number],
      }],
    };
  }

  private restartLive(): void {
    this.liveSolver = null;
    this.liveFrame = -2;
    if (!this.liveBox.checked) { this.clipStatus.textContent = ''; this.scene.viewport.requestRender(); return; }
    try {
      this.liveSolver = new ClipTargetSolver(this.motion.skeleton, this.clipSetup(), this.choice());
      this.clipStatus.textContent = 'Solving each frame as it plays (not saved: “Solve whole clip” makes it an edit).';
    } catch (err) {
      this.liveBox.checked = false;
      this.clipStatus.textContent = err instanceof Error ? err.message : String(err);
    }
    this.scene.viewport.requestRender();
  }

  private bake(): void {
    try {
      const t0 = performance.now();
      const r = solveClipTargets(this.motion, this.clipSetup(), this.choice());
      const label = `Clip target (${this.presetSel.selectedOptions[0]?.text ?? 'custom'})`;
      this.history = commit(this.history, this.motion, makeEdit(this.motion, label, 0, r.motion.theta));
      this.liveBox.checked = false;
      this.restartLive();
      const its = r.iterations.reduce((a, b) => a + b, 0);
      this.clipStatus.textContent = `Solved ${this.motion.frameCount} frames in ${(performance.now() - t0).toFixed(0)} ms (${its} iterations), worst error ${r.worstError.toExponential(2)}.`;
      this.updateButtons();
    } catch (err) {
      this.clipStatus.textContent = err instanceof Error ? err.message : String(err);
    }
  }

  // ---- History and export ----------------------------------------------------------------

  private undoRedo(d: -1 | 1): void {
    this.history = d < 0 ? undo(this.history, this.motion) : redo(this.history, this.motion);
    this.lastFrameEdit = null;
    this.liveSolver?.reset();
    this.updateButtons();
    this.scene.viewport.requestRender();
  }

  private updateButtons(): void {
    this.undoBtn.disabled = !canUndo(this.history);
    this.redoBtn.disabled = !canRedo(this.history);
    this.undoBtn.title = canUndo(this.history) ? `Undo: ${this.history.edits[this.history.cursor - 1].label} (Ctrl+Z)` : 'Nothing to undo';
    this.redoBtn.title = canRedo(this.history) ? `Redo: ${this.history.edits[this.history.cursor].label} (Ctrl+Shift+Z)` : 'Nothing to redo';
  }

  exportBvh(): string {
    return writeBvh(clipFromMotion(this.motion));
  }

  /**
   * Saves the edited motion as a .bvh download. A long clip is written in the BVH
   * worker (bvh-client.ts), so the page keeps answering while 100 MB of text is made;
   * the button says so meanwhile.
   */
  private async download(): Promise<void> {
    if (this.exportBtn.disabled) return;
    const base = this.motion.name.replace(/\.bvh$/i, '').replace(/\s*\(built in\)$/i, '').replace(/[^\w.-]+/g, '-').toLowerCase() || 'motion';
    const name = `${base}${canUndo(this.history) ? '-edited' : ''}.bvh`;
    const label = this.exportBtn.textContent;
    this.exportBtn.disabled = true;
    this.exportBtn.textContent = 'Exporting…';
    let blob: Blob;
    try {
      blob = await this.client.writeFile(clipFromMotion(this.motion));
    } catch (err) {
      const message = `export failed: ${err instanceof Error ? err.message : String(err)}`;
      this.options.onError?.(message, { name: this.motion.name, message });
      return;
    } finally {
      this.exportBtn.disabled = false;
      this.exportBtn.textContent = label;
    }
    this.exported++;
    const url = URL.createObjectURL(blob);
    const a = el('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }

  // ---- For tests -------------------------------------------------------------------------

  probe(): Record<string, unknown> {
    const s = this.motion.skeleton;
    const fk = this.fk;
    const at = (j: number) => [fk.p[3 * j], fk.p[3 * j + 1], fk.p[3 * j + 2]];
    const screen = (j: number) => this.scene.toScreen(fk.p[3 * j], fk.p[3 * j + 1], fk.p[3 * j + 2]);
    const rect = this.scene.viewport.canvas.getBoundingClientRect();
    return {
      name: this.motion.name, frameCount: this.motion.frameCount, frame: this.frame(), time: this.time, playing: this.isPlaying,
      jointCount: s.jointCount, dofCount: s.dofCount,
      effector: this.effector >= 0 ? s.joints[this.effector].name : null,
      base: this.effector >= 0 ? s.joints[this.resolvedBase()].name : null,
      pins: [...this.pins].map((j) => s.joints[j].name),
      positions: Object.fromEntries(s.joints.map((j) => [j.name, at(j.index)])),
      onScreen: Object.fromEntries(s.joints.map((j) => { const p = screen(j.index); return [j.name, { x: p.x + rect.left, y: p.y + rect.top }]; })),
      ik: this.ikStatus.textContent, clip: this.clipStatus.textContent,
      target: this.session ? [...this.session.target] : this.scene.handlePosition(),
      dragging: this.session !== null,
      error: this.errorText, canUndo: canUndo(this.history), canRedo: canRedo(this.history),
      history: this.history.edits.slice(0, this.history.cursor).map((e) => e.label),
      stats: { ...this.scene.viewport.stats },
      frameTheta: Array.from(frameView(this.motion, this.frame())),
      exported: this.exported,
    };
  }

  /** θ of frame k of the loaded motion (for round-trip checks). */
  frameValues(k: number): number[] {
    return Array.from(frameView(this.motion, k));
  }

  dispose(): void {
    this.loadToken++;
    this.offFrame();
    for (const d of this.disposers) d();
    this.client.dispose();
    this.transport.dispose();
    this.hierarchy?.dispose();
    this.scene.dispose();
    this.root.remove();
    void this.host;
  }
}

interface KinelabGlobal { kinelab?: Record<string, unknown> }

export function mountMotionView(container: HTMLElement, options: MotionViewOptions = {}): MotionViewHandle {
  const view = new MotionView(container, options);
  if (options.bvhUrl) void view.openUrl(options.bvhUrl);
  const handle: MotionViewHandle = {
    openFile: (f) => view.openFile(f),
    openUrl: (u) => view.openUrl(u),
    openBuiltIn: (id) => view.openBuiltIn(id),
    exportBvh: () => view.exportBvh(),
    dispose: () => {
      view.dispose();
      const g = globalThis as KinelabGlobal;
      if (g.kinelab?.motion === testApi) delete g.kinelab.motion;
    },
  };
  const testApi = { ...handle, probe: () => view.probe(), frameValues: (k: number) => view.frameValues(k) };
  const g = globalThis as KinelabGlobal;
  g.kinelab ??= {};
  g.kinelab.motion = testApi;
  return handle;
}
