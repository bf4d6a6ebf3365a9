/**
 * "Targets over the whole clip": a GAMES-105 preset or a custom target for the IK
 * panel's effector (each axis fixed in the world, relative to the root, or where
 * the clip has it, plus a value), solved live on the frame shown while the clip
 * plays (not saved), or over every frame at once as one undoable edit.
 *
 * The lab's one-pose tasks (part 1, the bonus) are solved as the lab does, on the
 * T-pose: the result opens as a one-frame clip beside the clip, which stays as it
 * was ("Back to …" returns to it). The axis fields show the chosen preset's target.
 */
import type { FkState } from '../../kinematics/fk';
import { forwardKinematics } from '../../kinematics/fk';
import { ClipTargetSolver, solveClipTargets, type AxisMode, type ClipTargetSetup } from '../../motion/clip-targets';
import { solvePoseTask, type PoseTaskResult } from '../../motion/lab-pose-task';
import { LAB_PRESETS, resolvePreset, type LabPreset } from '../../motion/lab-presets';
import { createMotion, frameView, type Motion } from '../../motion/motion';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import type { ClipDocument } from './clip-document';
import { motionDisplayName } from './display-name';
import { labelled, messageOf, numberInput } from './fields';
import type { IkPanel } from './ik-panel';

const AXIS_MODES: readonly AxisMode[] = ['world', 'root', 'clip'];
/** How often (ms) the live status line changes while playing: it is for reading. */
const STATUS_EVERY = 250;

export interface ClipTargetsHost {
  requestRender(): void;
  /** The history changed. */
  edited(): void;
  /** Shows another motion (a solved T-pose, or the clip it came from). */
  open(motion: Motion): void;
}

export class ClipTargetsPanel {
  readonly element = el('section', 'motion-clip-targets');
  readonly status = el('p', 'ik-status');
  private readonly presetSel = el('select');
  private readonly axisModes: HTMLSelectElement[] = [];
  private readonly axisValues: HTMLInputElement[] = [];
  private readonly liveBox = el('input');
  private readonly bakeBtn = el('button', '', t().motion.ik.clip.solveClip);
  private readonly backBtn = el('button', 'motion-back', '');
  /** The custom target's modes and values, kept while a preset fills the fields. */
  private custom: { modes: string[]; values: string[] } | null = null;
  /** The clip a T-pose task was solved beside ("Back to" reopens it). */
  private previous: Motion | null = null;
  private solver: ClipTargetSolver | null = null;
  private liveFrame = -2;
  private lastStatus = -Infinity;
  private readonly targetPoints: (readonly number[])[] = [];

