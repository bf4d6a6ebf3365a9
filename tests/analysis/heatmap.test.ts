import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { landscapeJob, logHeatmap, runJob, TABLE_LENGTH } from '../../src/analysis';

const problem = createProblem({ skeleton: planarArm([1, 0.8]), effectors: [{ joint: 'end', target: [0.9, 0.9, 0] }] });
/** A grey ramp: entry k is (k, k, k), so a pixel's red byte is its table index. */
const ramp = Uint8Array.from({ length: TABLE_LENGTH }, (_, i) => Math.floor(i / 3));

describe('logHeatmap', () => {
  it('puts the minimum at entry 0 and the maximum at entry 255, on a log scale, grid row j at image row ny − 1 − j', () => {
    const land = runJob(landscapeJob(problem, { resolution: 31 }));
    const out = logHeatmap(new Uint8ClampedArray(4 * 31 * 31), land.values, 31, 31, land.min, land.max, ramp);
    const index = (k: number) => {
      const i = k % 31,
        j = (k - i) / 31;
      return out[4 * ((30 - j) * 31 + i)];
    };
    expect(index(land.values.indexOf(land.min))).toBe(0);
    expect(index(land.values.indexOf(land.max))).toBe(255);
    // Any node: round(255 · (log F − log F_min) / (log F_max − log F_min)), F_min above the floor here.
    expect(land.min).toBeGreaterThan(land.max * 1e-6);
    for (const k of [0, 100, 480, 960]) {
      const t = (Math.log(land.values[k]) - Math.log(land.min)) / (Math.log(land.max) - Math.log(land.min));
      expect(index(k)).toBe(Math.round(255 * t));
    }
    for (let o = 3; o < out.length; o += 4) expect(out[o]).toBe(255);
  });

  it('gives a flat or zero landscape one colour instead of NaN, and clamps F below the floor', () => {
    const flat = logHeatmap(new Uint8ClampedArray(16), new Float64Array(4), 2, 2, 0, 0, ramp);
    expect(Array.from(flat)).toEqual([0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255]);
    // F = 0 at the solution sits at the floor F_max · 10⁻⁶ (entry 0), not at −∞.
    const v = logHeatmap(new Uint8ClampedArray(8), [0, 1], 2, 1, 0, 1, ramp);
    expect([v[0], v[4]]).toEqual([0, 255]);
  });

  it('rejects a table or an output of the wrong size, saying which', () => {
    expect(() => logHeatmap(new Uint8ClampedArray(16), new Float64Array(4), 2, 2, 0, 1, ramp.subarray(0, 700))).toThrow(
      /needs 768 entries \(256 × RGB\), got 700/,
    );
    expect(() => logHeatmap(new Uint8ClampedArray(12), new Float64Array(4), 2, 2, 0, 1, ramp)).toThrow(
      /2 × 2 grid needs 4 values and 16 bytes, got 4 and 12/,
    );
  });
});
