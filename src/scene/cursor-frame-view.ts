/**
 * The frame of the joint a step is about, drawn over the bones so that the axis the text
 * names is seen: the joint's x, y, z axes (Q_i e_x, Q_i e_y, Q_i e_z, thick, in RGB) and,
 * from the same origin, the world's x axis (thin), so the turn between them reads directly.
 * A joint's x axis runs along its bone, where the frames overlay hides it.
 */
import { Group } from 'three';
import { Arrow, arrowMaterial } from './arrow';
import type { OverlayLabel } from './overlay-label';
import { palette } from '../explain/palette';
import { t } from '../i18n';
import { jointName } from '../explain/words';

const AXIS_COLOURS = [palette.axisX, palette.axisY, palette.axisZ] as const;
const NAMES = ['x', 'y', 'z'] as const;

export class CursorFrameView extends Group {
  private readonly axes: Arrow[];
  private readonly worldX: Arrow;
  labels: OverlayLabel[] = [];

  constructor(private readonly size: number) {
    super();
    this.name = 'cursor-frame';
    this.axes = AXIS_COLOURS.map((c) => {
      const m = arrowMaterial(c);
      m.depthTest = false;
      const a = new Arrow(m, 0.03 * size);
      a.renderOrder = 12;
      return a;
    });
    const w = arrowMaterial(palette.muted, 0.8);
    w.depthTest = false;
    this.worldX = new Arrow(w, 0.015 * size);
    this.worldX.renderOrder = 11;
    this.add(...this.axes, this.worldX);
    this.visible = false;
  }

  /**
   * The frame at `origin` with world axes `axes` (unit, the columns of Q_i); `name` the
   * joint's, `bone` its bone's length (0: none), which the axes follow so that a small
   * joint of a character is not lost under arrows sized for its whole body.
   */
  set(origin: ArrayLike<number>, axes: readonly (readonly number[])[], name: string, bone = 0): void {
    this.visible = true;
    const L = Math.max(0.9 * this.size, 0.7 * bone);
    for (const a of this.axes) a.radius = 0.033 * L;
    this.worldX.radius = 0.017 * L;
    this.labels = [];
    this.axes.forEach((a, k) => {
      const v = axes[k];
      a.setVector(origin[0], origin[1], origin[2], L * v[0], L * v[1], L * v[2]);
      const at: [number, number, number] = [origin[0] + L * v[0], origin[1] + L * v[1], origin[2] + L * v[2]];
      this.labels.push({ text: t().scene.axisOf(NAMES[k], jointName(name)), at, colour: AXIS_COLOURS[k] });
    });
    this.worldX.setVector(origin[0], origin[1], origin[2], 0.75 * L, 0, 0);
    this.labels.push({
      text: t().scene.worldX,
      at: [origin[0] + 0.75 * L, origin[1], origin[2]],
      colour: palette.muted,
    });
  }

  hide(): void {
    this.visible = false;
    this.labels = [];
  }
}
