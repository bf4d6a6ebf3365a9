/**
 * J's conditioning at the pose on screen, kept for the formula panel and drawn as the
 * manipulability ellipsoid (when that overlay is on). The ellipsoid is drawn for one
 * step length ‖Δθ‖ per chain, taken at the chain's own start pose, so that two links
 * of the same chain show ellipsoids on the same scale.
 */
import { chainReach, type ChainPreset } from '../../explain/chains';
import { ellipsoidStepFor } from '../../scene/chain-scene';
import type { Problem } from '../../solvers/problem';
import { poseConditioning, type PanelConditioning } from './conditioning';
import type { PlaygroundScene } from './scene-host';
import { fromDegrees } from './session';

export class ConditioningView {
  /** ‖Δθ‖ (rad) the ellipsoid is drawn for. */
  readonly step: number;
  private cond: PanelConditioning | null = null;

  constructor(
    private readonly scene: PlaygroundScene,
    private readonly preset: ChainPreset,
    problem: Problem,
  ) {
    const { rMax } = chainReach(preset.skeleton, preset.base, preset.effector);
    const { sigmaMax } = poseConditioning(problem, fromDegrees(preset, preset.theta0Deg), preset.planar);
    this.step = ellipsoidStepFor(sigmaMax, rMax);
  }

  /** At the pose on screen; null while there is none to speak of (a drag, no trace). */
  get current(): PanelConditioning | null {
    return this.cond;
  }

  /** σ_min, cond(J) and the ellipsoid at pose θ; the ellipsoid drawn when `showEllipsoid`. */
  update(problem: Problem, theta: ArrayLike<number>, showEllipsoid: boolean): void {
    try {
      this.cond = poseConditioning(problem, theta, this.preset.planar);
    } catch {
      // A pose the Jacobian cannot take (it should not happen for the presets): show no numbers rather than wrong ones.
      this.cond = null;
    }
    this.scene.setEllipsoid(showEllipsoid ? (this.cond?.ellipsoid ?? null) : null, this.step);
  }

  /** No numbers and no ellipsoid. */
  clear(): void {
    this.cond = null;
    this.scene.setEllipsoid(null);
  }
}
