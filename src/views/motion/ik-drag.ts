/**
 * Editing a frame by dragging the handle: a drag starts an IK session on the paused
 * frame (effector, base and pins from the IK panel), each move solves and draws the
 * pose, and the release commits the frame as one undoable edit. "Apply to range"
 * then replaces that edit by the same edit blended over a range of frames.
 */
import { createFkState, forwardKinematics, type FkState } from '../../kinematics/fk';
import { blendEditIntoRange, rangeSpan } from '../../motion/blend';
import { IkSession, type IkStep } from '../../motion/character-ik';
import { frameView } from '../../motion/motion';
import type { MotionScene } from '../../scene/motion/motion-scene';
import { methodLabels } from '../../explain/method-colors';
import { t } from '../../i18n';
import type { ClipDocument } from './clip-document';
import { messageOf } from './fields';
import type { IkPanel } from './ik-panel';

/** Solver iterations per animation frame while dragging; the solve carries on next frame. */
export const STEPS_PER_FRAME = 8;
/** How often (ms) the status line and the hierarchy's values change while dragging: they are for reading. */
const STATUS_EVERY = 250;

export interface DragHost {
  /** Pauses playback and returns the whole frame it rests on. */
  pauseAt(): number;
  /** A pose was drawn from the drag (the hierarchy shows its values). */
  posed(now: number): void;
  /** The history changed. */
  edited(): void;
}

/** A run of key presses on one effector and frame: one edit, re-solved from the frame before it. */
interface KeyRun {
  readonly label: string;
  readonly target: [number, number, number];
}

export class IkDrag {
  private session: IkSession | null = null;
  private sessionFrame = 0;
  private keyRun: KeyRun | null = null;
  private keyFk: FkState | null = null;
  /** The latest pointer position, solved towards on the next frame when `pending`. */
  private readonly pendingTarget: [number, number, number] = [0, 0, 0];
  private pending = false;
  private lastStatus = -Infinity;
  /** Solves run (one per drawn drag frame at most): for the probe. */
  solves = 0;

  constructor(
    private readonly doc: ClipDocument,
    private readonly ik: IkPanel,
    private readonly scene: MotionScene,
    private readonly host: DragHost,
  ) {}

  get dragging(): boolean {
    return this.session !== null;
  }
  /** Where the drag's target is (the latest pointer position), while dragging. */
  get target(): number[] | null {
    return this.session ? [...this.pendingTarget] : null;
  }

  /** A new motion: any drag of the old one is dropped. */
  reset(): void {
    this.session = null;
    this.pending = false;
    this.keyRun = null;
    this.keyFk = null;
  }

  start(): void {
    const ik = this.ik;
    if (ik.effector < 0) return;
    const k = this.host.pauseAt();
    const motion = this.doc.motion;
    try {
      this.session = new IkSession(
        motion.skeleton,
        frameView(motion, k),
        {
          effector: ik.effector,
          base: ik.base,
          pins: ik.pinList,
        },
        ik.choice(),
      );
      this.sessionFrame = k;
      this.pendingTarget.splice(0, 3, ...this.session.target);
      this.pending = false;
      this.lastStatus = -Infinity;
    } catch (err) {
      this.session = null;
      ik.status.textContent = messageOf(err);
    }
  }

  /** The pointer moved the handle: the next animation frame solves towards the latest position. */
  move(x: number, y: number, z: number): void {
    if (!this.session) return;
    const t = this.pendingTarget;
    t[0] = x;
    t[1] = y;
    t[2] = z;
    this.pending = true;
  }

  /**
   * Once per animation frame while dragging: at most STEPS_PER_FRAME iterations towards
   * the latest pointer position, from the pose reached (pointer events in between only
   * move the target), and the solve carries on next frame until it stops. True when a
   * pose was drawn.
   */
  frame(now: number): boolean {
    const session = this.session;
    if (!session || (!this.pending && session.lastStep.status !== 'running')) return false;
    this.pending = false;
    return this.solveWith(session, now, false, () => session.dragStep(this.pendingTarget, STEPS_PER_FRAME));
  }

  /** Solves with `solve`, draws the pose and says how it went (at most four times a second unless `final`). */
  private solveWith(session: IkSession, now: number, final: boolean, solve: () => IkStep): boolean {
    const { doc, scene } = this;
    const t0 = performance.now();
    let r;
    try {
      r = solve();
    } catch (err) {
      // e.g. the two-joint method asked for a chain it cannot solve: say so, keep the pose.
      const w = t().motion.ik;
      const solver = methodLabels[session.choice.solver.kind] ?? w.theSolver;
      this.ik.status.textContent = w.solverFailed(solver, messageOf(err));
      return false;
    }
    this.solves++;
    forwardKinematics(doc.motion.skeleton, session.theta, doc.fk);
    doc.theta.set(session.theta);
    scene.draw(doc.fk, doc.motion.skeleton.roots[0] ?? 0);
    scene.setMarkers(
      session.pins.map((p) => p.target),
      [],
    );
    if (final || now - this.lastStatus >= STATUS_EVERY) this.report(session, r, now, performance.now() - t0);
    return true;
  }

