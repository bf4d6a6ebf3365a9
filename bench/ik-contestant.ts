/**
 * One IK contestant alone in a worker thread (its own V8 isolate: its own JIT feedback,
 * compiled code and heap), driven by ik.bench.ts. The bench creates one per contestant
 * and chain size and interleaves their passes in time, so that a busy machine slows them
 * alike, while no contestant's code is compiled for, or its heap filled by, another's.
 * (In one shared isolate our general solvers ran 6–20 % slower: the other LM options,
 * chain sizes and CCD widen the type feedback of the functions they share, the way JMH
 * forks a JVM per benchmark to keep profiles apart. three.js's CCDIKSolver runs the same
 * in both.)
 *
 * workerData: { contestant, n, count }. Messages: 'accuracy' → { errors, iterations };
 * 'sample' → the wall-clock ms of the best pass over the targets among passes run back to
 * back for at least SAMPLE_MS (one pass when a pass takes longer); 'pass' → the ms of one pass.
 */
import { parentPort, workerData } from 'node:worker_threads';
import {
  ccikRunner,
  makeTargets,
  newResult,
  oursRunner,
  threeRunner,
  type Runner,
  type RunResult,
  type Vec3,
} from './ik-peers';
import { plainLmRunner } from './plain-lm';

const SAMPLE_MS = 25;

export type Contestant =
  | 'kinelab LM'
  | 'kinelab LM (trust region, SO(3))'
  | 'plain LM (reference)'
  | 'kinelab CCD'
  | 'three CCDIKSolver'
  | 'closed-chain-ik';

/** The runner for a contestant name on n bones. */
function contestantRunner(contestant: Contestant, n: number): Runner {
  switch (contestant) {
    case 'kinelab LM':
      return oursRunner('lm', n);
    // What `kinelab solve` runs by default (--lm-form trust-region, --lm-rotations auto).
    case 'kinelab LM (trust region, SO(3))':
      return { ...oursRunner('lm', n, { form: 'trust-region', rotations: 'auto' }), name: contestant };
    case 'plain LM (reference)':
      return plainLmRunner(n);
    case 'kinelab CCD':
      return oursRunner('ccd', n);
    case 'three CCDIKSolver':
      return threeRunner(n);
    case 'closed-chain-ik':
      return ccikRunner(n);
  }
}

if (parentPort) {
  const { contestant, n, count } = workerData as { contestant: Contestant; n: number; count: number };
  const runner = contestantRunner(contestant, n) as Runner & {
    sweepCounts?: (t: readonly Vec3[], into: RunResult) => void;
  };
  const targets = makeTargets(n, count);
  const port = parentPort;
  port.on('message', (cmd: 'accuracy' | 'sample' | 'pass') => {
    if (cmd === 'accuracy') {
      const result = newResult(count);
      if (runner.sweepCounts) runner.sweepCounts(targets, result);
      else runner.run(targets, result);
      port.postMessage(result);
      return;
    }
    // Passes back to back for at least SAMPLE_MS, the best of them: the first pass after
    // another contestant ran finds the caches and branch predictors full of its work.
    let best = Infinity;
    const start = performance.now();
    do {
      const t0 = performance.now();
      runner.run(targets);
      best = Math.min(best, performance.now() - t0);
    } while (cmd === 'sample' && performance.now() - start < SAMPLE_MS);
    port.postMessage(best);
  });
}
