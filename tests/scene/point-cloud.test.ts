import { afterEach, describe, expect, it, vi } from 'vitest';
import { Color, InstancedMesh, Matrix4, Vector3 } from 'three';
import { PointCloud } from '../../src/scene/point-cloud';
import { seededRandom } from '../test-utils';

const mesh = (c: PointCloud) => c.children[0] as InstancedMesh;

function dots(n: number, seed = 1): { points: Float64Array; rgb: Uint32Array } {
  const rand = seededRandom(seed);
  const points = new Float64Array(3 * n);
  for (let i = 0; i < points.length; i++) points[i] = 4 * rand() - 2;
  const rgb = new Uint32Array(n);
  for (let i = 0; i < n; i++) rgb[i] = Math.floor(rand() * 0xffffff);
  return { points, rgb };
}

/** Counts calls of an InstancedMesh method (a plain counter: a spy's recorded calls would be large to print). */
function countCalls(name: 'setColorAt' | 'computeBoundingSphere'): { n: number } {
  const calls = { n: 0 };
  const original = InstancedMesh.prototype[name] as (...a: unknown[]) => unknown;
  vi.spyOn(InstancedMesh.prototype, name).mockImplementation(function (this: InstancedMesh, ...a: unknown[]) {
    calls.n++;
    return original.apply(this, a);
  } as never);
  return calls;
}

describe('PointCloud.set', () => {
  afterEach(() => {
    vi.restoreAllMocks();
  });

  it('does write dot i at points[3i…3i+2], scaled to the radius, in colours[i]', () => {
    // (The instance matrices are float32: 6 digits.)
    const cloud = new PointCloud(0.1);
    const { points, rgb } = dots(5);
    expect(cloud.set(points, rgb, 5)).toBe(true);
    const m = new Matrix4(),
      p = new Vector3(),
      c = new Color();
    for (let i = 0; i < 5; i++) {
      mesh(cloud).getMatrixAt(i, m);
      p.setFromMatrixPosition(m);
      expect(p.x).toBeCloseTo(points[3 * i], 6);
      expect(p.y).toBeCloseTo(points[3 * i + 1], 6);
      expect(p.z).toBeCloseTo(points[3 * i + 2], 6);
      expect(m.elements[0]).toBeCloseTo(0.1, 6);
      mesh(cloud).getColorAt(i, c);
      // The same sRGB → linear conversion as Color.set('#rrggbb').
      const want = new Color().set(`#${rgb[i].toString(16).padStart(6, '0')}`);
      expect(c.r).toBeCloseTo(want.r, 6);
      expect(c.g).toBeCloseTo(want.g, 6);
      expect(c.b).toBeCloseTo(want.b, 6);
    }
    expect(mesh(cloud).count).toBe(5);
  });

  it('does write only the new dots when the same arrays grow, and all of them for new arrays', () => {
    const cloud = new PointCloud(0.05);
    const a = dots(5000, 2);
    // Each dot written gets its colour once (the mesh's constructor sets identity matrices, no colours).
    const write = countCalls('setColorAt');
    // A batch's cursor played through: 1, 2, …, 5000 dots of the same arrays.
    for (let k = 1; k <= 5000; k++) cloud.set(a.points, a.rgb, k);
    expect(write.n).toBe(5000);
    expect(cloud.shownCount).toBe(5000);
    // Back and forth again writes nothing: the hidden dots are still there.
    write.n = 0;
    cloud.set(a.points, a.rgb, 10);
    expect(mesh(cloud).count).toBe(10);
    cloud.set(a.points, a.rgb, 4000);
    expect(write.n).toBe(0);
    expect(cloud.writtenCount).toBe(5000);
    // Other arrays (another batch): rewritten from the first dot.
    const b = dots(5000, 3);
    cloud.set(b.points, b.rgb, 300);
    expect(write.n).toBe(300);
    expect(cloud.writtenCount).toBe(300);
    const m = new Matrix4(),
      p = new Vector3();
    mesh(cloud).getMatrixAt(299, m);
    p.setFromMatrixPosition(m);
    expect(p.x).toBeCloseTo(b.points[3 * 299], 6);
  });

  it('does report no change for 0 dots asked while none are shown, or the same count of the same arrays', () => {
    const cloud = new PointCloud(0.05);
    const none = new Float64Array(0);
    expect(cloud.set(none, none, 0)).toBe(false);
    expect(cloud.set([], [], 0)).toBe(false);
    const a = dots(20);
    expect(cloud.set(a.points, a.rgb, 20)).toBe(true);
    expect(cloud.set(a.points, a.rgb, 20)).toBe(false);
    expect(cloud.set(none, none, 0)).toBe(true);
    expect(mesh(cloud).count).toBe(0);
    expect(cloud.set([], [], 0)).toBe(false);
  });

  it('does grow its mesh past its first size and keep the dots written before', () => {
    const cloud = new PointCloud(0.05);
    const a = dots(200, 4);
    cloud.set(a.points, a.rgb, 10);
    const first = mesh(cloud);
    cloud.set(a.points, a.rgb, 200);
    expect(mesh(cloud)).not.toBe(first);
    expect(cloud.children).toHaveLength(1);
    const m = new Matrix4(),
      p = new Vector3(),
      c = new Color();
    for (const i of [0, 9, 10, 199]) {
      mesh(cloud).getMatrixAt(i, m);
      p.setFromMatrixPosition(m);
      expect(p.y).toBeCloseTo(a.points[3 * i + 1], 6);
      mesh(cloud).getColorAt(i, c);
      expect(c.getHex()).toBe(new Color().setHex(a.rgb[i]).getHex());
    }
  });

  it('does reallocate its mesh a logarithmic number of times while a cursor adds one dot at a time', () => {
    const cloud = new PointCloud(0.05);
    const a = dots(5000, 6);
    const meshes = new Set<InstancedMesh>();
    for (let k = 1; k <= 5000; k++) {
      cloud.set(a.points, a.rgb, k);
      meshes.add(mesh(cloud));
    }
    // 64, 128, …, 8192.
    expect(meshes.size).toBe(8);
  });

  it('does keep a bounding sphere holding every shown dot, without scanning them all each time', () => {
    const cloud = new PointCloud(0.05);
    const a = dots(1000, 5);
    const scan = countCalls('computeBoundingSphere');
    const p = new Vector3();
    for (const k of [1, 50, 400, 1000, 30]) {
      cloud.set(a.points, a.rgb, k);
      const s = mesh(cloud).boundingSphere!;
      for (let i = 0; i < k; i++) {
        p.set(a.points[3 * i], a.points[3 * i + 1], a.points[3 * i + 2]);
        expect(s.distanceToPoint(p) + 0.05).toBeLessThanOrEqual(1e-9);
      }
    }
    expect(scan.n).toBe(0);
  });
});
