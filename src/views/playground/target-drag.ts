/**
 * Moving the target: while it is dragged (or nudged with a key) the solver re-solves
 * once per animation frame from the pose on screen (the session's fast path) towards
 * the latest pointer position, however many pointer events came in between. A frame's
 * solve is capped (LIVE_MAX_ITERATIONS); when it used the whole cap and was still
 * getting closer, the next frames carry on from the pose reached while the target
 * stays put. The status line shows the live error, a few times a second (it is for
 * reading, and each write costs the page a layout). When the move ends, the pose
 * before it becomes θ₀ and the owner records the solve from there (onEnd).
 */
import type { PlaygroundOverlay } from '../../explain/overlays';
import type { TargetHandleEvents } from '../../scene/target-handle';
import type { PlaygroundScene } from './scene-host';
import type { PlaygroundSession } from './session';
import { dragStatus } from './status';
import { t } from '../../i18n';

export interface DragHooks {
  /** Whether the target can move now (IK mode). */
  canMove(): boolean;
  overlays(): readonly PlaygroundOverlay[];
  /** A move starts: stop playing, forget J's conditioning at the cursor (the ellipsoid goes too). */
  onBegin(): void;
  /** A move ended at `target` (quantised), from the pose `theta0Deg` on screen when it began. */
  onEnd(theta0Deg: number[], target: [number, number, number]): void;
  status(html: string): void;
  toast(message: string): void;
}

/** Frames a capped solve may carry on for while the target stays put. */
const CARRY_FRAMES = 30;
/** How often (ms) the status line changes while dragging. */
const STATUS_EVERY = 100;

export class TargetDrag {
  private dragging = false;
  private pending = false;
  /** Frames left to carry on a capped solve (0: it stopped by the solver's own rules, or no gain). */
  private carry = 0;
  /** The error of the frame before (to tell whether a capped solve still gets closer). */
  private previousError = Infinity;
  private lastStatus = -Infinity;
  /** The last live solve's error (for the probe). */
  liveError = 0;
  /** What the scene's target handle calls. */
  readonly handle: TargetHandleEvents;
  private scene: PlaygroundScene | null = null;

  constructor(
    private readonly session: PlaygroundSession,
    private readonly hooks: DragHooks,
  ) {
    this.handle = {
      onDragStart: () => this.begin(),
      onMove: (x, y, z) => {
        this.session.setTarget(x, y, z);
        this.pending = true;
        this.carry = CARRY_FRAMES;
      },
      onDragEnd: () => this.end(),
      onRotate: (x, y, z, w) => {
        this.session.setOrientation([x, y, z, w]);
        this.pending = true;
        this.carry = CARRY_FRAMES;
      },
    };
  }

  /** The scene is made after the handle's events it takes: attach it once it exists. */
  attach(scene: PlaygroundScene): void {
    this.scene = scene;
  }

  /** The target moved by `d` at once (a key press): one move from start to end. */
  nudge(d: readonly [number, number, number]): void {
    const t = this.session.target;
    this.begin();
    this.session.setTarget(t[0] + d[0], t[1] + d[1], t[2] + d[2]);
    this.scene?.chain.setTarget(t[0], t[1], t[2]);
    this.pending = true;
    this.end();
  }

  /** Once per animation frame: a live solve when the target moved; true = draw this frame. */
  frame(): boolean {
    if (!this.dragging || (!this.pending && this.carry <= 0)) return false;
    this.liveSolve(false);
    return true;
  }

  private begin(): void {
    if (!this.hooks.canMove()) return;
    this.dragging = true;
    this.carry = 0;
    this.previousError = Infinity;
    this.lastStatus = -Infinity;
    // The pose on screen is where the move starts (and becomes θ₀ when it ends).
    this.session.beginDrag();
    this.scene?.hideMethodOverlays();
    this.hooks.onBegin();
  }

  private end(): void {
    if (!this.dragging) return;
    this.dragging = false;
    this.carry = 0;
    if (this.pending) this.liveSolve(true);
    const { theta0Deg, target } = this.session.endDrag();
    this.scene?.chain.setTarget(...target);
    this.hooks.onEnd(theta0Deg, target);
  }

  /** One live solve at the current target (the fast path), drawn at once; `final` writes the status whatever the time. */
  private liveSolve(final: boolean): void {
    this.pending = false;
    let iterations: number;
    try {
      const r = this.session.solveLive();
      this.liveError = r.error;
      iterations = r.iterations;
      // Carry on next frame only while the capped solve still gets closer.
      this.carry = r.status === 'max-iterations' && r.error < this.previousError ? this.carry - 1 : 0;
      this.previousError = r.error;
    } catch (e) {
      this.carry = 0;
      this.hooks.toast(t().playground.couldNotSolve(e instanceof Error ? e.message : String(e)));
      return;
    }
    this.scene?.showPose(this.session.theta);
    if (this.hooks.overlays().includes('residual')) this.scene?.showResidual(this.session.target);
    const now = performance.now();
    if (!final && now - this.lastStatus < STATUS_EVERY) return;
    this.lastStatus = now;
    this.hooks.status(dragStatus(this.liveError, iterations));
  }
}
