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
 * The contestants run from an esbuild bundle of ik-peers.ts (native.ts says why): as
 * the page and the CLI run our code, and as Node runs three.js and closed-chain-ik.
 */
import { bench, describe } from 'vitest';
import type { Runner, RunResult, Vec3 } from './ik-peers';
import { loadNative } from './native';

const { ccikRunner, makeTargets, mean, newResult, oursRunner, plainLmRunner, share, threeRunner } = await loadNative<typeof import('./ik-peers')>('./ik-peers.ts');

const SIZES = [5, 10, 20] as const;
// bench/plain-lm.ts: the textbook LM loop for this one problem, as a yardstick for ours.
const COUNT = 200;

interface Row {
  readonly n: number;
  readonly runner: Runner;
  readonly result: RunResult;
  /** Best time of one pass over the targets, ms. */
  best: number;
}

const rows: Row[] = [];
const targetsFor = new Map<number, Vec3[]>();

for (const n of SIZES) {
  targetsFor.set(n, makeTargets(n, COUNT));
  // 'kinelab LM (local rotations)': the same LM with ball joints stepped on SO(3) (lm.ts, option rotations).
  const local: Runner = { ...oursRunner('lm', n, { form: 'trust-region', rotations: 'local' }), name: 'kinelab LM (local rotations)' };
  for (const runner of [oursRunner('lm', n), local, plainLmRunner(n), oursRunner('ccd', n), threeRunner(n), ccikRunner(n)]) {
    rows.push({ n, runner, result: newResult(COUNT), best: Infinity });
  }
}

// The accuracy pass (untimed): final distances and iterations per target.
for (const row of rows) {
  const targets = targetsFor.get(row.n)!;
  const r = row.runner as Runner & { sweepCounts?: (t: readonly Vec3[], into: RunResult) => void };
  if (r.sweepCounts) r.sweepCounts(targets, row.result);
  else r.run(targets, row.result);
}

// The timing pass, done here rather than read back from vitest's table: rounds
// interleave the contestants (so a busy machine slows them alike) and the best pass
// of each counts (ten rounds: on a shared machine the best pass is the one least
// slowed by other work). vitest's own table below times the same passes again.
const ROUNDS = 10;
for (const row of rows) row.runner.run(targetsFor.get(row.n)!); // JIT warm-up
for (let round = 0; round < ROUNDS; round++) {
  for (const row of rows) {
    if (row.runner.name === 'closed-chain-ik' && round >= 2) continue; // 20 ms a solve: two passes are plenty
    const t0 = performance.now();
    row.runner.run(targetsFor.get(row.n)!);
    row.best = Math.min(row.best, performance.now() - t0);
  }
}

for (const n of SIZES) {
  describe(`IK, ${n} bones, ${COUNT} targets per pass`, () => {
    for (const row of rows.filter((x) => x.n === n)) {
      const targets = targetsFor.get(n)!;
      bench(row.runner.name, () => { row.runner.run(targets); }, { time: 200, iterations: 3, warmupIterations: 1 });
    }
  });
}

const pct = (x: number) => `${(100 * x).toFixed(1)} %`;
const pad = (s: string, w: number) => s.padEnd(w);
const padL = (s: string, w: number) => s.padStart(w);

{
  const lines: string[] = [];
  lines.push('', 'IK on ball chains (same chains and targets for all; µs per solve = best pass / targets)', '');
  lines.push(`${pad('bones', 6)}${pad('solver', 30)}${padL('µs/solve', 10)}${padL('iter', 7)}${padL('µs/iter', 9)}${padL('≤1e-3', 9)}${padL('≤1e-6', 9)}`);
  const perIter = new Map<string, number>();
  for (const row of rows) {
    const us = (row.best * 1000) / COUNT;
    const it = mean(row.result.iterations);
    const usIt = Number.isNaN(it) ? Number.NaN : us / it;
    perIter.set(`${row.n} ${row.runner.name}`, usIt);
    lines.push(`${pad(String(row.n), 6)}${pad(row.runner.name, 30)}${padL(us.toFixed(2), 10)}${padL(Number.isNaN(it) ? '—' : it.toFixed(1), 7)}${padL(Number.isNaN(usIt) ? '—' : usIt.toFixed(3), 9)}${padL(pct(share(row.result.errors, 1e-3)), 9)}${padL(pct(share(row.result.errors, 1e-6)), 9)}`);
  }
  lines.push('', 'Ratios (higher is better for kinelab)');
  for (const n of SIZES) {
    const get = (name: string) => rows.find((r) => r.n === n && r.runner.name === name)!;
    const lm = get('kinelab LM'), three = get('three CCDIKSolver'), ccik = get('closed-chain-ik'), plain = get('plain LM (reference)');
    const lmVsThree = three.best / lm.best;
    const ccdIter = perIter.get(`${n} three CCDIKSolver`)! / perIter.get(`${n} kinelab CCD`)!;
    lines.push(`  ${n} bones: LM ${lmVsThree.toFixed(1)}× faster per solve than CCDIKSolver (LM ${pct(share(lm.result.errors, 1e-6))} within 1e-6)` +
      `; CCD per iteration ${ccdIter.toFixed(2)}× CCDIKSolver's speed; LM ${(ccik.best / lm.best).toFixed(0)}× faster than closed-chain-ik` +
      `; the plain reference LM is ${(three.best / plain.best).toFixed(1)}× CCDIKSolver, ${(plain.best / lm.best).toFixed(2)}× kinelab LM's time`);
    const local = get('kinelab LM (local rotations)');
    lines.push(`  ${n} bones: LM (local rotations) ${(three.best / local.best).toFixed(1)}× faster per solve than CCDIKSolver (${pct(share(local.result.errors, 1e-6))} within 1e-6)` +
      `, ${(lm.best / local.best).toFixed(2)}× as fast as LM with Euler steps`);
  }
  const lm10 = rows.find((r) => r.n === 10 && r.runner.name === 'kinelab LM')!;
  const three10 = rows.find((r) => r.n === 10 && r.runner.name === 'three CCDIKSolver')!;
  const ok = three10.best / lm10.best >= 10 && share(lm10.result.errors, 1e-6) === 1;
  lines.push('', `Target "LM ≥ 10× CCDIKSolver on 10 bones, 100 % within 1e-6": ${ok ? 'met' : 'NOT met'}`);
  const local10 = rows.find((r) => r.n === 10 && r.runner.name === 'kinelab LM (local rotations)')!;
  const okLocal = three10.best / local10.best >= 10 && share(local10.result.errors, 1e-6) === 1;
  lines.push(`The same target with rotations 'local': ${okLocal ? 'met' : 'NOT met'}`);
  const ccdOk = SIZES.every((n) => perIter.get(`${n} three CCDIKSolver`)! >= perIter.get(`${n} kinelab CCD`)!);
  lines.push(`Target "CCD per iteration no slower than CCDIKSolver" (5, 10, 20 bones): ${ccdOk ? 'met' : 'NOT met'}`, '');
  console.log(lines.join('\n'));
}
