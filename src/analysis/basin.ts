/**
 * The convergence-basin map: for every start pose on a grid over two DOFs (grid.ts),
 * run one solver to the same target and keep how many iterations it needed, how it
 * ended and the final error. Where a method depends on its start (CCD, GN) the map
 * breaks into regions; where it is robust (LM) it is one colour.
 *
 *   const map = runJob(basinJob(problem, lm, { resolution: 100 }, { maxIterations: 100 }));
 *   map.iterations[j * map.nx + i], STATUS_CODES[map.status[j * map.nx + i]]
 *
 * One job unit is one start pose. With the solver's `reset` (src/solvers/registry.ts)
 * one workspace serves every start; without it each start calls init again. The
 * iterations run on solve()'s fast path either way.
 */
import type { Problem } from '../solvers/problem';
import { solve } from '../solvers/run';
import type { CommonOptions, Solver, SolverState } from '../solvers/solver';
import type { SolverKind } from '../trace/trace';
import { gridX, gridY, resolveGrid, type Grid, type GridSpec } from './grid';
import { checkJobWork, unitJob, type Job } from './job';
import { emptyStatusCounts, statusCode, STATUS_CODES, type StatusCounts } from './status';

export interface BasinMap extends Grid {
  readonly solver: SolverKind;
  /** Iterations used from each start (row-major j·nx + i). */
  readonly iterations: Int32Array;
  /** Index into STATUS_CODES of how each solve ended. */
  readonly status: Uint8Array;
  /** Final error ‖f(θ) − x̃‖ of each solve. */
  readonly error: Float64Array;
  readonly counts: StatusCounts;
  /** Share of starts that converged, in [0, 1]. */
  readonly successRate: number;
  /** Most iterations any converged start needed (the colour scale's top). */
  readonly maxIterations: number;
}

/** Starts a used state again from θ₀ without allocating (the registry's `reset`). */
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type ResetFn = (state: any, theta0: ArrayLike<number>) => SolverState;

export function basinJob<O extends CommonOptions>(
  problem: Problem,
  solver: Solver<O, SolverState>,
  spec: GridSpec = {},
  options?: O,
  reset?: ResetFn,
): Job<BasinMap> {
  const grid = resolveGrid(problem, { resolution: 100, ...spec });
  const {
    nx,
    ny,
    dofs: [a, b],
  } = grid;
  const total = nx * ny;
  checkJobWork(total, solver.defaults(options).maxIterations ?? 100, `basin (${nx} × ${ny} starts)`);
  const iterations = new Int32Array(total);
  const status = new Uint8Array(total);
  const error = new Float64Array(total);
  const counts = emptyStatusCounts();
  const theta0 = Float64Array.from(grid.theta);
  let maxIterations = 0;
  let state: SolverState | null = null;
  const unit = (k: number) => {
    const i = k % nx,
      j = (k - i) / nx;
    theta0[a] = gridX(grid, i);
    theta0[b] = gridY(grid, j);
    if (reset) state = state ? reset(state, theta0) : solver.init(problem, theta0, options);
    const r = solve(solver, problem, theta0, options, state ?? undefined);
    iterations[k] = r.iterations;
    status[k] = statusCode(r.status);
    // A solver must never report NaN; if one does, the map shows it as a failure at +∞.
    error[k] = Number.isNaN(r.error) ? Infinity : r.error;
    counts[r.status] = (counts[r.status] ?? 0) + 1;
    if (r.status === 'converged' && r.iterations > maxIterations) maxIterations = r.iterations;
  };
  return unitJob('basinJob', total, unit, () => ({
    ...grid,
    solver: solver.kind,
    iterations,
    status,
    error,
    counts,
    successRate: counts.converged / total,
    maxIterations,
  }));
}

export { STATUS_CODES };
