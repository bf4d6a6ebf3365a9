/**
 * IK beside three.js's CCDIKSolver and closed-chain-ik, in the same run, on the same
 * chains (5, 10, 20 unit bones, 3-DOF ball joints) and the same 200 targets inside 0.7
 * of the reach, every solve from the straight rest pose (see ik-peers.ts).
 *
 * Figures: µs per solve (the best pass over all targets), mean iterations, and the
 * share of targets within 1e-3 and 1e-6. CCDIKSolver runs ik.iteration = 100 and does
 * not say how many sweeps it made; they are counted in a separate pass with its own
 * stopping rule (a sweep that turns no link), so that µs per iteration compares the
 * two CCDs. closed-chain-ik runs 100 iterations with a 1e-6 convergence threshold and
 * its other defaults (float32, finite-difference Jacobian, step clamp 0.1); it does
 * not report iterations.
 *
 * Targets (issue #3): LM ≥ 10× faster than CCDIKSolver on 10 bones with 100 % within
 * 1e-6; CCD per iteration no slower than CCDIKSolver.
 *
 * Each contestant runs alone in a worker thread, from an esbuild bundle of
 * ik-contestant.ts (native.ts says why the bundle; ik-contestant.ts why the thread), as
 * the page and the CLI run our code and as Node runs three.js and closed-chain-ik; the
 * passes of all of them are interleaved in time.
 */
import { Worker } from 'node:worker_threads';
import { bench, describe } from 'vitest';
import type { Contestant } from './ik-contestant';
import { mean, share, type RunResult } from './ik-peers';
import { bundleNative } from './native';

const contestantBundle = await bundleNative('./ik-contestant.ts');

const SIZES = [5, 10, 20] as const;
const COUNT = 200;
// 'kinelab LM': the lecture's defaults (damped form, Nielsen's λ update, Euler steps);
// 'kinelab LM (trust region, SO(3))': what `kinelab solve` runs; bench/plain-lm.ts: the
// textbook LM loop for this one problem, as a yardstick for ours.
const CONTESTANTS: Contestant[] = [
  'kinelab LM',
  'kinelab LM (trust region, SO(3))',
  'plain LM (reference)',
  'kinelab CCD',
  'three CCDIKSolver',
  'closed-chain-ik',
];
const FAST_LM: Contestant = 'kinelab LM (trust region, SO(3))';

interface Row {
  readonly n: number;
  readonly name: Contestant;
  readonly worker: Worker;
  result: RunResult;
  /** Best time of one pass over the targets, ms. */
  best: number;
  /** Why the worker is gone (an error thrown in it, or an exit), once it is. */
  failure?: Error;
}

/** Sends a command to a contestant's worker and waits for its one answer; rejects if the worker fails or is gone. */
function ask<T>(row: Row, cmd: 'accuracy' | 'sample' | 'pass'): Promise<T> {
  const { worker } = row;
  return new Promise((resolve, reject) => {
    if (row.failure) {
      reject(row.failure);
      return;
    }
    const done = () => {
      worker.off('message', onMessage);
      worker.off('error', onGone);
      worker.off('exit', onGone);
    };
    const onMessage = (value: T) => {
      done();
      resolve(value);
    };
    const onGone = () => {
      done();
      reject(row.failure ?? new Error(`${row.name} (${row.n} bones): the worker is gone`));
    };
    worker.on('message', onMessage);
    worker.on('error', onGone);
    worker.on('exit', onGone);
    worker.postMessage(cmd);
  });
}

const rows: Row[] = [];
for (const n of SIZES) {
  for (const name of CONTESTANTS) {
    const worker = new Worker(contestantBundle, { workerData: { contestant: name, n, count: COUNT } });
    worker.unref();
    const row: Row = {
      n,
      name,
      worker,
      result: { errors: new Float64Array(0), iterations: new Float64Array(0) },
      best: Infinity,
    };
    // Kept from the start, so that a worker failing while another is asked is not lost.
    worker.on('error', (err) => {
      row.failure ??= new Error(`${name} (${n} bones): ${err.message}`, { cause: err });
    });
    worker.on('exit', (code) => {
      row.failure ??= new Error(`${name} (${n} bones): the worker exited with code ${code}`);
    });
    rows.push(row);
  }
}

// The accuracy pass (untimed): final distances and iterations per target.
for (const row of rows) row.result = await ask<RunResult>(row, 'accuracy');

