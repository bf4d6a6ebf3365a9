/**
 * A thick arrow made of meshes (a cylinder shaft and a cone head). WebGL lines are
 * one pixel wide whatever the line width says, which vanishes on a projector, so
 * every vector the page draws is an Arrow.
 */
import { ConeGeometry, CylinderGeometry, Group, Mesh, MeshStandardMaterial, Quaternion, Vector3 } from 'three';

// Unit-height geometries shared by every arrow, translated so that their base is at y = 0.
const shaftGeometry = new CylinderGeometry(1, 1, 1, 10).translate(0, 0.5, 0);
const headGeometry = new ConeGeometry(1, 1, 14).translate(0, 0.5, 0);
const _dir = new Vector3();
const _up = new Vector3(0, 1, 0);
const _q = new Quaternion();

export function arrowMaterial(color: string, opacity = 1): MeshStandardMaterial {
  return new MeshStandardMaterial({
    color,
    roughness: 0.55,
    metalness: 0,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
  });
}

export class Arrow extends Group {
  private readonly shaft: Mesh;
  private readonly head: Mesh;

  /** `radius` is the shaft's radius in world units; the head is 2.6× wider. */
  constructor(
    readonly material: MeshStandardMaterial,
    public radius: number,
  ) {
    super();
    this.shaft = new Mesh(shaftGeometry, material);
    this.head = new Mesh(headGeometry, material);
    this.add(this.shaft, this.head);
  }

  /**
   * Points the arrow from (ox, oy, oz) along (dx, dy, dz), its length the vector's.
   * A zero vector hides the arrow (there is no direction to draw).
   */
  setVector(ox: number, oy: number, oz: number, dx: number, dy: number, dz: number): this {
    const len = Math.hypot(dx, dy, dz);
    if (!(len > 1e-9)) {
      this.visible = false;
      return this;
    }
    this.visible = true;
    this.position.set(ox, oy, oz);
    _dir.set(dx / len, dy / len, dz / len);
    _q.setFromUnitVectors(_up, _dir);
    this.quaternion.copy(_q);
    // The head takes at most 40% of a short arrow so that it still reads as an arrow.
    const r = this.radius;
    const headLen = Math.min(6 * r, 0.4 * len);
    const headRadius = Math.min(2.6 * r, headLen * 0.6);
    this.shaft.scale.set(r, Math.max(len - headLen, 1e-6), r);
    this.head.position.set(0, len - headLen, 0);
    this.head.scale.set(headRadius, headLen, headRadius);
    return this;
  }
}
