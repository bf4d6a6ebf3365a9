/**
 * The θ-space landscape: F(θ) = ½‖f(θ) − x̃‖² over a grid of two DOFs (their full
 * range, or a slice through two chosen DOFs of a longer chain; see grid.ts).
 *
 *   const land = runJob(landscapeJob(problem, { dofs: [0, 1], resolution: 200 }));
 *   land.values[j * land.nx + i]   // F at (θ_a = gridX(i), θ_b = gridY(j))
 *
 * One job unit is one grid row, so a worker reports progress per row. With
 * `isoLevels: k` the job also traces k iso-lines once the values are in (one more unit
 * each), so a page that draws them gets them from the worker ready to draw.
 */
import type { Problem } from '../solvers/problem';
import { resolveGrid, gridX, gridY, type Grid, type GridSpec } from './grid';
import { isoLevels as levelsFor, isoSegments } from './contours';
import type { Job } from './job';
import { AnalysisError, createObjective, evaluateObjective } from './objective';

export interface LandscapeSpec extends GridSpec {
  /** Iso-lines to trace at contours.isoLevels(min, max, k); default 0 (none). */
  readonly isoLevels?: number;
}

export interface IsoLine {
  readonly level: number;
  /** Segments x0, y0, x1, y1 in grid coordinates (contours.isoSegments). */
  readonly segments: Float64Array;
}

/** Most iso-lines a landscape traces: more would not be readable, and each costs a pass over the grid. */
export const MAX_ISO_LEVELS = 64;

export interface Landscape extends Grid {
  /** F at every node, row-major (j·nx + i). */
  readonly values: Float64Array;
  readonly min: number;
  readonly max: number;
  /** (θ_a, θ_b) of the smallest value on the grid. */
  readonly argmin: [number, number];
  /** The iso-lines asked for with `isoLevels`, lowest level first (fewer when F is flat). */
  readonly iso: IsoLine[];
}

export function landscapeJob(problem: Problem, spec: LandscapeSpec = {}): Job<Landscape> {
  const levelCount = spec.isoLevels ?? 0;
  if (!Number.isInteger(levelCount) || levelCount < 0 || levelCount > MAX_ISO_LEVELS) {
    throw new AnalysisError(`landscape.isoLevels: ${spec.isoLevels} must be an integer in [0, ${MAX_ISO_LEVELS}]`);
  }
  const grid = resolveGrid(problem, spec);
  const obj = createObjective(problem, grid.theta);
  const { nx, ny, dofs: [a, b] } = grid;
  const values = new Float64Array(nx * ny);
  const theta = Float64Array.from(grid.theta);
  let row = 0;
  let min = Infinity, max = -Infinity, argmin: [number, number] = [gridX(grid, 0), gridY(grid, 0)];
  // Levels are known only once every value is (they span min … max); then one unit each.
  let levels: number[] | null = null;
  const iso: IsoLine[] = [];
  const total = ny + levelCount;
  const done = () => (row < ny ? row : ny + (levels ? levelCount - (levels.length - iso.length) : 0));
  return {
    total,
    get done() { return done(); },
    advance(units: number): boolean {
      let left = Math.max(1, units);
      const end = Math.min(ny, row + left);
      left -= end - row;
      for (; row < end; row++) {
        theta[b] = gridY(grid, row);
        for (let i = 0; i < nx; i++) {
          theta[a] = gridX(grid, i);
          // F(θ) = ½ ‖f(θ) − x̃‖²
          const F = evaluateObjective(obj, theta);
          values[row * nx + i] = F;
          if (F < min) { min = F; argmin = [theta[a], theta[b]]; }
          if (F > max) max = F;
        }
      }
      if (row < ny) return false;
      if (!levels) levels = levelsFor(min, max, levelCount);
      // A flat landscape has fewer (or no) levels: the units it does not need count as done.
      for (; left > 0 && iso.length < levels.length; left--) {
        const level = levels[iso.length];
        iso.push({ level, segments: Float64Array.from(isoSegments(values, nx, ny, level)) });
      }
      return iso.length >= levels.length;
    },
    result(): Landscape {
      if (row < ny || !levels || iso.length < levels.length) throw new Error('landscapeJob: result() before the job finished');
      return { ...grid, values, min, max, argmin, iso };
    },
  };
}
