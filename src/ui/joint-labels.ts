/**
 * Joint names over a 3D view, as HTML (crisp at any zoom, readable on a projector, no
 * three.js here): one label beside each joint, placed from world positions through a
 * projection the scene provides. A chain of more than a dozen joints would be covered
 * by its names, so there only the base and the effector are named.
 *
 *   const labels = new JointLabels(stage, skeleton, effector, scene);   // a ChainScene
 *   labels.place(fk.p);   // after a pose change, and on every animation-frame tick (cheap when nothing moved)
 *
 * It places them only when the camera, the canvas size or the pose changed (view-watch.ts).
 */
import type { Skeleton } from '../kinematics/skeleton';
import { ViewWatch, type ScreenSize, type WatchedCamera } from './view-watch';
import { jointName } from '../explain/words';

/** What the labels need of the scene (a ChainScene fits). */
export interface LabelScene {
  readonly viewport: { readonly camera: WatchedCamera; readonly canvas: Element };
  /** A world point in CSS pixels from the canvas's top-left corner, for a canvas of `size`. */
  toScreenIn(size: ScreenSize, x: number, y: number, z: number): { x: number; y: number };
}

/** More joints than this and only the base and the effector keep a name. */
const CROWDED = 12;

export class JointLabels {
  readonly element = document.createElement('div');
  private readonly labels: { el: HTMLElement; joint: number; at: string }[] = [];
  private readonly view = new ViewWatch();
  /** The labelled joints' positions at the last place, 3 per label (NaN before the first). */
  private readonly placedAt: Float64Array;

  constructor(
    host: HTMLElement,
    skeleton: Skeleton,
    effector: number,
    private readonly scene: LabelScene,
  ) {
    this.element.className = 'joint-labels';
    this.element.setAttribute('aria-hidden', 'true');
    const crowded = skeleton.jointCount > CROWDED;
    for (const j of skeleton.joints) {
      if (crowded && j.parent >= 0 && j.index !== effector) continue;
      const el = document.createElement('div');
      el.className = j.index === effector ? 'joint-label effector' : 'joint-label';
      el.textContent = jointName(j.name);
      this.element.appendChild(el);
      this.labels.push({ el, joint: j.index, at: '' });
    }
    this.placedAt = new Float64Array(3 * this.labels.length).fill(NaN);
    host.appendChild(this.element);
  }

  set visible(v: boolean) {
    this.element.hidden = !v;
  }
  get visible(): boolean {
    return !this.element.hidden;
  }

  /**
   * Moves each label beside its joint at world positions p (3 per joint). Returns at
   * once unless the camera, the canvas size or a labelled joint moved since the last
   * place; reads the canvas size once (each read may force a layout) and writes only
   * the transforms that changed. While hidden nothing is placed, and what was last
   * placed is still what the labels show, so showing them again needs no forced place.
   */
  place(p: ArrayLike<number>): void {
    if (this.element.hidden) return;
    const { camera, canvas } = this.scene.viewport;
    const r = canvas.getBoundingClientRect();
    // Both checks run: each remembers what it saw.
    const viewMoved = this.view.changed(camera, r.width, r.height);
    const poseMoved = this.poseChanged(p);
    if (!viewMoved && !poseMoved) return;
    for (const l of this.labels) {
      const s = this.scene.toScreenIn(r, p[3 * l.joint], p[3 * l.joint + 1], p[3 * l.joint + 2]);
      const at = `translate(${Math.round(s.x + 10)}px, ${Math.round(s.y - 24)}px)`;
      if (at !== l.at) {
        l.el.style.transform = at;
        l.at = at;
      }
    }
  }

  /** Whether a labelled joint's position differs from the last place's; remembers the new ones. */
  private poseChanged(p: ArrayLike<number>): boolean {
    const q = this.placedAt;
    let moved = false;
    for (let i = 0; i < this.labels.length; i++) {
      const j = this.labels[i].joint;
      for (let k = 0; k < 3; k++) {
        const v = p[3 * j + k];
        if (q[3 * i + k] !== v) {
          q[3 * i + k] = v;
          moved = true;
        }
      }
    }
    return moved;
  }

  /** The names shown, in joint order (for tests). */
  get names(): string[] {
    return this.element.hidden ? [] : this.labels.map((l) => l.el.textContent ?? '');
  }

  dispose(): void {
    this.element.remove();
  }
}
