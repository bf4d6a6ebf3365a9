/**
 * The reachable workspace of a chain, the lecture's figure 9: the region outside
 * the reach r_max = Σ lᵢ (unreachable), the inner region closer than
 * r_min = max(0, 2 max lᵢ − Σ lᵢ) (unreachable: the longest bone cannot fold back far
 * enough) and the band between them, which the effector can reach.
 *
 * A planar chain gets flat discs in its plane; a spatial chain gets spherical shells.
 */
import { CircleGeometry, DoubleSide, Group, Mesh, MeshBasicMaterial, RingGeometry, SphereGeometry } from 'three';
import { palette } from '../explain/palette';

export class WorkspaceView extends Group {
  constructor(rMin: number, rMax: number, planar: boolean) {
    super();
    this.name = 'workspace';
    const mat = (color: string, opacity: number) =>
      new MeshBasicMaterial({
        color,
        transparent: true,
        opacity,
        side: DoubleSide,
        depthWrite: false,
      });
    if (planar) {
      const outside = new Mesh(new RingGeometry(rMax, rMax * 1.6 + 0.5, 96), mat(palette.unreachable, 0.1));
      const band = new Mesh(new RingGeometry(Math.max(rMin, 1e-4), rMax, 96), mat(palette.reachable, 0.18));
      this.add(outside, band);
      if (rMin > 1e-6) this.add(new Mesh(new CircleGeometry(rMin, 64), mat(palette.unreachable, 0.22)));
      // Slightly behind the chain so the bones are never hidden by the discs.
      this.position.z = -0.002 * rMax;
    } else {
      const outer = new Mesh(new SphereGeometry(rMax, 48, 32), mat(palette.reachable, 0.08));
      this.add(outer);
      if (rMin > 1e-6) this.add(new Mesh(new SphereGeometry(rMin, 32, 24), mat(palette.unreachable, 0.2)));
    }
    this.renderOrder = -1;
  }
}