  /** The status line and the hierarchy's values for a solve that took `ms` (null: the last frame's solve). */
  private report(session: IkSession, r: IkStep, now: number, ms: number | null): void {
    this.lastStatus = now;
    this.host.posed(now);
    const w = t().motion.ik;
    const pins = session.pins.length ? w.pinsWithin(r.pinError.toExponential(1)) : '';
    const error = r.error.toExponential(2);
    const status = w.statuses[r.status] ?? r.status;
    const took = ms === null ? '' : w.took(ms.toFixed(2));
    this.ik.status.textContent = w.dragStatus(status, String(r.iterations), error, pins, took);
  }

  /**
   * Moves the effector's target by `d` from the keyboard: a whole drag (start, one move,
   * release) per press. Presses in a row on the same effector and frame make one edit,
   * solved from the frame before the first of them to the target they add up to.
   * Returns what the move did, in words (for the live region), or null if nothing moved.
   */
  nudge(d: readonly [number, number, number]): string | null {
    const { ik, doc } = this;
    if (ik.effector < 0 || this.session) return null;
    const k = this.host.pauseAt();
    const name = doc.motion.skeleton.joints[ik.effector].name;
    const label = t().motion.ik.keysEditLabel(name, String(k));
    const run = this.keyRun;
    const target: [number, number, number] =
      run && run.label === label && doc.lastEdit === label ? run.target : this.effectorOn(k, ik.effector);
    if (run && target === run.target) doc.undo();
    for (let a = 0; a < 3; a++) target[a] += d[a];
    this.start();
    const session = this.session as IkSession | null;
    if (!session) return null;
    this.move(target[0], target[1], target[2]);
    this.end(label);
    const error = session.lastStep.error;
    this.keyRun = { label, target };
    const at = target.map((v) => v.toFixed(3)).join(', ');
    return t().motion.ik.nudged(name, at, error.toExponential(1));
  }

  /** World position of joint j on frame k of the clip. */
  private effectorOn(k: number, j: number): [number, number, number] {
    const m = this.doc.motion;
    const fk = (this.keyFk ??= createFkState(m.skeleton));
    forwardKinematics(m.skeleton, frameView(m, k), fk);
    return [fk.p[3 * j], fk.p[3 * j + 1], fk.p[3 * j + 2]];
  }
  end(label?: string): void {
    const session = this.session;
    if (!session) return;
    // The release solves to the end (the solver's own stopping rules): the edit is the converged pose.
    if (this.pending || session.lastStep.status === 'running') {
      this.pending = false;
      this.solveWith(session, performance.now(), true, () => session.dragTo(this.pendingTarget));
    } else this.report(session, session.lastStep, performance.now(), null);
    this.session = null;
    const { doc } = this;
    const k = this.sessionFrame;
    const before = Float64Array.from(frameView(doc.motion, k));
    let changed = false;
    for (let i = 0; i < before.length; i++)
      if (before[i] !== session.theta[i]) {
        changed = true;
        break;
      }
    if (!changed) return;
    const name = label ?? t().motion.ik.editLabel(doc.motion.skeleton.joints[session.effector].name, String(k));
    doc.edit(name, k, session.theta.slice());
    doc.lastFrameEdit = { frame: k, before, after: session.theta.slice(), label: name };
    this.ik.proposeRange(k, doc.motion.frameCount);
    this.host.edited();
  }

  /** Replaces the last frame edit by the same edit laid over a range with a smooth blend. */
  applyRange(): void {
    const { doc, ik } = this;
    const w = t().motion.ik;
    const e = doc.lastFrameEdit;
    if (!e) {
      ik.status.textContent = w.dragFirst;
      return;
    }
    if (doc.lastEdit !== e.label) {
      ik.status.textContent = w.notFrameEdit;
      return;
    }
    // Back to the clip without the frame edit, then one edit for the whole range.
    doc.undo();
    const opts = ik.range();
    const [first, lastFrame] = rangeSpan(doc.motion, opts);
    const rows = blendEditIntoRange(doc.motion, e.frame, e.after, opts);
    doc.edit(w.rangeEditLabel(e.label, String(first), String(lastFrame)), first, rows);
    const mode = w.modeNames[opts.mode ?? 'offset'];
    ik.status.textContent = w.applied(String(first), String(lastFrame), mode, String(opts.fade));
    this.host.edited();
  }
}
