/**
 * The playground's 3D view: the chain, its target handle, the joint names, and what
 * a moment of the solve draws over them (residual, J's columns, CCD's vectors, the
 * ghost of the step, the manipulability ellipsoid). The pose on screen is `fk`.
 */
import { createFkState, forwardKinematics, type FkState } from '../../kinematics/fk';
import type { ChainPreset } from '../../explain/chains';
import { chainReach } from '../../explain/chains';
import { eventOverlay } from '../../explain/event-overlay';
import type { PlaygroundOverlay } from '../../explain/overlays';
import type { Problem } from '../../solvers/problem';
import type { TraceEvent } from '../../trace/trace';
import { ChainScene } from '../../scene/chain-scene';
import type { TargetHandleEvents } from '../../scene/target-handle';
import type { Ellipsoid } from '../../analysis/conditioning';
import { JointLabels } from '../../ui/joint-labels';

export class PlaygroundScene {
  readonly chain: ChainScene;
  /** The pose on screen. */
  readonly fk: FkState;
  /** Joint names over the 3D view (the 'labels' overlay). */
  readonly labels: JointLabels;
  private readonly fkGhost: FkState;
  private readonly ghostTheta: Float64Array;
  private readonly effectorTmp = new Float64Array(3);
  private readonly unsubscribeLabels: () => void;

  /** The canvas goes into `stage` before `hud`; `theta0` is the pose drawn first. */
  constructor(
    stage: HTMLElement,
    hud: HTMLElement,
    private readonly preset: ChainPreset,
    theta0: Float64Array,
    target: readonly [number, number, number],
    handle: TargetHandleEvents,
  ) {
    const { skeleton } = preset;
    this.fk = createFkState(skeleton);
    this.fkGhost = createFkState(skeleton);
    this.ghostTheta = new Float64Array(skeleton.dofCount);
    const reach = chainReach(skeleton, preset.base, preset.effector);
    forwardKinematics(skeleton, theta0, this.fk);
    const b = preset.base;
    this.chain = new ChainScene(stage, {
      skeleton,
      planar: preset.planar,
      effector: preset.effector,
      base: [this.fk.p[3 * b], this.fk.p[3 * b + 1], this.fk.p[3 * b + 2]],
      rMin: reach.rMin,
      rMax: reach.rMax,
      target,
      handle,
    });
    stage.insertBefore(this.chain.viewport.canvas, hud);
    this.labels = new JointLabels(stage, skeleton, preset.effector, this.chain);
    // Runs on every animation-frame tick, drawn or not: the names follow the joints after a
    // camera move or a new pose, and place returns at once when neither changed.
    this.unsubscribeLabels = this.chain.onFrame(() => {
      this.labels.place(this.fk.p);
      return false;
    });
  }

  get canvas(): HTMLCanvasElement {
    return this.chain.viewport.canvas;
  }

  /** Draws pose θ (radians / metres per DOF). */
  showPose(theta: ArrayLike<number>): void {
    forwardKinematics(this.preset.skeleton, theta, this.fk);
    this.chain.setPose(this.fk);
  }

  /** The effector's position in the pose on screen, in a buffer reused every frame. */
  effector(): Float64Array {
    const j = this.preset.effector,
      e = this.effectorTmp;
    e[0] = this.fk.p[3 * j];
    e[1] = this.fk.p[3 * j + 1];
    e[2] = this.fk.p[3 * j + 2];
    return e;
  }

  /** What event `e` (after `prev`) draws over the pose on screen, for the overlays switched on. */
  showEventOverlays(
    e: TraceEvent,
    prev: TraceEvent | null,
    problem: Problem,
    target: readonly [number, number, number],
    overlays: readonly PlaygroundOverlay[],
  ): void {
    const ov = eventOverlay(e, prev, problem, this.fk, target);
    const show = (o: PlaygroundOverlay) => overlays.includes(o);
    const o = this.chain.overlays;
    if (show('residual')) o.setResidual(ov.effector, target);
    else o.hideResidual();
    const cols = show('jacobian') ? ov.columns : undefined;
    if (cols) o.setColumns(cols.origin, cols.cols, cols.n, cols.highlight);
    else o.hideColumns();
    if (ov.ccd) o.setCcd(ov.ccd.pivot, ov.ccd.effector, ov.ccd.target, ov.ccd.axis);
    else o.hideCcd();
    if (show('ghost') && ov.ghostTheta) {
      this.ghostTheta.set(ov.ghostTheta);
      forwardKinematics(this.preset.skeleton, this.ghostTheta, this.fkGhost);
      this.chain.setGhost(this.fkGhost);
    } else this.chain.setGhost(null);
  }

  /** No method overlays and no ghost (FK mode, a drag). */
  hideMethodOverlays(): void {
    this.chain.overlays.hideAll();
    this.chain.setGhost(null);
  }

  /** The live drag's residual from the effector on screen to the target. */
  showResidual(target: readonly [number, number, number]): void {
    this.chain.overlays.setResidual(this.effector(), target);
  }

  /** The manipulability ellipsoid (null: none), drawn for steps ‖Δθ‖ ≤ `step`. */
  setEllipsoid(e: Ellipsoid | null, step?: number): void {
    this.chain.setEllipsoid(e, step);
  }

  /** The overlays that do not depend on the moment: frames, hinge axes, workspace, names. */
  applyOverlays(overlays: readonly PlaygroundOverlay[]): void {
    const has = (o: PlaygroundOverlay) => overlays.includes(o);
    this.chain.showFrames = has('frames');
    this.chain.showHinges = has('hinge-axes');
    this.chain.showWorkspace = has('workspace');
    this.labels.visible = has('labels');
    this.labels.place(this.fk.p);
  }

  /** The target handle: draggable and drawn in IK mode only (FK has no goal to show). */
  setHandle(on: boolean): void {
    this.chain.handle.enabled = on;
    this.chain.handle.object.visible = on;
    this.chain.requestRender();
  }

  dispose(): void {
    this.unsubscribeLabels();
    this.labels.dispose();
    this.chain.dispose();
  }
}
