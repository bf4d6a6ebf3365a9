/**
 * The θ-space landscape: F(θ) = ½‖f(θ) − x̃‖² over a grid of two DOFs (their full
 * range, or a slice through two chosen DOFs of a longer chain; see grid.ts).
 *
 *   const land = runJob(landscapeJob(problem, { dofs: [0, 1], resolution: 200 }));
 *   land.values[j * land.nx + i]   // F at (θ_a = gridX(i), θ_b = gridY(j))
 *
 * One job unit is one grid row, so a worker reports progress per row.
 */
import type { Problem } from '../solvers/problem';
import { resolveGrid, gridX, gridY, type Grid, type GridSpec } from './grid';
import type { Job } from './job';
import { createObjective, evaluateObjective } from './objective';

export interface Landscape extends Grid {
  /** F at every node, row-major (j·nx + i). */
  readonly values: Float64Array;
  readonly min: number;
  readonly max: number;
  /** (θ_a, θ_b) of the smallest value on the grid. */
  readonly argmin: [number, number];
}

export function landscapeJob(problem: Problem, spec: GridSpec = {}): Job<Landscape> {
  const grid = resolveGrid(problem, spec);
  const obj = createObjective(problem, grid.theta);
  const { nx, ny, dofs: [a, b] } = grid;
  const values = new Float64Array(nx * ny);
  const theta = Float64Array.from(grid.theta);
  let row = 0;
  let min = Infinity, max = -Infinity, argmin: [number, number] = [gridX(grid, 0), gridY(grid, 0)];
  return {
    total: ny,
    get done() { return row; },
    advance(units: number): boolean {
      const end = Math.min(ny, row + Math.max(1, units));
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
      return row >= ny;
    },
    result(): Landscape {
      if (row < ny) throw new Error('landscapeJob: result() before the job finished');
      return { ...grid, values, min, max, argmin };
    },
  };
}
