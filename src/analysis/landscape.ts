/**
 * The θ-space landscape: F(θ) = ½‖f(θ) − x̃‖² over a grid of two DOFs (their full
 * range, or a slice through two chosen DOFs of a longer chain; see grid.ts).
 *
 *   const land = runJob(landscapeJob(problem, { dofs: [0, 1], resolution: 200 }));
 *   land.values[j * land.nx + i]   // F at (θ_a = gridX(i), θ_b = gridY(j))
 *
 * One job unit is one grid row, so a worker reports progress per row. What a page
 * draws can come ready from the worker too, so the page's main thread only puts it on
 * screen: `isoLevels: k` traces k iso-lines once the values are in (one more unit each,
 * with their SVG path data), and `colourTable` colours the grid (one more unit).
 */
import type { Problem } from '../solvers/problem';
import { resolveGrid, gridX, gridY, type Grid, type GridSpec } from './grid';
import { isoLevels as levelsFor, isoSegments, segmentsPathData } from './contours';
import { logHeatmap, TABLE_LENGTH } from './heatmap';
import type { Job } from './job';
import { AnalysisError, createObjective, evaluateObjective } from './objective';

export interface LandscapeSpec extends GridSpec {
  /** Iso-lines to trace at contours.isoLevels(min, max, k); default 0 (none). */
  readonly isoLevels?: number;
  /** A 256-entry RGB lookup table (768 numbers in [0, 255]) to colour the grid by log F with (heatmap.ts); default none. */
  readonly colourTable?: ArrayLike<number>;
}

export interface IsoLine {
  readonly level: number;
  /** Segments x0, y0, x1, y1 in grid coordinates (contours.isoSegments). */
  readonly segments: Float64Array;
  /** The segments as SVG path data for a viewBox of the grid, y flipped (contours.segmentsPathData). */
  readonly path: string;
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
  /** With `colourTable`: RGBA bytes, nx × ny in image order (ImageData's layout); else null. */
  readonly rgba: Uint8ClampedArray | null;
}

export function landscapeJob(problem: Problem, spec: LandscapeSpec = {}): Job<Landscape> {
  const levelCount = spec.isoLevels ?? 0;
  if (!Number.isInteger(levelCount) || levelCount < 0 || levelCount > MAX_ISO_LEVELS) {
    throw new AnalysisError(`landscape.isoLevels: ${spec.isoLevels} must be an integer in [0, ${MAX_ISO_LEVELS}]`);
  }
  const table = spec.colourTable === undefined ? null : Float64Array.from(spec.colourTable);
  if (table && (table.length !== TABLE_LENGTH || !table.every((v) => v >= 0 && v <= 255))) {
    throw new AnalysisError(
      `landscape.colourTable: needs ${TABLE_LENGTH} numbers in [0, 255] (256 colours × RGB), got ${table.length}${table.length === TABLE_LENGTH ? ' with one outside [0, 255]' : ''}`,
    );
  }
  const grid = resolveGrid(problem, spec);
  const obj = createObjective(problem, grid.theta);
  const {
    nx,
    ny,
    dofs: [a, b],
  } = grid;
  const values = new Float64Array(nx * ny);
  const theta = Float64Array.from(grid.theta);
  let row = 0;
  let min = Infinity,
    max = -Infinity,
    argmin: [number, number] = [gridX(grid, 0), gridY(grid, 0)];
  // Levels are known only once every value is (they span min … max); then one unit each.
  let levels: number[] | null = null;
  const iso: IsoLine[] = [];
  const colours = table ? 1 : 0;
  let rgba: Uint8ClampedArray | null = null;
  const total = ny + levelCount + colours;
  // Rows, then the levels (those a flat F does not have count as done), then the colours.
  const done = () => (row < ny ? row : ny + (levels ? levelCount - (levels.length - iso.length) : 0) + (rgba ? 1 : 0));
  const finished = () => row >= ny && levels !== null && iso.length >= levels.length && (!table || rgba !== null);
  return {
    total,
    get done() {
      return done();
    },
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
          if (F < min) {
            min = F;
            argmin = [theta[a], theta[b]];
          }
          if (F > max) max = F;
        }
      }
      if (row < ny) return false;
      if (!levels) levels = levelsFor(min, max, levelCount);
      // A flat landscape has fewer (or no) levels: the units it does not need count as done.
      for (; left > 0 && iso.length < levels.length; left--) {
        const level = levels[iso.length];
        const segments = Float64Array.from(isoSegments(values, nx, ny, level));
        iso.push({ level, segments, path: segmentsPathData(segments, ny) });
      }
      if (table && !rgba && left > 0 && iso.length >= levels.length)
        rgba = logHeatmap(new Uint8ClampedArray(4 * nx * ny), values, nx, ny, min, max, table);
      return finished();
    },
    result(): Landscape {
      if (!finished()) throw new Error('landscapeJob: result() before the job finished');
      return { ...grid, values, min, max, argmin, iso, rgba };
    },
  };
}
