import { describe, expect, it } from 'vitest';
import '../test-utils';
import { isoLevels, isoSegments, segmentsPathData } from '../../src/analysis';

describe('isoLevels', () => {
  it('spaces levels evenly in log F strictly between the floor and the maximum', () => {
    const levels = isoLevels(0, 100, 4);
    expect(levels).toHaveLength(4);
    const ratios = levels.slice(1).map((v, k) => v / levels[k]);
    for (const r of ratios) expect(r).toBeCloseTo(ratios[0], 10);
    expect(levels[0]).toBeGreaterThan(100 * 1e-6);
    expect(levels[3]).toBeLessThan(100);
  });
  it('gives no levels for a flat or empty landscape instead of NaN', () => {
    expect(isoLevels(0, 0, 5)).toEqual([]);
    expect(isoLevels(3, 3, 5)).toEqual([]);
    expect(isoLevels(0, NaN, 5)).toEqual([]);
  });
});

describe('isoSegments', () => {
  it('traces a circle of the radial field r² at the level R², every point at radius R', () => {
    const n = 81,
      c = 40,
      R = 25;
    const values = new Float64Array(n * n);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) values[j * n + i] = (i - c) ** 2 + (j - c) ** 2;
    const seg = isoSegments(values, n, n, R * R);
    expect(seg.length).toBeGreaterThan(4 * 100);
    for (let k = 0; k < seg.length; k += 2) {
      // Linear interpolation of r² along an edge is within a fraction of a cell of the circle.
      expect(Math.abs(Math.hypot(seg[k] - c, seg[k + 1] - c) - R)).toBeLessThan(0.05);
    }
  });
  it('gives nothing when the level is outside the values', () => {
    expect(isoSegments([1, 2, 3, 4], 2, 2, 10)).toEqual([]);
    expect(isoSegments([1, 2, 3, 4], 2, 2, 0)).toEqual([]);
  });
  it('resolves a saddle cell by its centre value into two segments', () => {
    // Corners (0,0)=1, (1,0)=0, (1,1)=1, (0,1)=0: a saddle at level 0.5.
    const seg = isoSegments([1, 0, 0, 1], 2, 2, 0.5);
    expect(seg).toHaveLength(8);
    const centreAbove = isoSegments([1, 0, 0, 1], 2, 2, 0.4);
    // Centre 0.5 > 0.4: corners 0 and 2 connect, so the lines cut off corners 1 and 3.
    // Corner 3 (0,1) is cut by left (0, 0.6) – top (0.4, 1); corner 1 (1,0) by bottom (0.6, 0) – right (1, 0.4).
    expect(centreAbove).toBeCloseToArray([0, 0.6, 0.4, 1, 0.6, 0, 1, 0.4], 1e-12);
  });
});

/** The numbers of an SVG path's M/L commands, as [command, x, y] triples. */
function commands(d: string): [string, number, number][] {
  return [...d.matchAll(/([ML])(-?[\d.]+) (-?[\d.]+)/g)].map((m) => [m[1], Number(m[2]), Number(m[3])]);
}

describe('segmentsPathData', () => {
  it('writes each segment as M x y L x y, y flipped for an SVG viewBox of the grid, to two decimals', () => {
    // ny = 5: y' = 4 − y.
    expect(commands(segmentsPathData([0, 0, 1, 2, 1.234, 0.5, 3.005, 3], 5))).toEqual([
      ['M', 0, 4],
      ['L', 1, 2],
      ['M', 1.23, 3.5],
      ['L', 3.01, 1],
    ]);
    expect(segmentsPathData([], 5)).toBe('');
  });

  it('round-trips the circle of r² to within a hundredth of a cell', () => {
    const n = 41,
      c = 20;
    const values = new Float64Array(n * n);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) values[j * n + i] = (i - c) ** 2 + (j - c) ** 2;
    const seg = isoSegments(values, n, n, 144);
    const back = commands(segmentsPathData(seg, n));
    expect(back).toHaveLength(seg.length / 2);
    back.forEach(([cmd, x, y], k) => {
      expect(cmd).toBe(k % 2 === 0 ? 'M' : 'L');
      expect(Math.abs(x - seg[2 * k])).toBeLessThanOrEqual(0.005 + 1e-12);
      expect(Math.abs(n - 1 - y - seg[2 * k + 1])).toBeLessThanOrEqual(0.005 + 1e-12);
    });
  });
});