  constructor(
    private readonly doc: ClipDocument,
    private readonly ik: IkPanel,
    private readonly host: ClipTargetsHost,
  ) {
    const w = t().motion.ik.clip;
    const sec = this.element;
    sec.append(el('h3', '', w.heading));
    this.presetSel.add(new Option(w.custom, ''));
    for (const p of LAB_PRESETS) this.presetSel.add(new Option(w.presetOption(presetWords(p).title), p.id));
    this.presetSel.setAttribute('aria-label', w.presetLabel);
    const desc = el('p', 'muted', w.customText);
    this.presetSel.addEventListener('change', () => {
      const preset = this.preset();
      desc.textContent = preset ? `${presetWords(preset).description} ${appliesText(preset)}` : w.customText;
      this.showPreset(preset);
      this.restart();
    });
    const axes = el('div', 'axis-rows');
    ['x', 'y', 'z'].forEach((a, i) => {
      const mode = el('select');
      for (const m of AXIS_MODES) mode.add(new Option(w.axisModes[m], m));
      mode.value = i === 1 ? 'world' : 'root';
      const value = numberInput(i === 1 ? 1.4 : i === 0 ? 0.1 : 0.3, 0.01);
      mode.setAttribute('aria-label', w.axis(a));
      value.setAttribute('aria-label', w.value(a));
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
    live.append(this.liveBox, w.live);
    const bakeBtn = this.bakeBtn;
    bakeBtn.type = 'button';
    bakeBtn.dataset.action = 'solve-clip-targets';
    bakeBtn.onclick = () => this.bake();
    this.backBtn.type = 'button';
    this.backBtn.hidden = true;
    this.backBtn.onclick = () => this.back();
    sec.append(labelled(w.preset, this.presetSel), desc, axes, live, bakeBtn, this.status, this.backBtn);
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

  /** A new motion: live solving stops, and "Back to" is for the motion it left. */
  reset(): void {
    this.solver = null;
    this.liveBox.checked = false;
    this.previous = null;
    this.backBtn.hidden = true;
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
      const w = t().motion.ik;
      const status = w.statuses[r.status] ?? r.status;
      this.status.textContent = w.clip.liveFrame(String(k), error, String(r.iterations), status);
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
    if (this.ik.effector < 0) throw new Error(t().motion.ik.clip.chooseEffector);
    const mode = (i: number) => AXIS_MODES.find((m) => m === this.axisModes[i].value) ?? 'world';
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
      this.status.textContent = t().motion.ik.clip.solving;
    } catch (err) {
      this.liveBox.checked = false;
      this.status.textContent = messageOf(err);
    }
    this.host.requestRender();
  }

  /** A preset's target in the axis fields (read-only while it is chosen); Custom gets its own back. */
  private showPreset(preset: LabPreset | undefined): void {
    const fields = [...this.axisModes, ...this.axisValues];
    if (preset) {
      this.custom ??= { modes: this.axisModes.map((m) => m.value), values: this.axisValues.map((v) => v.value) };
      const t = preset.targets[0];
      t.modes.forEach((m, a) => (this.axisModes[a].value = m));
      t.values.forEach((v, a) => (this.axisValues[a].value = String(v)));
    } else if (this.custom) {
      const c = this.custom;
      c.modes.forEach((m, a) => (this.axisModes[a].value = m));
      c.values.forEach((v, a) => (this.axisValues[a].value = v));
      this.custom = null;
    }
    for (const f of fields) f.disabled = preset !== undefined;
    const onePose = preset?.appliesTo === 't-pose';
    this.liveBox.disabled = onePose;
    if (onePose) this.liveBox.checked = false;
    const w = t().motion.ik.clip;
    this.bakeBtn.textContent = onePose ? w.solveTPose : w.solveClip;
  }

  /** A one-pose task of the lab: solved on the T-pose and opened as a one-frame clip beside this one. */
  private solvePose(preset: LabPreset): void {
    const m = this.doc.motion;
    const w = t().motion.ik.clip;
    const r = solvePoseTask(m.skeleton, preset.id, this.ik.choice());
    const name = w.tPoseName(motionDisplayName(m.name), presetWords(preset).title);
    this.host.open(createMotion(name, m.skeleton, r.theta, m.frameTime));
    this.previous = m;
    this.backBtn.textContent = w.backTo(motionDisplayName(m.name));
    this.backBtn.hidden = false;
    this.status.textContent = poseTaskWords(r);
  }

  private back(): void {
    const m = this.previous;
    if (!m) return;
    this.host.open(m);
    this.status.textContent = t().motion.ik.clip.backed(motionDisplayName(m.name));
  }

  private bake(): void {
    const doc = this.doc;
    const preset = this.preset();
    try {
      if (preset?.appliesTo === 't-pose') {
        this.solvePose(preset);
        return;
      }
      const w = t().motion.ik.clip;
      const t0 = performance.now();
      const r = solveClipTargets(doc.motion, this.setup(), this.ik.choice());
      doc.edit(w.editLabel(this.presetSel.selectedOptions[0]?.text ?? w.customName), 0, r.motion.theta);
      this.liveBox.checked = false;
      this.restart();
      const its = r.iterations.reduce((a, b) => a + b, 0);
      const ms = (performance.now() - t0).toFixed(0);
      const what = preset ? w.solvedWhat(presetWords(preset).title) : '';
      const frames = String(doc.motion.frameCount);
      this.status.textContent = w.solved(what, frames, ms, String(its), r.worstError.toExponential(2));
      this.host.edited();
    } catch (err) {
      this.status.textContent = messageOf(err);
    }
  }
}

/** Where a preset applies, for its description. */
function appliesText(preset: LabPreset): string {
  const w = t().motion.ik.clip;
  return preset.appliesTo === 't-pose' ? w.onTPose : w.everyFrame;
}

/** A preset's title and description in the page's language. */
function presetWords(preset: LabPreset): { title: string; description: string } {
  return t().motion.ik.clip.presetWords(preset.id, preset.title, preset.description);
}

/**
 * What a pose task did, in one line: the fixed joint, each effector and where it went, the error
 * reached (numbers as src/motion/lab-pose-task.ts's describePoseTask writes them).
 */
function poseTaskWords(r: PoseTaskResult): string {
  const w = t().motion.ik;
  const v = (p: readonly number[]) => `(${p.map((x) => x.toFixed(3)).join(', ')})`;
  const moved = r.effectors.map((e) => w.clip.movedTo(e.joint, v(e.target))).join(w.clip.and);
  const status = w.statuses[r.status] ?? r.status;
  return w.clip.poseTask(r.fixed, moved, r.error.toExponential(2), String(r.iterations), status);
}
