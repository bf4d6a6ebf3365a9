/**
 * Budgets of issue #6, measured in the same run: a 200 × 200 landscape (< 1 s) and a
 * 100 × 100 basin map for LM (< 3 s) on the lecture's 2-link arm, plus GN's and CCD's
 * maps and a 200-target batch of all four methods for comparison. These are the jobs
 * the analysis worker runs; the worker adds only its time slicing (a few %).
 */
import { bench, describe } from 'vitest';
import { planarArm } from '../src/kinematics';
import { createProblem } from '../src/solvers/problem';
import { getSolver } from '../src/solvers/registry';
import { basinJob, batchJob, landscapeJob, runJob } from '../src/analysis';

const arm2 = createProblem({ skeleton: planarArm([1, 0.8]), effectors: [{ joint: 'end', target: [0.9, 0.9, 0] }] });
const arm4 = createProblem({
  skeleton: planarArm([0.8, 0.7, 0.6, 0.5]),
  effectors: [{ joint: 'end', target: [1, 1.2, 0] }],
});

describe('landscape (budget: 200 × 200 < 1000 ms)', () => {
  bench(
    '2-link arm, 200 × 200',
    () => {
      runJob(landscapeJob(arm2, { resolution: 200 }));
    },
    { iterations: 5 },
  );
  // What the θ-space panel asks the worker for: the values and 12 iso-lines.
  bench(
    '2-link arm, 200 × 200 with 12 iso-lines (the θ-space panel)',
    () => {
      runJob(landscapeJob(arm2, { resolution: 200, isoLevels: 12 }));
    },
    { iterations: 5 },
  );
  bench(
    '4-link arm slice, 200 × 200',
    () => {
      runJob(landscapeJob(arm4, { dofs: [1, 2], resolution: 200 }));
    },
    { iterations: 5 },
  );
});

describe('basin map 100 × 100 (budget: LM < 3000 ms)', () => {
  for (const kind of ['lm', 'gn', 'ccd'] as const) {
    const e = getSolver(kind);
    bench(
      `${kind}, 2-link arm`,
      () => {
        runJob(basinJob(arm2, e.solver, { resolution: 100 }, undefined, e.reset));
      },
      { iterations: 2 },
    );
  }
});

describe('batch', () => {
  const contestants = (['ccd', 'gd', 'gn', 'lm'] as const).map((k) => {
    const e = getSolver(k);
    return { kind: k, solver: e.solver, reset: e.reset };
  });
  bench(
    '200 random reachable targets × 4 methods, 4-link arm',
    () => {
      runJob(batchJob(arm4, contestants, { count: 200 }));
    },
    { iterations: 2 },
  );
});
