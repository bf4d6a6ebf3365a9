import { describe, expect, it } from 'vitest';
import { Quaternion, Vector3 } from 'three';
import { boneFrame } from '../../src/scene/bone';

describe('boneFrame', () => {
  it('centres the bone between its joints, turns y onto it and gives its length', () => {
    const p = [0, 0, 0, 1, 2, 3, 1, 1, 1];
    const c = new Vector3(),
      q = new Quaternion();
    const len = boneFrame(p, 2, 1, c, q);
    expect(len).toBeCloseTo(Math.sqrt(5), 12);
    expect([c.x, c.y, c.z].map((v) => +v.toFixed(12))).toEqual([1, 1.5, 2]);
    const y = new Vector3(0, 1, 0).applyQuaternion(q);
    expect(y.x).toBeCloseTo(0, 12);
    expect(y.y).toBeCloseTo(1 / Math.sqrt(5), 12);
    expect(y.z).toBeCloseTo(2 / Math.sqrt(5), 12);
  });

  it('leaves the rotation as it was for a bone of length zero', () => {
    const q = new Quaternion(0, 0, Math.SQRT1_2, Math.SQRT1_2);
    expect(boneFrame([1, 2, 3, 1, 2, 3], 0, 1, new Vector3(), q)).toBe(0);
    expect(q.toArray()).toEqual([0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  });
});
