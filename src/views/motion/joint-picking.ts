/**
 * Joints under the pointer: the hovered joint's name beside the pointer, a click
 * that selects a joint (in the scene and the hierarchy) and makes it the effector,
 * and the marks that show the effector, the pins, the base and the selection.
 */
import type { Skeleton } from '../../kinematics/skeleton';
import type { MotionScene } from '../../scene/motion/motion-scene';
import { el } from '../../ui/el';
import type { IkPanel } from './ik-panel';

/** How far (px) the pointer may move between press and release for a click rather than an orbit. */
const CLICK_SLOP = 4;

export class JointPicking {
  readonly hoverLabel = el('div', 'joint-label');
  private selected = -1;
  private skeleton: Skeleton | null = null;

  constructor(
    private readonly scene: MotionScene,
    private readonly ik: IkPanel,
    private readonly onSelect: (j: number) => void,
  ) {
    this.hoverLabel.hidden = true;
    this.wirePointer();
  }

  setSkeleton(s: Skeleton): void {
    this.skeleton = s;
    this.selected = -1;
  }

  /** Selects a joint (hierarchy and scene); a click in the scene also makes it the effector. */
  select(j: number, asEffector = false): void {
    if (this.selected >= 0 && this.scene.markOf(this.selected) === 'selected') this.scene.mark(this.selected, 'none');
    this.selected = j;
    this.onSelect(j);
    // setEffector marks the joints itself (through the panel's host).
    if (asEffector && this.skeleton && this.skeleton.parents[j] >= 0) this.ik.setEffector(j);
    else this.refreshMarks();
    this.scene.viewport.requestRender();
  }

  refreshMarks(): void {
    const s = this.skeleton;
    if (!s) return;
    const ik = this.ik;
    const base = ik.effector >= 0 ? ik.resolvedBase() : -1;
    for (let j = 0; j < s.jointCount; j++) {
      const m =
        j === ik.effector
          ? 'effector'
          : ik.pins.has(j)
            ? 'pinned'
            : j === base
              ? 'base'
              : j === this.selected
                ? 'selected'
                : 'none';
      this.scene.mark(j, m);
    }
  }

  private wirePointer(): void {
    const scene = this.scene,
      label = this.hoverLabel;
    const canvas = scene.viewport.canvas;
    let downAt: { x: number; y: number } | null = null;
    const move = (e: PointerEvent) => {
      if (scene.dragging) {
        label.hidden = true;
        return;
      }
      const j = scene.pick(e.clientX, e.clientY);
      if (j < 0 || !this.skeleton) {
        label.hidden = true;
        canvas.style.cursor = '';
        return;
      }
      const r = canvas.getBoundingClientRect();
      label.hidden = false;
      label.textContent = this.skeleton.joints[j].name;
      label.style.left = `${e.clientX - r.left + 12}px`;
      label.style.top = `${e.clientY - r.top - 8}px`;
      canvas.style.cursor = 'pointer';
    };
    const down = (e: PointerEvent) => {
      downAt = { x: e.clientX, y: e.clientY };
    };
    const up = (e: PointerEvent) => {
      // A click, not the end of an orbit drag or a handle drag.
      const moved = downAt ? Math.hypot(e.clientX - downAt.x, e.clientY - downAt.y) : Infinity;
      downAt = null;
      if (moved > CLICK_SLOP || scene.dragging) return;
      const j = scene.pick(e.clientX, e.clientY);
      if (j >= 0) this.select(j, true);
    };
    canvas.addEventListener('pointermove', move);
    canvas.addEventListener('pointerdown', down);
    canvas.addEventListener('pointerup', up);
    canvas.addEventListener('pointerleave', () => {
      label.hidden = true;
    });
  }
}
