/**
 * Many small dots in the scene, each with its own colour: a batch's targets, coloured
 * by how the methods did on them. One instanced mesh, so 10,000 dots are one draw call;
 * it grows (doubling) when given more dots than it holds and is reused otherwise.
 *
 * A lesson shows a batch's first k targets as its cursor moves, with the same arrays
 * each time: the cloud remembers them and how many dots it has written, and writes
 * only the new dots when k grows (all of them when the arrays change), so playing a
 * batch of N targets through is O(N), not O(N²).
 */
import {
  Color,
  Group,
  InstancedBufferAttribute,
  InstancedMesh,
  Matrix4,
  MeshBasicMaterial,
  Sphere,
  SphereGeometry,
  Vector3,
} from 'three';

const dot = new SphereGeometry(1, 10, 8);
const _m = new Matrix4();
const _c = new Color();
const _p = new Vector3();

export class PointCloud extends Group {
  private mesh: InstancedMesh | null = null;
  private readonly material = new MeshBasicMaterial({ color: 0xffffff });
  /** The arrays the mesh's instances were written from. */
  private points: ArrayLike<number> | null = null;
  private colours: ArrayLike<number> | null = null;
  /** Instances 0 … written−1 hold points[i] and colours[i] (some may be hidden by a smaller count). */
  private written = 0;
  /** Shown now (the mesh's count). */
  private shown = 0;
  /** Around the written dots' centres; the dot radius is added when it is handed to the mesh. */
  private readonly centres = new Sphere(new Vector3(), -1);

  constructor(private readonly radius: number) {
    super();
  }

  /** How many dots are shown. */
  get shownCount(): number {
    return this.shown;
  }

  /** How many instances hold a dot of the current arrays (for tests: a grown cursor writes only the new ones). */
  get writtenCount(): number {
    return this.written;
  }

  /**
   * Shows dots at points[3i…3i+2] for i < count, dot i in colours[i] (0xrrggbb, sRGB);
   * count 0 hides them. Pass the same arrays again to show more or fewer of them: only
   * dots not written yet are written. Returns whether anything changed (whether the
   * scene needs drawing again).
   */
  set(points: ArrayLike<number>, colours: ArrayLike<number>, count: number): boolean {
    const same = points === this.points && colours === this.colours;
    if (count === this.shown && (same || count === 0)) return false;
    if (!same) {
      this.points = points;
      this.colours = colours;
      this.written = 0;
      this.centres.makeEmpty();
    }
    if (count > 0 && (!this.mesh || this.mesh.instanceMatrix.count < count)) this.grow(count);
    this.shown = count;
    if (!this.mesh) return true;
    this.mesh.count = count;
    const from = this.written;
    if (count > from) {
      const r = this.radius;
      for (let i = from; i < count; i++) {
        _p.set(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
        _m.makeScale(r, r, r).setPosition(_p);
        this.mesh.setMatrixAt(i, _m);
        this.mesh.setColorAt(i, _c.setHex(colours[i]));
        this.centres.expandByPoint(_p);
      }
      // Upload only the new instances' matrices (16 floats each) and colours (3 each); the
      // renderer merges the ranges of several calls between two frames and then clears them.
      const matrices = this.mesh.instanceMatrix;
      matrices.addUpdateRange(16 * from, 16 * (count - from));
      matrices.needsUpdate = true;
      const rgb = this.mesh.instanceColor;
      if (rgb) {
        rgb.addUpdateRange(3 * from, 3 * (count - from));
        rgb.needsUpdate = true;
      }
      this.written = count;
      // The written dots' bound (it may hold more than are shown: a loose bound only
      // costs a frustum test, never hides a dot); O(new dots), not O(count).
      const bound = (this.mesh.boundingSphere ??= new Sphere());
      bound.copy(this.centres);
      bound.radius += r;
    }
    return true;
  }

  /**
   * A mesh for at least `count` dots, at least twice the old one (a cursor stepping one
   * dot at a time reallocates log N times, not N times), holding the dots written so far.
   */
  private grow(count: number): void {
    const old = this.mesh;
    const size = Math.max(count, 64, old ? 2 * old.instanceMatrix.count : 0);
    const mesh = new InstancedMesh(dot, this.material, size);
    if (old) {
      const w = this.written;
      mesh.instanceMatrix.array.set(old.instanceMatrix.array.subarray(0, 16 * w));
      if (old.instanceColor) {
        mesh.instanceColor = new InstancedBufferAttribute(new Float32Array(3 * size), 3);
        mesh.instanceColor.array.set(old.instanceColor.array.subarray(0, 3 * w));
      }
      this.remove(old);
      old.dispose();
    }
    this.mesh = mesh;
    this.add(mesh);
  }
}
