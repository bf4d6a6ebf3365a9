/**
 * `kinelab solve --targets` as a whole process (Node start-up, BVH parse, 50,000
 * solves with LM, 50,000 JSON lines) beside a plain Node script that runs three.js's
 * CCDIKSolver on the same 50,000 targets and prints the same kind of lines
 * (bench/ccdik-targets.mjs). The chain: 10 unit bones with 3-DOF ball joints, written
 * as a BVH file; targets inside 0.7 of the reach. Target (issue #3): kinelab ≥ 10×
 * faster. kinelab runs twice: with its default (auto threads: one per core when there
 * are enough targets) and with --threads 1; and once more with no IK (--max-iter 0) as a
 * yardstick for what start-up, the files and the lines cost without any solving. Each
 * writes to a file; the wall-clock time of each process counts.
 */
import { spawnSync } from 'node:child_process';
import { closeSync, mkdtempSync, openSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { availableParallelism, loadavg, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { bench, describe } from 'vitest';
import { makeClip, writeBvh, type BvhJointSpec } from '../src/bvh';
import { makeTargets } from './ik-peers';

const BONES = 10;
const COUNT = 50_000;
const root = fileURLToPath(new URL('..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-bench-'));
// vitest's bench mode runs no afterAll after the benches, so clean up when the worker exits.
process.on('exit', () => rmSync(dir, { recursive: true, force: true }));

// The chain as BVH: bone0 … bone9, each three rotation channels, then an End Site (bone9_end).
const specs: BvhJointSpec[] = [];
for (let i = 0; i < BONES; i++)
  specs.push({
    name: `bone${i}`,
    parent: i - 1,
    offset: [i === 0 ? 0 : 1, 0, 0],
    channels: ['Xrotation', 'Yrotation', 'Zrotation'],
  });
specs.push({ parent: BONES - 1, offset: [1, 0, 0], endSite: true });
const bvh = join(dir, 'chain.bvh');
writeFileSync(bvh, writeBvh(makeClip(specs, new Float64Array(3 * BONES), 1, 1 / 30)));
const csv = join(dir, 'targets.csv');
writeFileSync(
  csv,
  makeTargets(BONES, COUNT, 7)
    .map((t) => t.join(','))
    .join('\n') + '\n',
);

interface Run {
  readonly name: string;
  readonly file: string;
  readonly args: string[];
  best: number;
  lines: number;
  within: number;
}
const kinelab = [join(root, 'bin/kinelab.mjs'), 'solve', bvh, '--effector', `bone${BONES - 1}_end`, '--targets', csv];
const runs: Run[] = [
  { name: 'kinelab solve --targets (LM)', file: 'auto', args: kinelab, best: Infinity, lines: 0, within: 0 },
  { name: '  … --threads 1', file: 'one', args: [...kinelab, '--threads', '1'], best: Infinity, lines: 0, within: 0 },
  {
    name: 'node + three CCDIKSolver',
    file: 'three',
    args: [join(root, 'bench/ccdik-targets.mjs'), String(BONES), csv],
    best: Infinity,
    lines: 0,
    within: 0,
  },
  // A yardstick, not a contestant: the same process with no IK at all (each line is the
  // start pose, its numbers mostly 0), i.e. start-up, the files, the setup per target and
  // 50,000 lines of the same keys. What is left of the 10× budget after it is what the
  // solves and their digits may take.
  {
    name: '  … no IK (--max-iter 0)',
    file: 'zero',
    args: [...kinelab, '--threads', '1', '--max-iter', '0'],
    best: Infinity,
    lines: 0,
    within: 0,
  },
];
const outFile = (r: Run): string => join(dir, `${r.file}.jsonl`);

/** One timed run; stdout goes straight to a file (no pipe for this process to drain on the same cores). */
function runOnce(r: Run, count: boolean): void {
  const fd = openSync(outFile(r), 'w');
  const t0 = performance.now();
  const p = spawnSync(process.execPath, r.args, { cwd: root, stdio: ['ignore', fd, 'inherit'] });
  const ms = performance.now() - t0;
  closeSync(fd);
  if (p.status !== 0) throw new Error(`${r.name} failed with exit code ${p.status}`);
  r.best = Math.min(r.best, ms);
  if (!count) return;
  const lines = readFileSync(outFile(r), 'utf8').trim().split('\n');
  r.lines = lines.length;
  r.within = lines.filter((l) => JSON.parse(l).error <= 1e-6).length;
}

// Warm the CLI bundle (bin/kinelab.mjs rebuilds it when a source is newer), then time
// each process five times, interleaved, and keep the best (the machines are shared:
// the best run is the one least slowed by other work).
spawnSync(process.execPath, [join(root, 'bin/kinelab.mjs'), '--version'], { cwd: root });
const ROUNDS = 5;
for (let round = 0; round < ROUNDS; round++) for (const r of runs) runOnce(r, round === ROUNDS - 1);

{
  const [auto, one, three, zero] = runs;
  // The threads change the time, never the text.
  const same = readFileSync(outFile(auto)).equals(readFileSync(outFile(one)));
  const lines = [
    '',
    `${COUNT} targets, ${BONES}-bone ball chain, whole processes (best of ${ROUNDS}), ${availableParallelism()} cores, load average ${loadavg()
      .map((x) => x.toFixed(2))
      .join(' ')}`,
    '',
  ];
  for (const r of runs) {
    lines.push(
      `  ${r.name.padEnd(30)} ${(r.best / 1000).toFixed(2).padStart(7)} s   ${((r.best * 1000) / COUNT).toFixed(2).padStart(7)} µs/target   ${r.lines} lines, ${((100 * r.within) / r.lines).toFixed(1)} % within 1e-6`,
    );
  }
  const ratio = three.best / auto.best;
  lines.push(
    '',
    `  kinelab (auto threads) is ${ratio.toFixed(1)}× faster; target ≥ 10×: ${ratio >= 10 ? 'met' : 'NOT met'}`,
    `  kinelab --threads 1 is ${(three.best / one.best).toFixed(1)}× faster; auto threads vs 1: ${(one.best / auto.best).toFixed(2)}×`,
    `  output of auto threads and --threads 1 ${same ? 'identical' : 'DIFFERS'}`,
    `  10× would need ${(three.best / 10000).toFixed(2)} s; with no IK at all kinelab takes ${(zero.best / 1000).toFixed(2)} s (${(three.best / zero.best).toFixed(1)}× the CCDIKSolver script)`,
    '',
  );
  console.log(lines.join('\n'));
}

// The outputs (about 60 MB each) are not needed after the counts above.
for (const r of runs) rmSync(outFile(r), { force: true });

describe(`${COUNT} targets as a whole process`, () => {
  for (const r of runs)
    bench(
      r.name,
      () => {
        spawnSync(process.execPath, r.args, { cwd: root, stdio: 'ignore' });
      },
      { iterations: 1, time: 0, warmupIterations: 0, warmupTime: 0 },
    );
});
