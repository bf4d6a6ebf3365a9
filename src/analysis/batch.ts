/**
 * Batch statistics: many random reachable targets, each solved by every contestant
 * from the same start pose, summarised as success rates and iteration histograms.
 *
 * A target is reachable by construction: it is f(θ) for a pose θ drawn uniformly
 * within the moving DOFs' limits (or [−π, π] for an unlimited rotation), from a seeded
 * generator, so the same seed gives the same batch.
 *
 *   const stats = runJob(batchJob(problem, contestants, { count: 500, seed: 1 }));
 *
 * One job unit is one solve (one target by one contestant).
 */
import type { Problem } from '../solvers/problem';
import { solve } from '../solvers/run';
import type { SolverState } from '../solvers/solver';
import type { SolveStatus, SolverKind } from '../trace/trace';
import { AnalysisError, createObjective, evaluateError } from './objective';
import { checkJobWork, unitJob, type Job } from './job';
import { mulberry32 } from './random';
import type { RaceContestant } from './race';
import { emptyStatusCounts, type StatusCounts } from './status';

export interface BatchSpec {
  /** Number of targets (default 200). */
  readonly count?: number;
  /** Seed of the target generator (default 1). */
  readonly seed?: number;
  /** The start pose of every solve (default θ = 0). */
  readonly theta0?: ArrayLike<number>;
  /** Histogram bins over 0 … the largest maxIterations (default 20). */
  readonly bins?: number;
}

export interface Histogram {
  /** Bin k holds iteration counts in [edges[k], edges[k+1]). */
  readonly edges: number[];
  readonly counts: number[];
}

export interface BatchSolverStats {
  readonly kind: SolverKind;
  readonly statusCounts: StatusCounts;
  /** Share of targets that converged, in [0, 1]. */
  readonly successRate: number;
  /** Iterations per target, in target order. */
  readonly iterations: Int32Array;
  /** Final error per target. */
  readonly errors: Float64Array;
  readonly status: SolveStatus[];
  /** Histogram of the iterations of the converged solves. */
  readonly histogram: Histogram;
  /** Mean iterations of the converged solves (0 when none converged). */
  readonly meanIterations: number;
}

export interface BatchResult {
  readonly count: number;
  readonly seed: number;
  /** The targets, 3 per effector per target. */
  readonly targets: Float64Array;
  readonly solvers: BatchSolverStats[];
}

/** count reachable targets for the problem: f(θ) at uniform random poses of the moving DOFs. */
export function randomReachableTargets(
  problem: Problem,
  count: number,
  seed: number,
  theta0?: ArrayLike<number>,
): Float64Array {
  const obj = createObjective(problem, theta0);
  const rand = mulberry32(seed);
  const theta = new Float64Array(problem.skeleton.dofCount);
  if (theta0) theta.set(Array.from(theta0));
  const out = new Float64Array(count * problem.m);
  const { dofMin, dofMax, dofKind } = problem.skeleton;
  for (let t = 0; t < count; t++) {
    for (let c = 0; c < problem.n; c++) {
      const k = problem.dofs[c];
      const wide = dofKind[k] === 0 ? Math.PI : 1;
      const lo = Number.isFinite(dofMin[k]) ? dofMin[k] : -wide;
      const hi = Number.isFinite(dofMax[k]) ? dofMax[k] : wide;
      theta[k] = lo + (hi - lo) * rand();
    }
    evaluateError(obj, theta);
    out.set(obj.f, t * problem.m);
  }
  return out;
}

function histogram(values: number[], top: number, bins: number): Histogram {
  const width = Math.max(1, Math.ceil((top + 1) / bins));
  const n = Math.ceil((top + 1) / width);
  const edges = Array.from({ length: n + 1 }, (_, k) => k * width);
  const counts = new Array<number>(n).fill(0);
  for (const v of values) counts[Math.min(n - 1, Math.floor(v / width))]++;
  return { edges, counts };
}

