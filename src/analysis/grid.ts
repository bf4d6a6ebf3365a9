/**
 * A grid over two DOFs of a pose: the plane the landscape and the basin map are drawn
 * on. Node (i, j) is θ_a = lo_a + i (hi_a − lo_a)/(nx − 1), θ_b = lo_b + j (hi_b − lo_b)/(ny − 1);
 * every other DOF keeps its value in the base pose, so a longer chain gives a slice.
 * Arrays over the grid are row-major: index j·nx + i, i along θ_a (x), j along θ_b (y).
 */
import type { Problem } from '../solvers/problem';
import { AnalysisError } from './objective';

export type Range = readonly [number, number];

export interface GridSpec {
  /** The two DOFs, as indices into θ (skeleton DOF indices); default: the problem's first two moving DOFs. */
  readonly dofs?: readonly [number, number];
  /** [min, max] per DOF; default: the DOF's limits when finite, else [−π, π] (rotation) or [−1, 1] (translation). */
  readonly ranges?: readonly [Range, Range];
  /** Nodes per axis: one number for both, or [nx, ny]; default 200. */
  readonly resolution?: number | readonly [number, number];
  /** The pose the slice passes through (every other DOF); default θ = 0. */
  readonly theta?: ArrayLike<number>;
}

export interface Grid {
  readonly dofs: [number, number];
  readonly names: [string, string];
  readonly ranges: [[number, number], [number, number]];
  readonly nx: number;
  readonly ny: number;
  /** The base pose (a copy), full length of θ. */
  readonly theta: Float64Array;
}

export const MAX_RESOLUTION = 2000;

function defaultRange(problem: Problem, k: number): [number, number] {
  const d = problem.skeleton.dofs[k];
  const wide: [number, number] = d.kind === 'rotation' ? [-Math.PI, Math.PI] : [-1, 1];
  const lo = Number.isFinite(d.min) ? d.min : wide[0];
  const hi = Number.isFinite(d.max) ? d.max : wide[1];
  // A DOF locked at one value still gets a drawable interval around it.
  return hi > lo ? [lo, hi] : [lo - 1e-3, lo + 1e-3];
}

/** Validates a grid spec against the problem and fills in the defaults. */
export function resolveGrid(problem: Problem, spec: GridSpec = {}): Grid {
  const { skeleton } = problem;
  let dofs: [number, number];
  if (spec.dofs) {
    dofs = [spec.dofs[0], spec.dofs[1]];
  } else {
    if (problem.n < 2)
      throw new AnalysisError(`grid: the problem has ${problem.n} moving DOF(s); a θ-space view needs two`);
    dofs = [problem.dofs[0], problem.dofs[1]];
  }
  for (const k of dofs) {
    if (!Number.isInteger(k) || k < 0 || k >= skeleton.dofCount)
      throw new AnalysisError(`grid.dofs: no DOF with index ${k} (the skeleton has ${skeleton.dofCount})`);
  }
  if (dofs[0] === dofs[1]) throw new AnalysisError(`grid.dofs: the two DOFs must differ (both are ${dofs[0]})`);
  const ranges: [[number, number], [number, number]] = [defaultRange(problem, dofs[0]), defaultRange(problem, dofs[1])];
  if (spec.ranges) {
    for (let a = 0; a < 2; a++) {
      const [lo, hi] = spec.ranges[a];
      if (!Number.isFinite(lo) || !Number.isFinite(hi) || !(hi > lo))
        throw new AnalysisError(`grid.ranges[${a}]: [${lo}, ${hi}] is not an interval of finite numbers`);
      ranges[a] = [lo, hi];
    }
  }
  const res = spec.resolution ?? 200;
  const [nx, ny] = typeof res === 'number' ? [res, res] : [res[0], res[1]];
  for (const [what, v] of [
    ['nx', nx],
    ['ny', ny],
  ] as const) {
    if (!Number.isInteger(v) || v < 2 || v > MAX_RESOLUTION)
      throw new AnalysisError(`grid.resolution: ${what} = ${v} must be an integer in [2, ${MAX_RESOLUTION}]`);
  }
  const theta = new Float64Array(skeleton.dofCount);
  if (spec.theta) {
    if (spec.theta.length !== skeleton.dofCount)
      throw new AnalysisError(
        `grid.theta: expected ${skeleton.dofCount} values (one per DOF), got ${spec.theta.length}`,
      );
    for (let k = 0; k < theta.length; k++) {
      const v = spec.theta[k];
      if (!Number.isFinite(v)) throw new AnalysisError(`grid.theta[${k}]: ${v} is not a finite number`);
      theta[k] = v;
    }
  }
  return { dofs, names: [skeleton.dofs[dofs[0]].name, skeleton.dofs[dofs[1]].name], ranges, nx, ny, theta };
}

/** θ_a of column i. */
export function gridX(grid: Grid, i: number): number {
  const [lo, hi] = grid.ranges[0];
  return lo + (i * (hi - lo)) / (grid.nx - 1);
}

/** θ_b of row j. */
export function gridY(grid: Grid, j: number): number {
  const [lo, hi] = grid.ranges[1];
  return lo + (j * (hi - lo)) / (grid.ny - 1);
}
