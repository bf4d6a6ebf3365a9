import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { getSolver } from '../../src/solvers/registry';
import { basinJob, runJob, STATUS_CODES, type BasinMap } from '../../src/analysis';
import { FAIL, paintBasin } from '../../src/views/basin/paint';
import { viridis } from '../../src/ui/theta-space/colormap';

const problem = createProblem({ skeleton: planarArm([1, 0.8]), effectors: [{ joint: 'end', target: [0.9, 0.9, 0] }] });
const pixels = (nx: number, ny: number) => ({ data: new Uint8ClampedArray(4 * nx * ny), width: nx, height: ny });
const rgbAt = (img: ReturnType<typeof pixels>, x: number, y: number) =>
  Array.from(img.data.subarray(4 * (y * img.width + x), 4 * (y * img.width + x) + 4));

describe('paintBasin', () => {
  it('colours every start of a real GN map by its iterations or its failure, θ_b upwards', () => {
    const gn = getSolver('gn');
    const map = runJob(basinJob(problem, gn.solver, { resolution: 21 }, { maxIterations: 30 }, gn.reset));
    const img = pixels(map.nx, map.ny);
    paintBasin(img, map, map.maxIterations);
    const logTop = Math.log1p(map.maxIterations);
    let failures = 0;
    for (let j = 0; j < map.ny; j++)
      for (let i = 0; i < map.nx; i++) {
        const k = j * map.nx + i;
        const st = STATUS_CODES[map.status[k]];
        // Row j of the map (θ_b grows upwards) is image row ny − 1 − j (rows run downwards).
        const got = rgbAt(img, i, map.ny - 1 - j);
        if (st === 'converged') {
          const c = 3 * Math.round((255 * Math.log1p(map.iterations[k])) / logTop);
          expect(got).toEqual([viridis[c], viridis[c + 1], viridis[c + 2], 255]);
        } else {
          failures++;
          expect(got).toEqual([...FAIL[st], 255]);
        }
      }
    // The map must show GN's failures (near the stretched arm), or the test checks only one branch.
    expect(failures).toBeGreaterThan(0);
  });

  it('puts the fastest start at the dark end and the slowest at the bright end of one shared scale', () => {
    const map = {
      nx: 3,
      ny: 1,
      iterations: Int32Array.from([0, 9, 40]),
      status: Uint8Array.from([0, 0, 0]),
      maxIterations: 9,
    } as unknown as BasinMap;
    const img = pixels(3, 1);
    // A shared top of 40 (the other map's): 9 iterations sit mid-scale, 40 at the top.
    paintBasin(img, map, 40);
    expect(rgbAt(img, 0, 0)).toEqual([viridis[0], viridis[1], viridis[2], 255]);
    const mid = 3 * Math.round((255 * Math.log1p(9)) / Math.log1p(40));
    expect(rgbAt(img, 1, 0)).toEqual([viridis[mid], viridis[mid + 1], viridis[mid + 2], 255]);
    expect(rgbAt(img, 2, 0)).toEqual([viridis[765], viridis[766], viridis[767], 255]);
  });

  it('clamps a count above the scale and takes top = 0 as 1 (no NaN colour)', () => {
    const map = {
      nx: 2,
      ny: 1,
      iterations: Int32Array.from([5, 0]),
      status: Uint8Array.from([0, 0]),
      maxIterations: 0,
    } as unknown as BasinMap;
    const img = pixels(2, 1);
    paintBasin(img, map, 0);
    expect(rgbAt(img, 0, 0)).toEqual([viridis[765], viridis[766], viridis[767], 255]);
    expect(rgbAt(img, 1, 0)).toEqual([viridis[0], viridis[1], viridis[2], 255]);
  });

  it('rejects an image of another size, naming both sizes', () => {
    const map = {
      nx: 4,
      ny: 3,
      iterations: new Int32Array(12),
      status: new Uint8Array(12),
      maxIterations: 1,
    } as unknown as BasinMap;
    expect(() => paintBasin(pixels(3, 4), map, 1)).toThrow(/4 × 3 map needs a 4 × 3 image, got 3 × 4/);
  });
});
