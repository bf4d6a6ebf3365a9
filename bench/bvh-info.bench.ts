/**
 * `kinelab bvh info` and `kinelab fk` as whole processes on one generated file: a chain
 * of 50,000 joints with one Zrotation channel each (and an End Site), 10 frames. bvh
 * info does FK over every frame plus a table of every node, so it should cost about
 * what fk costs on the same file: both are linear in joints × channels.
 *
 *   npx vitest bench --run --project bench bench/bvh-info.bench.ts
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { bench, describe } from 'vitest';
import { makeClip, writeBvh, type BvhJointSpec } from '../src/bvh';

const JOINTS = 50_000;
const FRAMES = 10;
const root = fileURLToPath(new URL('..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-bench-info-'));
// vitest's bench mode runs no afterAll after the benches, so clean up when the worker exits.
process.on('exit', () => rmSync(dir, { recursive: true, force: true }));

const specs: BvhJointSpec[] = [];
for (let i = 0; i < JOINTS; i++) {
  specs.push({ name: `j${i}`, parent: i - 1, offset: [i === 0 ? 0 : 0.01, 0, 0], channels: ['Zrotation'] });
}
specs.push({ parent: JOINTS - 1, offset: [0.01, 0, 0], endSite: true });
const motion = new Float64Array(FRAMES * JOINTS);
for (let k = 0; k < motion.length; k++) motion[k] = ((k * 7919) % 360) / 100;
const file = join(dir, 'chain50k.bvh');
writeFileSync(file, writeBvh(makeClip(specs, motion, FRAMES, 1 / 30)));

function kinelab(...args: string[]): void {
  const cli = join(root, 'bin/kinelab.mjs');
  const p = spawnSync(process.execPath, [cli, ...args], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
  if (p.status !== 0) throw new Error(`kinelab ${args.join(' ')} failed with exit code ${p.status}`);
}

// Builds the CLI bundle if a source changed, outside the timed runs.
kinelab('--version');

describe(`a ${JOINTS.toLocaleString('en')}-joint chain, one channel per joint, ${FRAMES} frames`, () => {
  const once = { iterations: 3, time: 0, warmupIterations: 0 };
  bench('kinelab bvh info', () => kinelab('bvh', 'info', file), once);
  bench('kinelab bvh info --format json', () => kinelab('bvh', 'info', file, '--format', 'json'), once);
  bench('kinelab fk (same file)', () => kinelab('fk', file), once);
});