/** Most histogram bins: a histogram wider than a plot has pixels says nothing more. */
export const MAX_BINS = 1000;

export function batchJob(
  problem: Problem,
  contestants: readonly RaceContestant[],
  spec: BatchSpec = {},
): Job<BatchResult> {
  const count = spec.count ?? 200;
  const seed = spec.seed ?? 1;
  const bins = spec.bins ?? 20;
  if (!Number.isInteger(count) || count < 1 || count > 1_000_000)
    throw new AnalysisError(`batch.count: ${count} must be an integer in [1, 1000000]`);
  if (!Number.isInteger(bins) || bins < 1 || bins > MAX_BINS) {
    throw new AnalysisError(`batch.bins: ${bins} must be an integer in [1, ${MAX_BINS}]`);
  }
  if (contestants.length === 0) throw new AnalysisError('batch: no solvers to run');
  const longest = Math.max(...contestants.map((c) => c.solver.defaults(c.options).maxIterations ?? 100));
  checkJobWork(count * contestants.length, longest, `batch (${count} targets × ${contestants.length} solvers)`);
  const theta0 = new Float64Array(problem.skeleton.dofCount);
  if (spec.theta0) {
    if (spec.theta0.length !== theta0.length)
      throw new AnalysisError(`batch.theta0: expected ${theta0.length} values, got ${spec.theta0.length}`);
    theta0.set(Array.from(spec.theta0));
  }
  const targets = randomReachableTargets(problem, count, seed, theta0);
  // A private copy of the problem whose targets this job moves; the caller's stays as it was.
  const local: Problem = {
    ...problem,
    effectors: problem.effectors.map((e) => ({ ...e, target: [e.target[0], e.target[1], e.target[2]] })),
  };
  const per = contestants.map((c) => ({
    kind: c.solver.kind,
    iterations: new Int32Array(count),
    errors: new Float64Array(count),
    status: new Array<SolveStatus>(count),
    counts: emptyStatusCounts(),
  }));
  const total = count * contestants.length;
  const states: (SolverState | null)[] = contestants.map(() => null);
  const unit = (k: number) => {
    // Target-major order: every contestant solves target t before target t+1.
    const s = k % contestants.length,
      t = (k - s) / contestants.length;
    if (s === 0) {
      local.effectors.forEach((e, i) => {
        const o = t * problem.m + 3 * i;
        e.target[0] = targets[o];
        e.target[1] = targets[o + 1];
        e.target[2] = targets[o + 2];
      });
    }
    const c = contestants[s];
    // With a reset, one workspace per contestant serves every target (the targets are read from the problem each step).
    let st = states[s];
    if (c.reset) st = states[s] = st ? c.reset(st, theta0) : c.solver.init(local, theta0, c.options);
    const r = solve(c.solver, local, theta0, c.options, st ?? undefined);
    const p = per[s];
    p.iterations[t] = r.iterations;
    p.errors[t] = Number.isNaN(r.error) ? Infinity : r.error;
    p.status[t] = r.status;
    p.counts[r.status] = (p.counts[r.status] ?? 0) + 1;
  };
  return unitJob('batchJob', total, unit, (): BatchResult => {
    const top = Math.max(1, ...contestants.map((c) => c.solver.defaults(c.options).maxIterations ?? 100));
    const solvers = per.map((p): BatchSolverStats => {
      const converged: number[] = [];
      p.status.forEach((st, t) => {
        if (st === 'converged') converged.push(p.iterations[t]);
      });
      const mean = converged.length ? converged.reduce((x, y) => x + y, 0) / converged.length : 0;
      return {
        kind: p.kind,
        statusCounts: p.counts,
        successRate: p.counts.converged / count,
        iterations: p.iterations,
        errors: p.errors,
        status: p.status,
        histogram: histogram(converged, top, bins),
        meanIterations: mean,
      };
    });
    return { count, seed, targets, solvers };
  });
}
