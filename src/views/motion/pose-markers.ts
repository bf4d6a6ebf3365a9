/**
 * What the scene shows over the character while it is not being dragged: the handle
 * on the effector when paused, the pinned joints where they are, and the live clip
 * targets. The point arrays are reused: this runs every frame while playing.
 */
import type { FkState } from '../../kinematics/fk';
import type { MotionScene } from '../../scene/motion/motion-scene';

export class PoseMarkers {
  private readonly pinPoints: number[][] = [];
  private readonly handleAt = [0, 0, 0];

  constructor(private readonly scene: MotionScene) {}

  /** `effector` gets the handle (or −1 for none); `targets` are drawn as they are. */
  place(fk: FkState, effector: number, pins: ReadonlySet<number>, targets: readonly (readonly number[])[]): void {
    const p = fk.p;
    if (effector >= 0) {
      const h = this.handleAt;
      h[0] = p[3 * effector];
      h[1] = p[3 * effector + 1];
      h[2] = p[3 * effector + 2];
    }
    this.scene.showHandle(effector >= 0 ? this.handleAt : null);
    const points = this.pinPoints;
    let i = 0;
    for (const j of pins) {
      const q = (points[i] ??= [0, 0, 0]);
      q[0] = p[3 * j];
      q[1] = p[3 * j + 1];
      q[2] = p[3 * j + 2];
      i++;
    }
    points.length = i;
    this.scene.setMarkers(points, targets);
  }
}
