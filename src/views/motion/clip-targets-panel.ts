/**
 * "Targets over the whole clip": a GAMES-105 preset or a custom target for the IK
 * panel's effector (each axis fixed in the world, relative to the root, or where
 * the clip has it, plus a value), solved live on the frame shown while the clip
 * plays (not saved), or over every frame at once as one undoable edit.
 */
import type { FkState } from '../../kinematics/fk';
import { forwardKinematics } from '../../kinematics/fk';
import { ClipTargetSolver, solveClipTargets, type AxisMode, type ClipTargetSetup } from '../../motion/clip-targets';
import { LAB_PRESETS, resolvePreset } from '../../motion/lab-presets';
import { frameView } from '../../motion/motion';
import { el } from '../../ui/el';
import type { ClipDocument } from './clip-document';
import { labelled, messageOf, numberInput } from './fields';
import type { IkPanel } from './ik-panel';

const AXIS_MODES: readonly (readonly [AxisMode, string])[] = [
  ['world', 'world'],
  ['root', 'root +'],
  ['clip', 'clip +'],
];
const CUSTOM = 'Each axis: fixed in the world, relative to the root, or where the clip has it, plus the value.';
/** How often (ms) the live status line changes while playing: it is for reading. */
const STATUS_EVERY = 250;

export interface ClipTargetsHost {
  requestRender(): void;
  /** The history changed. */
  edited(): void;
}

export class ClipTargetsPanel {
  readonly element = el('section', 'motion-clip-targets');
  readonly status = el('p', 'ik-status');
  private readonly presetSel = el('select');
  private readonly axisModes: HTMLSelectElement[] = [];
  private readonly axisValues: HTMLInputElement[] = [];
  private readonly liveBox = el('input');
  private solver: ClipTargetSolver | null = null;
  private liveFrame = -2;
  private lastStatus = -Infinity;
  private readonly targetPoints: (readonly number[])[] = [];

  constructor(
    private readonly doc: ClipDocument,
    private readonly ik: IkPanel,
    private readonly host: ClipTargetsHost,
  ) {
    const sec = this.element;
    sec.append(el('h3', '', 'Targets over the whole clip'));
    this.presetSel.add(new Option('Custom: the effector above', ''));
    for (const p of LAB_PRESETS) this.presetSel.add(new Option(`GAMES-105: ${p.title}`, p.id));
    this.presetSel.setAttribute('aria-label', 'Clip target preset');
    const desc = el('p', 'muted', CUSTOM);
    this.presetSel.addEventListener('change', () => {
      desc.textContent = this.preset()?.description ?? CUSTOM;
      this.restart();
    });
    const axes = el('div', 'axis-rows');
    ['x', 'y', 'z'].forEach((a, i) => {
      const mode = el('select');
      for (const [m, text] of AXIS_MODES) mode.add(new Option(text, m));
      mode.value = i === 1 ? 'world' : 'root';
      const value = numberInput(i === 1 ? 1.4 : i === 0 ? 0.1 : 0.3, 0.01);
      mode.setAttribute('aria-label', `${a} axis`);
      value.setAttribute('aria-label', `${a} value`);
      mode.addEventListener('change', () => this.restart());
      value.addEventListener('change', () => this.restart());
      this.axisModes.push(mode);
      this.axisValues.push(value);
      const row = el('div', 'axis-row');
      row.append(el('span', 'field-label', a), mode, value);
      axes.appendChild(row);
    });
    this.liveBox.type = 'checkbox';
    this.liveBox.addEventListener('change', () => this.restart());
    const live = el('label', 'pin');
    live.append(this.liveBox, ' solve live while playing');
    const bakeBtn = el('button', '', 'Solve whole clip');
    bakeBtn.type = 'button';
    bakeBtn.onclick = () => this.bake();
    sec.append(labelled('Preset', this.presetSel), desc, axes, live, bakeBtn, this.status);
  }

