/**
 * Races and batches as lesson traces, so that one cursor, `expect` and the live values
 * work over several solvers at once (src/analysis/race.ts and batch.ts do the work).
 *
 * A race: every contestant from the same θ₀ on the same target, aligned on one axis
 * (iterations, Jacobian or function evaluations). Event x (0 … the longest solve) is
 * the shared position x, and holds one mapping per contestant, by name:
 *
 *   lm.error       the error after x units of LM's work (its last event with measure ≤ x)
 *   lm.theta       its pose there
 *   lm.iteration   its iteration there;  lm.functionEvaluations, lm.jacobianEvaluations so far
 *   lm.done        whether LM had finished by x
 *   lm.status, lm.iterations, lm.finalError, lm.totalFunctionEvaluations, lm.totalJacobianEvaluations
 *                  how its whole solve went (the same at every x)
 *
 * and the summary ranks them (`ranking`: converged ones first, by the align measure,
 * then by final error). `theta` at an event is the first contestant's, so a page
 * that draws one figure draws the first contestant.
 *
 * A batch: many random reachable targets, each solved by every contestant. Event k
 * (1 … targets) is target k, with its `target` point and, per contestant, that
 * target's `status`, `iterations` and `error` and the running totals over targets
 * 1 … k: `converged`, `successRate` (converged / k), `meanIterations` (of the
 * converged solves) and `counts` by status (converged, stalled, diverged,
 * maxIterations, unreachable). At the last event these are the whole batch's numbers.
 */
import type { Problem } from '../solvers/problem';
import { measureOf, eventAt, raceEntry, type AlignMeasure, type Race, type RaceContestant } from '../analysis/race';
import { batchJob } from '../analysis/batch';
import { runJob } from '../analysis/job';
import { record } from '../solvers/run';
import type {
  BatchLessonTrace,
  BatchStanding,
  BatchStartRecord,
  BatchTargetRecord,
  RaceLessonTrace,
  RaceRecord,
  RaceStanding,
} from './trace';
import type { Contestant } from './schema';

/** A contestant ready to run: its name for values, and the solver with its options. */
export interface NamedContestant extends RaceContestant {
  readonly name: string;
  /** The options as the lesson wrote them, for error messages. */
  readonly spec: Contestant;
}

/** The name a contestant's values go by: its own, or its kind (two-joint as two_joint). */
export function contestantName(c: Pick<Contestant, 'kind' | 'name'>): string {
  return c.name ?? c.kind.replace(/-/g, '_');
}

export function raceTrace(
  problem: Problem,
  theta0: Float64Array,
  contestants: readonly NamedContestant[],
  align: AlignMeasure,
): RaceLessonTrace {
  const entries = contestants.map((c) => {
    try {
      return raceEntry(record(c.solver, problem, theta0, c.options));
    } catch (err) {
      throw new Error(`${c.name}: ${(err as Error).message}`, { cause: err });
    }
  });
  const race: Race = { entries };
  const measures = entries.map((e) => measureOf(e, align));
  let extent = 0;
  for (const m of measures) extent = Math.max(extent, m[m.length - 1] ?? 0);
  const events: RaceRecord[] = [];
  for (let x = 0; x <= extent; x++) {
    // The first contestant's pose and effectors, then each contestant's standing by name.
    const first = entries[0].trace.events[eventAt(entries[0], align, x)];
    const standings: Record<string, RaceStanding> = {};
    entries.forEach((entry, i) => {
      const k = eventAt(entry, align, x);
      const ev = entry.trace.events[k];
      const m = measures[i];
      standings[contestants[i].name] = {
        kind: entry.kind,
        error: ev.error,
        theta: Array.from(ev.theta),
        iteration: entry.counts.iteration[k],
        event: k,
        functionEvaluations: entry.counts.functionEvaluations[k],
        jacobianEvaluations: entry.counts.jacobianEvaluations[k],
        done: x >= m[m.length - 1],
        status: entry.summary.status,
        iterations: entry.summary.iterations,
        finalError: entry.summary.finalError,
        totalFunctionEvaluations: entry.summary.functionEvaluations,
        totalJacobianEvaluations: entry.summary.jacobianEvaluations,
      };
    });
    events.push({
      type: x === 0 ? 'start' : 'race-step',
      x,
      theta: Array.from(first.theta),
      effectors: first.effectors,
      ...standings,
    });
  }
  const names = contestants.map((c) => c.name);
  // Converged first, by the work to converge on the align axis; then the rest by final error.
  const cost = (i: number) => measures[i][measures[i].length - 1] ?? 0;
  const ranking = names
    .map((_, i) => i)
    .sort((a, b) => {
      const ca = entries[a].summary.status === 'converged',
        cb = entries[b].summary.status === 'converged';
      if (ca !== cb) return ca ? -1 : 1;
      if (ca && cost(a) !== cost(b)) return cost(a) - cost(b);
      return entries[a].summary.finalError - entries[b].summary.finalError;
    })
    .map((i) => names[i]);
  return {
    kind: 'race',
    events,
    race,
    summary: {
      align,
      extent,
      contestants: names,
      ranking,
      target: Array.from(problem.effectors[0].target),
      targets: problem.effectors.map((f) => Array.from(f.target)),
      dofNames: Array.from(problem.dofs, (k) => problem.skeleton.dofs[k].name),
      eventCount: events.length,
    },
  };
}

export function batchTrace(
  problem: Problem,
  theta0: Float64Array,
  contestants: readonly NamedContestant[],
  count: number,
  seed: number,
): BatchLessonTrace {
  const batch = runJob(batchJob(problem, contestants, { count, seed, theta0 }));
  const names = contestants.map((c) => c.name);
  const converged = new Array<number>(names.length).fill(0);
  // Running counts by status; max-iterations as maxIterations, so that a value path can name it.
  const counts = names.map(() => ({ converged: 0, stalled: 0, diverged: 0, maxIterations: 0, unreachable: 0 }));
  const iterationSum = new Array<number>(names.length).fill(0);
  const events: (BatchStartRecord | BatchTargetRecord)[] = [{ type: 'start', theta: Array.from(theta0) }];
  const m = problem.m;
  for (let t = 0; t < count; t++) {
    const standings: Record<string, BatchStanding> = {};
    batch.solvers.forEach((s, i) => {
      const ok = s.status[t] === 'converged';
      if (ok) {
        converged[i]++;
        iterationSum[i] += s.iterations[t];
      }
      const key = s.status[t] === 'max-iterations' ? 'maxIterations' : s.status[t];
      if (key in counts[i]) counts[i][key as keyof (typeof counts)[number]]++;
      standings[names[i]] = {
        kind: s.kind,
        status: s.status[t],
        iterations: s.iterations[t],
        error: s.errors[t],
        // Running totals over targets 1 … t+1: success rate = converged / solved.
        converged: converged[i],
        successRate: converged[i] / (t + 1),
        meanIterations: converged[i] ? iterationSum[i] / converged[i] : 0,
        counts: { ...counts[i] },
      };
    });
    const target = Array.from(batch.targets.subarray(t * m, t * m + 3));
    events.push({ type: 'batch-target', index: t + 1, theta: Array.from(theta0), target, ...standings });
  }
  return {
    kind: 'batch',
    events,
    batch,
    summary: {
      count,
      seed,
      contestants: names,
      dofNames: Array.from(problem.dofs, (k) => problem.skeleton.dofs[k].name),
      eventCount: events.length,
    },
  };
}
