/**
 * Joint names over a 3D view, as HTML (crisp at any zoom, readable on a projector, no
 * three.js here): one label beside each joint, placed from world positions through a
 * projection the scene provides. A chain of more than a dozen joints would be covered
 * by its names, so there only the base and the effector are named.
 *
 *   const labels = new JointLabels(stage, skeleton, effector, (x, y, z) => scene.toScreen(x, y, z));
 *   labels.place(fk.p);   // after a pose change and on every drawn frame (the camera may have moved)
 */
import type { Skeleton } from '../kinematics/skeleton';

export type ToScreen = (x: number, y: number, z: number) => { x: number; y: number };

/** More joints than this and only the base and the effector keep a name. */
const CROWDED = 12;

export class JointLabels {
  readonly element = document.createElement('div');
  private readonly labels: { el: HTMLElement; joint: number; at: string }[] = [];

  constructor(host: HTMLElement, skeleton: Skeleton, effector: number, private readonly toScreen: ToScreen) {
    this.element.className = 'joint-labels';
    this.element.setAttribute('aria-hidden', 'true');
    const crowded = skeleton.jointCount > CROWDED;
    for (const j of skeleton.joints) {
      if (crowded && j.parent >= 0 && j.index !== effector) continue;
      const el = document.createElement('div');
      el.className = j.index === effector ? 'joint-label effector' : 'joint-label';
      el.textContent = j.name;
      this.element.appendChild(el);
      this.labels.push({ el, joint: j.index, at: '' });
    }
    host.appendChild(this.element);
  }

  set visible(v: boolean) { this.element.hidden = !v; }
  get visible(): boolean { return !this.element.hidden; }

  /** Moves each label beside its joint at world positions p (3 per joint); writes only what moved. */
  place(p: ArrayLike<number>): void {
    if (this.element.hidden) return;
    for (const l of this.labels) {
      const s = this.toScreen(p[3 * l.joint], p[3 * l.joint + 1], p[3 * l.joint + 2]);
      const at = `translate(${Math.round(s.x + 10)}px, ${Math.round(s.y - 24)}px)`;
      if (at !== l.at) { l.el.style.transform = at; l.at = at; }
    }
  }

  /** The names shown, in joint order (for tests). */
  get names(): string[] { return this.element.hidden ? [] : this.labels.map((l) => l.el.textContent ?? ''); }

  dispose(): void { this.element.remove(); }
}
