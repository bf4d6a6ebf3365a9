/**
 * The exercise page's figure: for one case, the reference chain (solid, the scene's bone and
 * joint colours) and the student's chain over it as a pale ghost, each a line of bones with a
 * ball at every joint. Both are drawn from joint positions, root to tip, as an exercise's
 * `chainOf` gives them; where the ghost leaves the reference is where the answer goes wrong.
 */
import {
  BufferGeometry,
  CylinderGeometry,
  Group,
  Mesh,
  MeshStandardMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
  type Material,
} from 'three';
import { hexNumber, palette } from '../explain/palette';
import { boneFrame } from './bone';
import { Viewport } from './viewport';
import { t } from '../i18n';

const _centre = new Vector3();
const _q = new Quaternion();

/** One chain: a cylinder per bone and a sphere per joint, sized to the chain's reach. */
function chainGroup(points: readonly (readonly number[])[], radius: number, bone: Material, joint: Material): Group {
  const g = new Group();
  const flat = points.flatMap((p) => [p[0] ?? 0, p[1] ?? 0, p[2] ?? 0]);
  const cylinder = new CylinderGeometry(radius, radius, 1, 12);
  const ball = new SphereGeometry(radius * 1.9, 16, 12);
  for (let i = 0; i < points.length; i++) {
    const s = new Mesh(ball, joint);
    s.position.set(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    g.add(s);
    if (i === 0) continue;
    const len = boneFrame(flat, i - 1, i, _centre, _q);
    if (len === 0) continue;
    const c = new Mesh(cylinder, bone);
    c.position.copy(_centre);
    c.quaternion.copy(_q);
    c.scale.set(1, len, 1);
    g.add(c);
  }
  return g;
}

/** Finite points only: a submission's value may hold anything. */
function cleanPoints(points: readonly (readonly number[])[] | null): number[][] {
  if (!points) return [];
  return points
    .filter((p) => Array.isArray(p) && p.length >= 3 && p.slice(0, 3).every(Number.isFinite))
    .map((p) => [p[0], p[1], p[2]]);
}

export class GhostChainView {
  readonly viewport: Viewport;
  private readonly content = new Group();
  private readonly materials = {
    bone: new MeshStandardMaterial({ color: hexNumber(palette.bone), roughness: 0.6 }),
    joint: new MeshStandardMaterial({ color: hexNumber(palette.joint), roughness: 0.5 }),
    ghost: new MeshStandardMaterial({
      color: hexNumber(palette.step),
      transparent: true,
      opacity: 0.45,
      depthWrite: false,
      roughness: 0.6,
    }),
  };

  constructor(host: HTMLElement) {
    this.viewport = new Viewport(host);
    this.viewport.canvas.setAttribute('aria-label', t().scene.ghost);
    this.viewport.scene.add(this.content);
  }

  /** Draws the reference and the ghost (either may be empty) and frames both. */
  show(reference: readonly (readonly number[])[] | null, ghost: readonly (readonly number[])[] | null): void {
    this.clear();
    const ref = cleanPoints(reference),
      mine = cleanPoints(ghost);
    const all = [...ref, ...mine];
    const lo = new Vector3(Infinity, Infinity, Infinity),
      hi = new Vector3(-Infinity, -Infinity, -Infinity);
    for (const p of all) {
      lo.min(_centre.set(p[0], p[1], p[2]));
      hi.max(_centre);
    }
    const size = all.length ? Math.max(hi.distanceTo(lo), 1e-3) : 1;
    const radius = Math.min(size * 0.02, 0.05);
    const m = this.materials;
    if (ref.length) this.content.add(chainGroup(ref, radius, m.bone, m.joint));
    if (mine.length) {
      const g = chainGroup(mine, radius * 1.3, m.ghost, m.ghost);
      g.renderOrder = 1;
      this.content.add(g);
    }
    const centre = all.length ? lo.clone().add(hi).multiplyScalar(0.5) : new Vector3();
    this.viewport.frame(centre, size / 2 + radius * 4, new Vector3(0.35, 0.3, 1));
  }

  clear(): void {
    const geometries = new Set<BufferGeometry>();
    this.content.traverse((o) => {
      if (o instanceof Mesh) geometries.add(o.geometry as BufferGeometry);
    });
    for (const g of geometries) g.dispose();
    this.content.clear();
    this.viewport.requestRender();
  }

  dispose(): void {
    this.clear();
    for (const m of Object.values(this.materials)) m.dispose();
    this.viewport.dispose();
  }
}
