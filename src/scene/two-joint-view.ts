/**
 * Two-joint IK's geometry over the arm: the axis l₀ₓ from the shoulder p₀ through the
 * target (the twist of step 3 turns about it), the swivel circle the elbow sweeps while
 * the hand stays on the target, and the pole vector h from p₀ with its part ĥ⊥ across
 * l₀ₓ, which picks the elbow's place on the circle (src/solvers/two-joint-swivel.ts);
 * also l₀₂ from p₀ to the hand, and the axis of the step's turn: the bend's at the elbow,
 * the alignment's, l₀₂ × l₀ₓ, at the shoulder.
 */
import { Group } from 'three';
import { Arrow, arrowMaterial } from './arrow';
import { Ring } from './ring';
import type { OverlayLabel } from './overlay-label';
import { palette } from '../explain/palette';
import { poleDirection, type SwivelCircle } from '../solvers/two-joint-swivel';
import { t } from '../i18n';

export class TwoJointView extends Group {
  private readonly axis: Arrow;
  private readonly pole: Arrow;
  private readonly poleAcross: Arrow;
  private readonly circle = new Ring(palette.step, 0.95);
  private readonly l02: Arrow;
  private readonly turnAxis: Arrow;
  labels: OverlayLabel[] = [];

  constructor(private readonly size: number) {
    super();
    this.name = 'two-joint';
    this.axis = new Arrow(arrowMaterial(palette.axis, 0.85), 0.014 * size);
    this.pole = new Arrow(arrowMaterial(palette.rho), 0.022 * size);
    this.poleAcross = new Arrow(arrowMaterial(palette.rho, 0.6), 0.014 * size);
    this.l02 = new Arrow(arrowMaterial(palette.effector, 0.9), 0.016 * size);
    this.turnAxis = new Arrow(arrowMaterial(palette.axis), 0.02 * size);
    this.add(this.axis, this.pole, this.poleAcross, this.circle, this.l02, this.turnAxis);
    this.visible = false;
  }

  /**
   * p₀, the target, the circle (null: out of reach) and the pole h (null: none drawn).
   * The pole is drawn from p₀ as long as the upper arm, its part across l₀ₓ from the circle's centre.
   */
  set(
    p0: ArrayLike<number>,
    target: ArrayLike<number>,
    circle: SwivelCircle | null,
    pole: ArrayLike<number> | null,
    l0: number,
  ): void {
    this.visible = true;
    this.labels = [];
    const dx = target[0] - p0[0],
      dy = target[1] - p0[1],
      dz = target[2] - p0[2];
    // The axis runs a little past the target, so its head does not hide the target.
    const k = 1 + (0.25 * this.size) / Math.max(Math.hypot(dx, dy, dz), 1e-9);
    this.axis.setVector(p0[0], p0[1], p0[2], k * dx, k * dy, k * dz);
    this.labels.push({
      text: t().scene.l0xAxis,
      at: [p0[0] + k * dx, p0[1] + k * dy, p0[2] + k * dz],
      colour: palette.axis,
    });
    this.circle.visible = false;
    this.poleAcross.visible = false;
    if (circle) {
      this.circle.set(circle.centre, circle.normal, circle.radius, 0.012 * this.size);
      if (circle.radius > 1e-9) {
        // ĥ⊥ picks the elbow, c ± r ĥ⊥: the name goes a quarter turn away, at c + r (n̂ × ĥ⊥), clear of both.
        const h = pole ? poleDirection(circle, pole) : null;
        if (h) {
          const r = circle.radius;
          const [c, n] = [circle.centre, circle.normal];
          this.poleAcross.setVector(c[0], c[1], c[2], r * h[0], r * h[1], r * h[2]);
          const q = [n[1] * h[2] - n[2] * h[1], n[2] * h[0] - n[0] * h[2], n[0] * h[1] - n[1] * h[0]];
          this.labels.push({
            text: t().scene.swivel,
            at: [c[0] + r * q[0], c[1] + r * q[1], c[2] + r * q[2]],
            colour: palette.step,
          });
        }
      }
    }
    this.pole.visible = false;
    const hn = pole ? Math.hypot(pole[0], pole[1], pole[2]) : 0;
    if (pole && hn > 1e-12) {
      const s = l0 / hn;
      this.pole.setVector(p0[0], p0[1], p0[2], s * pole[0], s * pole[1], s * pole[2]);
      this.labels.push({
        text: t().scene.pole,
        at: [p0[0] + s * pole[0], p0[1] + s * pole[1], p0[2] + s * pole[2]],
        colour: palette.rho,
      });
    }
  }

  /**
   * l₀₂, from p₀ to the hand f (named while it still points away from l₀ₓ), and the
   * axis the step turned about, at `pivot` (null: none), named `turnName`; drawn after set().
   */
  setArm(
    p0: ArrayLike<number>,
    f: ArrayLike<number>,
    target: ArrayLike<number>,
    pivot: ArrayLike<number>,
    turnAxis: ArrayLike<number> | null,
    turnName = t().scene.bendAxis,
  ): void {
    const ax = f[0] - p0[0],
      ay = f[1] - p0[1],
      az = f[2] - p0[2];
    this.l02.setVector(p0[0], p0[1], p0[2], ax, ay, az);
    const bx = target[0] - p0[0],
      by = target[1] - p0[1],
      bz = target[2] - p0[2];
    // cos of the angle between l₀₂ and l₀ₓ: named only while the two arrows are apart (more than about 3°).
    const c = (ax * bx + ay * by + az * bz) / Math.max(Math.hypot(ax, ay, az) * Math.hypot(bx, by, bz), 1e-18);
    if (c < 0.9985) this.labels.push({ text: 'l₀₂', at: [f[0], f[1], f[2]], colour: palette.effector });
    this.turnAxis.visible = false;
    if (turnAxis) {
      const L = 0.6 * this.size;
      this.turnAxis.setVector(pivot[0], pivot[1], pivot[2], L * turnAxis[0], L * turnAxis[1], L * turnAxis[2]);
      const at: [number, number, number] = [
        pivot[0] + L * turnAxis[0],
        pivot[1] + L * turnAxis[1],
        pivot[2] + L * turnAxis[2],
      ];
      this.labels.push({ text: turnName, at, colour: palette.axis });
    }
  }

  hide(): void {
    this.visible = false;
    this.labels = [];
  }
}
