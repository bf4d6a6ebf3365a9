import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { getSolver } from '../../src/solvers/registry';
import { record } from '../../src/solvers/run';
import { landscapeJob, runJob, thetaPath, type Landscape, type ThetaPath } from '../../src/analysis';
import { isoPathData, paintLandscape } from '../../src/ui/theta-space/landscape-image';
import { overlayMarkup, REJECTED } from '../../src/ui/theta-space/overlay-svg';
import { Plane } from '../../src/ui/theta-space/plane';
import { viridis } from '../../src/ui/theta-space/colormap';

const pixels = (nx: number, ny: number) => ({ data: new Uint8ClampedArray(4 * nx * ny), width: nx, height: ny });
const problem = createProblem({ skeleton: planarArm([1, 0.8]), effectors: [{ joint: 'end', target: [0.9, 0.9, 0] }] });

/** The numbers of an SVG path's M/L commands, as [command, x, y] triples. */
function commands(d: string): [string, number, number][] {
  return [...d.matchAll(/([ML])(-?[\d.]+) (-?[\d.]+)/g)].map((m) => [m[1], Number(m[2]), Number(m[3])]);
}

describe('paintLandscape', () => {
  it('puts the minimum at the dark end and the maximum at the bright end, row j at image row ny − 1 − j', () => {
    const land = runJob(landscapeJob(problem, { resolution: 31 }));
    const img = pixels(31, 31);
    paintLandscape(img, land);
    const at = (k: number) => { const i = k % 31, j = (k - i) / 31; const o = 4 * ((30 - j) * 31 + i); return Array.from(img.data.subarray(o, o + 4)); };
    const kMin = land.values.indexOf(land.min), kMax = land.values.indexOf(land.max);
    expect(at(kMin)).toEqual([viridis[0], viridis[1], viridis[2], 255]);
    expect(at(kMax)).toEqual([viridis[765], viridis[766], viridis[767], 255]);
    // Every pixel written and opaque.
    for (let o = 3; o < img.data.length; o += 4) expect(img.data[o]).toBe(255);
  });

  it('paints a flat landscape in one colour instead of NaN', () => {
    const land = { nx: 2, ny: 2, values: new Float64Array(4), min: 0, max: 0 } as unknown as Landscape;
    const img = pixels(2, 2);
    paintLandscape(img, land);
    expect(Array.from(img.data)).toEqual([0, 1, 2, 3].flatMap(() => [viridis[0], viridis[1], viridis[2], 255]));
  });

  it('rejects an image of another size', () => {
    const land = runJob(landscapeJob(problem, { resolution: 5 }));
    expect(() => paintLandscape(pixels(4, 5), land)).toThrow(/5 × 5 landscape needs a 5 × 5 image, got 4 × 5/);
  });
});

describe('isoPathData', () => {
  it('writes each segment as M x y L x y with y flipped for the SVG, every third level as major', () => {
    const levels = [[0, 0, 1, 2], [1.234, 0.5, 2, 3], [0.5, 4, 3.005, 1, 1, 1, 2, 2]];
    const { major, minor } = isoPathData(levels, 5);
    // y' = (ny − 1) − y, to two decimals.
    expect(commands(minor)).toEqual([['M', 0, 4], ['L', 1, 2], ['M', 1.23, 3.5], ['L', 2, 1]]);
    expect(commands(major)).toEqual([['M', 0.5, 0], ['L', 3.01, 3], ['M', 1, 3], ['L', 2, 2]]);
  });

  it('round-trips a real landscape\'s iso-lines to within a hundredth of a cell', () => {
    const land = runJob(landscapeJob(problem, { resolution: 40, isoLevels: 3 }));
    const { minor, major } = isoPathData(land.iso.map((l) => l.segments), land.ny);
    const back = [...commands(minor), ...commands(major)];
    const flat = [...land.iso[0].segments, ...land.iso[1].segments, ...land.iso[2].segments];
    expect(back).toHaveLength(flat.length / 2);
    back.forEach(([, x, y], k) => {
      expect(Math.abs(x - flat[2 * k])).toBeLessThanOrEqual(0.005 + 1e-12);
      expect(Math.abs(39 - y - flat[2 * k + 1])).toBeLessThanOrEqual(0.005 + 1e-12);
    });
  });
});

describe('overlayMarkup', () => {
  const plane = new Plane({ x: 0, y: 0, w: 400, h: 300 }, [[-Math.PI, Math.PI], [-Math.PI, Math.PI]], [2 * Math.PI, 2 * Math.PI]);
  const lm = getSolver('lm');
  const trace = record(lm.solver, problem, [2.5, -2.8], { scaling: 'marquardt' });
  const path: ThetaPath = thetaPath(trace, [0, 1], problem.dofs);

  it('draws the events up to the cursor and puts the cursor dot at the iterate\'s pixel', () => {
    for (const cursor of [0, 2, path.points.length - 1]) {
      const m = overlayMarkup(path, plane, cursor, '#7b3294', (k) => !!trace.events[k].endsIteration);
      expect(m.points).toBe(cursor + 1);
      const p = path.points[cursor];
      expect(m.cursor![0]).toBeCloseTo(plane.px(p.a), 9);
      expect(m.cursor![1]).toBeCloseTo(plane.py(p.b), 9);
      // The last circle is the cursor, at those pixels to 0.1 px.
      const last = [...m.svg.matchAll(/<circle cx="([\d.-]+)" cy="([\d.-]+)" r="6.5"/g)].at(-1)!;
      expect(Math.abs(Number(last[1]) - m.cursor![0])).toBeLessThanOrEqual(0.05 + 1e-9);
      expect(Math.abs(Number(last[2]) - m.cursor![1])).toBeLessThanOrEqual(0.05 + 1e-9);
    }
    // A cursor past the end is the last event.
    expect(overlayMarkup(path, plane, 1e6, '#000', () => true).points).toBe(path.points.length);
  });

  it('draws one trust region per LM trial up to the cursor, rejected ones dashed in red with a ×', () => {
    const m = overlayMarkup(path, plane, path.points.length - 1, '#7b3294', () => true);
    const drawn = path.trials.filter((t) => Number.isFinite(t.radii[0] * plane.scale()[0]) && t.radii[0] * plane.scale()[0] < 4 * 400 && t.radii[1] * plane.scale()[1] < 4 * 300);
    expect(drawn.length).toBeGreaterThan(0);
    expect(m.svg.match(/<ellipse /g)).toHaveLength(drawn.length);
    const rejected = path.trials.filter((t) => !t.accepted).length;
    expect(rejected).toBeGreaterThan(0);
    expect(m.svg.split(`stroke="${REJECTED}" stroke-width="2.5"`).length - 1).toBe(rejected);
    expect(m.svg).not.toMatch(/NaN|Infinity/);
  });

  it('breaks the path where it crosses a wrap seam instead of drawing a line across the plot', () => {
    const wrapped: ThetaPath = { points: [{ a: 3.0, b: 0, event: 0, iteration: 0 }, { a: -3.0, b: 0, event: 1, iteration: 1 }], trials: [] };
    const m = overlayMarkup(wrapped, plane, 1, '#000', () => true);
    const d = m.svg.match(/<path d="([^"]+)"/)![1];
    expect(commands(d).map((c) => c[0])).toEqual(['M', 'M']);
  });

  it('draws nothing without a path', () => {
    expect(overlayMarkup(null, plane, 3, '#000', () => true)).toEqual({ svg: '', points: 0, cursor: null });
  });
});
