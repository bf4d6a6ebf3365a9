import { describe, expect, it } from 'vitest';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { getSolver } from '../../src/solvers/registry';
import { basinJob } from '../../src/analysis/basin';
import { batchJob, MAX_BINS } from '../../src/analysis/batch';
import { MAX_JOB_ITERATIONS } from '../../src/analysis/job';
import { createAnalysisHost } from '../../src/analysis/worker-host';
import type { AnalysisResponse } from '../../src/analysis/worker-protocol';
import { MAX_EVALUATIONS_CEILING } from '../../src/solvers/work-bounds';
import type { SolverKind } from '../../src/trace/trace';

const problem = createProblem({ skeleton: planarArm([1, 0.7]), effectors: [{ joint: 'end', target: [0.6, 0.9, 0] }] });
const lm = getSolver('lm');

describe('checkJobWork', () => {
  it('refuses a basin map whose starts × maxIterations exceed MAX_JOB_ITERATIONS, naming the ceiling', () => {
    expect(() => basinJob(problem, lm.solver, { resolution: 400 }, { maxIterations: 9_999_999 }, lm.reset)).toThrow(
      `basin (400 × 400 starts): 160000 solves × maxIterations 9999999 = 1599999840000 iterations, more than MAX_JOB_ITERATIONS = ${MAX_JOB_ITERATIONS}`,
    );
    expect(() => basinJob(problem, lm.solver, { resolution: 400 }, { maxIterations: 6000 }, lm.reset)).not.toThrow();
  });

  it('refuses a batch whose targets × solvers × maxIterations exceed it', () => {
    const contestants = [{ kind: 'gd' as const, solver: getSolver('gd').solver, options: { maxIterations: 10_000 } }];
    expect(() => batchJob(problem, contestants, { count: 1_000_000 })).toThrow(/MAX_JOB_ITERATIONS/);
  });

  it('refuses more histogram bins than MAX_BINS', () => {
    const contestants = [{ kind: 'lm' as const, solver: lm.solver }];
    expect(() => batchJob(problem, contestants, { count: 2, bins: 1e9 })).toThrow(
      `batch.bins: 1000000000 must be an integer in [1, ${MAX_BINS}]`,
    );
  });
});

describe('createAnalysisHost', () => {
  it('answers a job whose solver options pass a ceiling with an error naming it, not a long run', async () => {
    const messages: AnalysisResponse[] = [];
    let done!: () => void;
    const finished = new Promise<void>((r) => (done = r));
    const host = createAnalysisHost(
      (m) => {
        messages.push(m);
        if (m.type !== 'progress') done();
      },
      (k: SolverKind) => getSolver(k),
    );
    const options = { maxIterations: 10, maxEvaluations: 1_000_000_000 };
    host({ type: 'basin', id: 3, problem, grid: { resolution: 4 }, solver: { kind: 'gd', options } });
    await finished;
    expect(messages.at(-1)).toEqual({
      type: 'error',
      id: 3,
      message: `gd: option maxEvaluations must be at most MAX_EVALUATIONS_CEILING = ${MAX_EVALUATIONS_CEILING}, got 1000000000`,
    });
  });
});