// The timing pass, done here rather than read back from vitest's table: rounds
// interleave the contestants (so a busy machine slows them alike) and the best sample
// of each counts (on a shared machine the best is the one least slowed by other work).
// vitest's own table below times single passes again, each a message round trip.
const ROUNDS = 20;
for (const row of rows) await ask(row, 'pass'); // JIT warm-up
for (let round = 0; round < ROUNDS; round++) {
  for (const row of rows) {
    if (row.name === 'closed-chain-ik' && round >= 2) continue; // 0.5–7 ms a solve: two samples are plenty
    row.best = Math.min(row.best, await ask<number>(row, 'sample'));
  }
}

for (const n of SIZES) {
  describe(`IK, ${n} bones, ${COUNT} targets per pass`, () => {
    for (const row of rows.filter((x) => x.n === n)) {
      bench(
        row.name,
        async () => {
          await ask(row, 'pass');
        },
        { time: 200, iterations: 3, warmupIterations: 1 },
      );
    }
  });
}

const pct = (x: number) => `${(100 * x).toFixed(1)} %`;
const pad = (s: string, w: number) => s.padEnd(w);
const padL = (s: string, w: number) => s.padStart(w);

{
  const lines: string[] = [];
  lines.push('', 'IK on ball chains (same chains and targets for all; µs per solve = best pass / targets)', '');
  lines.push(
    `${pad('bones', 6)}${pad('solver', 34)}${padL('µs/solve', 10)}${padL('iter', 7)}${padL('µs/iter', 9)}${padL('≤1e-3', 9)}${padL('≤1e-6', 9)}`,
  );
  const perIter = new Map<string, number>();
  for (const row of rows) {
    const us = (row.best * 1000) / COUNT;
    const it = mean(row.result.iterations);
    const usIt = Number.isNaN(it) ? Number.NaN : us / it;
    perIter.set(`${row.n} ${row.name}`, usIt);
    lines.push(
      `${pad(String(row.n), 6)}${pad(row.name, 34)}${padL(us.toFixed(2), 10)}${padL(Number.isNaN(it) ? '—' : it.toFixed(1), 7)}${padL(Number.isNaN(usIt) ? '—' : usIt.toFixed(3), 9)}${padL(pct(share(row.result.errors, 1e-3)), 9)}${padL(pct(share(row.result.errors, 1e-6)), 9)}`,
    );
  }
  lines.push('', 'Ratios (higher is better for kinelab)');
  const rowOf = (n: number, name: Contestant) => rows.find((r) => r.n === n && r.name === name)!;
  for (const n of SIZES) {
    const get = (name: Contestant) => rowOf(n, name);
    const lm = get('kinelab LM'),
      three = get('three CCDIKSolver'),
      ccik = get('closed-chain-ik'),
      plain = get('plain LM (reference)');
    const lmVsThree = three.best / lm.best;
    const ccdIter = perIter.get(`${n} three CCDIKSolver`)! / perIter.get(`${n} kinelab CCD`)!;
    lines.push(
      `  ${n} bones: LM ${lmVsThree.toFixed(1)}× faster per solve than CCDIKSolver (LM ${pct(share(lm.result.errors, 1e-6))} within 1e-6)` +
        `; CCD per iteration ${ccdIter.toFixed(2)}× CCDIKSolver's speed; LM ${(ccik.best / lm.best).toFixed(0)}× faster than closed-chain-ik` +
        `; the plain reference LM is ${(three.best / plain.best).toFixed(1)}× CCDIKSolver, ${(plain.best / lm.best).toFixed(2)}× kinelab LM's time`,
    );
    const fast = get(FAST_LM);
    lines.push(
      `  ${n} bones: LM (trust region, SO(3)) ${(three.best / fast.best).toFixed(1)}× faster per solve than CCDIKSolver (${pct(share(fast.result.errors, 1e-6))} within 1e-6)` +
        `, ${(lm.best / fast.best).toFixed(2)}× as fast as the lecture's damped LM with Euler steps`,
    );
  }
  const three10 = rowOf(10, 'three CCDIKSolver');
  const met = (name: Contestant) => {
    const row = rowOf(10, name);
    return three10.best / row.best >= 10 && share(row.result.errors, 1e-6) === 1 ? 'met' : 'NOT met';
  };
  lines.push(
    '',
    `Target "LM ≥ 10× CCDIKSolver on 10 bones, 100 % within 1e-6", kinelab solve's LM (trust region, SO(3)): ${met(FAST_LM)}`,
  );
  lines.push(
    `The same target for the lecture's damped LM with Euler steps (the library default): ${met('kinelab LM')}`,
  );
  const ccdOk = SIZES.every((n) => perIter.get(`${n} three CCDIKSolver`)! >= perIter.get(`${n} kinelab CCD`)!);
  lines.push(
    `Target "CCD per iteration no slower than CCDIKSolver" (5, 10, 20 bones): ${ccdOk ? 'met' : 'NOT met'}`,
    '',
  );
  console.log(lines.join('\n'));
}
