/**
 * Many small dots in the scene, each with its own colour: a batch's targets, coloured
 * by how the methods did on them. One instanced mesh, so 10,000 dots are one draw call;
 * it grows when given more dots than it holds and is reused otherwise.
 */
import { Color, Group, InstancedMesh, Matrix4, MeshBasicMaterial, SphereGeometry } from 'three';

const dot = new SphereGeometry(1, 10, 8);
const _m = new Matrix4();
const _c = new Color();

export class PointCloud extends Group {
  private mesh: InstancedMesh | null = null;
  private readonly material = new MeshBasicMaterial({ color: 0xffffff });

  constructor(private readonly radius: number) {
    super();
  }

  /** Shows dots at points[3i…3i+2] for i < count, dot i in colours[i] ('#rrggbb'); count 0 hides them. */
  set(points: ArrayLike<number>, colours: readonly string[], count: number): void {
    if (count > 0 && (!this.mesh || this.mesh.instanceMatrix.count < count)) {
      if (this.mesh) { this.remove(this.mesh); this.mesh.dispose(); }
      this.mesh = new InstancedMesh(dot, this.material, Math.max(count, 64));
      this.add(this.mesh);
    }
    if (!this.mesh) return;
    this.mesh.count = count;
    const r = this.radius;
    for (let i = 0; i < count; i++) {
      _m.makeScale(r, r, r).setPosition(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
      this.mesh.setMatrixAt(i, _m);
      this.mesh.setColorAt(i, _c.set(colours[i]));
    }
    this.mesh.instanceMatrix.needsUpdate = true;
    if (this.mesh.instanceColor) this.mesh.instanceColor.needsUpdate = true;
    this.mesh.computeBoundingSphere();
  }
}
