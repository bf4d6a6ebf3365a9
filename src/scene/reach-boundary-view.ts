/**
 * The boundary of a two-link arm's reachable set, the two circles where only one pose
 * reaches: ‖x̃ − p₀‖ = l₀ + l₁, the arm fully stretched, and ‖x̃ − p₀‖ = |l₀ − l₁|, the arm
 * fully folded. Every target between them is reached by many poses. Drawn as rings
 * about p₀ in the plane of the arm (the plane of p₀, the elbow and the target), where
 * the straight and the folded arm lie.
 */
import { Group } from 'three';
import { Ring } from './ring';
import type { OverlayLabel } from './overlay-label';
import { palette } from '../explain/palette';
import { t } from '../i18n';

export class ReachBoundaryView extends Group {
  private readonly outer = new Ring(palette.unreachable, 0.9);
  private readonly inner = new Ring(palette.unreachable, 0.9);
  labels: OverlayLabel[] = [];

  constructor(private readonly size: number) {
    super();
    this.name = 'reach-boundary';
    this.add(this.outer, this.inner);
    this.visible = false;
  }

  /**
   * Rings of radius rMax and rMin about p0 with unit normal `normal`; `inPlane` a unit
   * vector in their plane, where the labels go; `twoLinks` names the radii l₀ + l₁ and
   * |l₀ − l₁| (else Σ lᵢ and r_min).
   */
  set(
    p0: ArrayLike<number>,
    normal: ArrayLike<number>,
    inPlane: ArrayLike<number>,
    rMin: number,
    rMax: number,
    twoLinks = true,
  ): void {
    this.visible = true;
    const tube = 0.012 * this.size;
    this.outer.set(p0, normal, rMax, tube);
    this.inner.set(p0, normal, rMin, tube);
    // Labels away from the target's direction u: at 60° from it on the outer circle, across on the inner.
    const u = inPlane;
    const w = [
      normal[1] * u[2] - normal[2] * u[1],
      normal[2] * u[0] - normal[0] * u[2],
      normal[0] * u[1] - normal[1] * u[0],
    ];
    const at = (r: number, c: number, s: number): [number, number, number] => [
      p0[0] + r * (c * u[0] + s * w[0]),
      p0[1] + r * (c * u[1] + s * w[1]),
      p0[2] + r * (c * u[2] + s * w[2]),
    ];
    this.labels = [
      {
        text: t().scene.stretched(twoLinks ? 'd = l₀ + l₁' : 'd = Σ lᵢ'),
        at: at(rMax, Math.cos(Math.PI / 3), Math.sin(Math.PI / 3)),
        colour: palette.unreachable,
      },
    ];
    if (rMin > 1e-9)
      this.labels.push({
        text: t().scene.folded(twoLinks ? 'd = |l₀ − l₁|' : 'd = r_min'),
        at: at(rMin, 0, -1),
        colour: palette.unreachable,
      });
  }

  hide(): void {
    this.visible = false;
    this.labels = [];
  }
}
