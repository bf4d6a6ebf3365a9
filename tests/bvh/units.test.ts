import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fileValue, readBvh, writeBvh } from '../../src/bvh';
import { clipFromMotion, motionFromClip } from '../../src/motion/bvh-motion';

const WALK = readFileSync(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url), 'utf8');
const DEG = Math.PI / 180;

describe('fileValue', () => {
  it("gives back the file's own number where θ / scale is a hair off it", () => {
    expect((7.60626 * DEG) / DEG).toBe(7.606260000000001);
    expect(fileValue(7.60626 * DEG, DEG)).toBe(7.60626);
    expect(fileValue(0.25, 1)).toBe(0.25);
    expect(Object.is(fileValue(-0, DEG), -0)).toBe(true);
  });

  it('gives a number that the reader turns back into the same θ, for any θ a file value can give', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (x) => {
        const theta = x * DEG;
        const d = fileValue(theta, DEG);
        expect(d * DEG).toBe(theta);
      }),
      { seed: 7, numRuns: 2000 },
    );
    // A number with up to 15 significant digits (every capture file's) comes back as itself.
    fc.assert(
      fc.property(fc.integer({ min: -1e15 + 1, max: 1e15 - 1 }), fc.integer({ min: 0, max: 15 }), (m, k) => {
        const x = m / 10 ** k;
        expect(fileValue(x * DEG, DEG)).toBe(x);
      }),
      { seed: 8, numRuns: 2000 },
    );
  });
});

describe('writeBvh of an unedited clip through θ', () => {
  it('writes every number of games105_walk60.bvh as the file has it, token by token', () => {
    const clip = readBvh(WALK);
    const text = writeBvh(clipFromMotion(motionFromClip(clip, 'walk')));
    const a = WALK.trim().split(/\s+/),
      b = text.trim().split(/\s+/);
    expect(b).toHaveLength(a.length);
    const differ: string[] = [];
    let numbers = 0;
    for (let i = 0; i < a.length; i++) {
      const x = Number(a[i]);
      if (Number.isNaN(x)) {
        if (a[i] !== b[i]) differ.push(`${a[i]} → ${b[i]}`);
        continue;
      }
      numbers++;
      // Same number (the text may drop trailing zeros: 0.100000 is written 0.1), and no longer than the file's.
      if (Number(b[i]) !== x || b[i].length > a[i].length + 1) differ.push(`${a[i]} → ${b[i]}`);
    }
    expect(numbers).toBeGreaterThan(11_000);
    expect(differ).toEqual([]);
  });
});
