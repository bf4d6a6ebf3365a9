import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { getSolver } from '../../src/solvers/registry';
import { record } from '../../src/solvers/run';
import { thetaPath, type ThetaPath } from '../../src/analysis';
import { overlayMarkup, REJECTED } from '../../src/ui/theta-space/overlay-svg';
import { Plane } from '../../src/ui/theta-space/plane';

const problem = createProblem({ skeleton: planarArm([1, 0.8]), effectors: [{ joint: 'end', target: [0.9, 0.9, 0] }] });

/** The numbers of an SVG path's M/L commands, as [command, x, y] triples. */
function commands(d: string): [string, number, number][] {
  return [...d.matchAll(/([ML])(-?[\d.]+) (-?[\d.]+)/g)].map((m) => [m[1], Number(m[2]), Number(m[3])]);
}

describe('overlayMarkup', () => {
  const plane = new Plane(
    { x: 0, y: 0, w: 400, h: 300 },
    [
      [-Math.PI, Math.PI],
      [-Math.PI, Math.PI],
    ],
    [2 * Math.PI, 2 * Math.PI],
  );
  const lm = getSolver('lm');
  const trace = record(lm.solver, problem, [2.5, -2.8], { scaling: 'marquardt' });
  const path: ThetaPath = thetaPath(trace, [0, 1], problem.dofs);

  it("draws the events up to the cursor and puts the cursor dot at the iterate's pixel", () => {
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
    const drawn = path.trials.filter(
      (t) =>
        Number.isFinite(t.radii[0] * plane.scale()[0]) &&
        t.radii[0] * plane.scale()[0] < 4 * 400 &&
        t.radii[1] * plane.scale()[1] < 4 * 300,
    );
    expect(drawn.length).toBeGreaterThan(0);
    expect(m.svg.match(/<ellipse /g)).toHaveLength(drawn.length);
    const rejected = path.trials.filter((t) => !t.accepted).length;
    expect(rejected).toBeGreaterThan(0);
    expect(m.svg.split(`stroke="${REJECTED}" stroke-width="2.5"`).length - 1).toBe(rejected);
    expect(m.svg).not.toMatch(/NaN|Infinity/);
  });

  it('breaks the path where it crosses a wrap seam instead of drawing a line across the plot', () => {
    const wrapped: ThetaPath = {
      points: [
        { a: 3.0, b: 0, event: 0, iteration: 0 },
        { a: -3.0, b: 0, event: 1, iteration: 1 },
      ],
      trials: [],
    };
    const m = overlayMarkup(wrapped, plane, 1, '#000', () => true);
    const d = m.svg.match(/<path d="([^"]+)"/)![1];
    expect(commands(d).map((c) => c[0])).toEqual(['M', 'M']);
  });

  it('draws nothing without a path', () => {
    expect(overlayMarkup(null, plane, 3, '#000', () => true)).toEqual({ svg: '', points: 0, cursor: null });
  });
});
