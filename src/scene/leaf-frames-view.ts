/**
 * Leaf-to-root FK's intermediate x, each drawn in the frame it is written in: an arrow
 * from the frame's origin p_j to the point, and for the current one its coordinates as
 * legs along the frame's own axes, x₀ Q_j e_x then x₁ Q_j e_y then x₂ Q_j e_z (red,
 * green, blue), so the numbers of the step can be read off the picture. The earlier
 * frames' arrows stay, fainter: all of them end at the same point.
 */
import { Group } from 'three';
import { Arrow, arrowMaterial } from './arrow';
import type { OverlayLabel } from './overlay-label';
import { palette } from '../explain/palette';
import type { LeafFrameX } from '../explain/leaf-to-root-frames';
import { textNumber } from '../explain/tex';
import { t } from '../i18n';
import { jointName } from '../explain/words';

const AXIS_COLOURS = [palette.axisX, palette.axisY, palette.axisZ] as const;

export class LeafFramesView extends Group {
  private readonly current: Arrow;
  private readonly earlier: Arrow[] = [];
  private readonly legs: Arrow[];
  private readonly earlierMaterial = arrowMaterial(palette.step, 0.45);
  labels: OverlayLabel[] = [];

  constructor(private readonly size: number) {
    super();
    this.name = 'leaf-to-root-x';
    const onTop = arrowMaterial(palette.step);
    // Drawn over the bones: an intermediate x often runs along one.
    onTop.depthTest = false;
    this.current = new Arrow(onTop, 0.024 * size);
    this.current.renderOrder = 10;
    this.legs = AXIS_COLOURS.map((c) => {
      const m = arrowMaterial(c, 0.9);
      m.depthTest = false;
      const a = new Arrow(m, 0.012 * size);
      a.renderOrder = 11;
      return a;
    });
    this.add(this.current, ...this.legs);
    this.visible = false;
  }

  /** The frames up to the cursor, the last one current; `planar` writes two coordinates. */
  set(frames: readonly LeafFrameX[], planar: boolean): void {
    this.labels = [];
    this.visible = frames.length > 0;
    const last = frames.at(-1);
    if (!last) return;
    while (this.earlier.length < frames.length - 1) {
      const a = new Arrow(this.earlierMaterial, 0.012 * this.size);
      this.earlier.push(a);
      this.add(a);
    }
    this.earlier.forEach((a, i) => {
      const f = i < frames.length - 1 ? frames[i] : null;
      if (!f) {
        a.visible = false;
        return;
      }
      a.setVector(...f.origin, f.point[0] - f.origin[0], f.point[1] - f.origin[1], f.point[2] - f.origin[2]);
    });
    const o = last.origin;
    this.current.setVector(o[0], o[1], o[2], last.point[0] - o[0], last.point[1] - o[1], last.point[2] - o[2]);
    // The legs, one after another from the origin: x₀ along Q e_x, then x₁ along Q e_y, then x₂ along Q e_z.
    const at = [o[0], o[1], o[2]];
    this.legs.forEach((leg, a) => {
      const v = last.axes[a];
      const s = last.x[a];
      leg.setVector(at[0], at[1], at[2], s * v[0], s * v[1], s * v[2]);
      at[0] += s * v[0];
      at[1] += s * v[1];
      at[2] += s * v[2];
    });
    const n = planar ? 2 : 3;
    const coords = last.x
      .slice(0, n)
      .map((c) => textNumber(c, 3))
      .join(', ');
    const mid: [number, number, number] = [
      (o[0] + last.point[0]) / 2,
      (o[1] + last.point[1]) / 2,
      (o[2] + last.point[2]) / 2,
    ];
    const w = t().scene;
    const text = last.frame < 0 ? w.xInWorld(coords) : w.xInFrame(jointName(last.name), coords);
    this.labels.push({ text, at: mid, colour: palette.step });
  }

  hide(): void {
    this.visible = false;
    this.labels = [];
  }
}