  /** Whether the frame shown is solved live (its pose is the solver's, not the clip's). */
  get live(): boolean {
    return this.solver !== null;
  }
  /** The live targets, to draw (one reused array: read every frame while playing). */
  get targets(): readonly (readonly number[])[] {
    const out = this.targetPoints;
    out.length = 0;
    if (this.solver) for (const e of this.solver.problem.effectors) out.push(e.target);
    return out;
  }

  /** A new motion: live solving stops. */
  reset(): void {
    this.solver = null;
    this.liveBox.checked = false;
  }

  /** The clip changed under the live solver (undo, redo): it starts again from the frame shown. */
  clipChanged(): void {
    this.solver?.reset();
  }

  /**
   * Solves frame k into θ and its FK, warm-started from the previous frame while
   * playback runs forward. False (and live solving off) when the solver fails.
   */
  solveLive(k: number, theta: Float64Array, fk: FkState, now: number, playing: boolean): boolean {
    const solver = this.solver;
    if (!solver) return false;
    if (k === this.liveFrame) return true;
    if (k !== this.liveFrame + 1) solver.reset();
    const m = this.doc.motion;
    let r;
    try {
      r = solver.solveFrame(frameView(m, k), theta);
    } catch (err) {
      this.reset();
      this.status.textContent = messageOf(err);
      return false;
    }
    this.liveFrame = k;
    if (!playing || now - this.lastStatus > STATUS_EVERY) {
      this.lastStatus = now;
      const error = r.error.toExponential(2);
      this.status.textContent = `frame ${k}: error ${error} m, ${r.iterations} iterations (${r.status})`;
    }
    forwardKinematics(m.skeleton, theta, fk);
    return true;
  }

  private preset() {
    return LAB_PRESETS.find((p) => p.id === this.presetSel.value);
  }

  private setup(): ClipTargetSetup {
    const s = this.doc.motion.skeleton;
    const preset = this.preset();
    if (preset) return resolvePreset(s, preset.id);
    if (this.ik.effector < 0) throw new Error('choose an effector in Character IK first');
    const mode = (i: number) => AXIS_MODES.find(([m]) => m === this.axisModes[i].value)?.[0] ?? 'world';
    const value = (i: number) => Number(this.axisValues[i].value) || 0;
    return {
      base: this.ik.resolvedBase(),
      targets: [
        {
          joint: this.ik.effector,
          modes: [mode(0), mode(1), mode(2)],
          values: [value(0), value(1), value(2)],
        },
      ],
    };
  }

  private restart(): void {
    this.solver = null;
    this.liveFrame = -2;
    if (!this.liveBox.checked) {
      this.status.textContent = '';
      this.host.requestRender();
      return;
    }
    try {
      this.solver = new ClipTargetSolver(this.doc.motion.skeleton, this.setup(), this.ik.choice());
      this.status.textContent = 'Solving each frame as it plays (not saved: “Solve whole clip” makes it an edit).';
    } catch (err) {
      this.liveBox.checked = false;
      this.status.textContent = messageOf(err);
    }
    this.host.requestRender();
  }

  private bake(): void {
    const doc = this.doc;
    try {
      const t0 = performance.now();
      const r = solveClipTargets(doc.motion, this.setup(), this.ik.choice());
      doc.edit(`Clip target (${this.presetSel.selectedOptions[0]?.text ?? 'custom'})`, 0, r.motion.theta);
      this.liveBox.checked = false;
      this.restart();
      const its = r.iterations.reduce((a, b) => a + b, 0);
      const ms = (performance.now() - t0).toFixed(0);
      this.status.textContent =
        `Solved ${doc.motion.frameCount} frames in ${ms} ms (${its} iterations), ` +
        `worst error ${r.worstError.toExponential(2)}.`;
      this.host.edited();
    } catch (err) {
      this.status.textContent = messageOf(err);
    }
  }
}
