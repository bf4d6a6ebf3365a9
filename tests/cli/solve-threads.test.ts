import { spawnSync, type SpawnSyncReturns } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { availableParallelism, tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { seededRandom } from '../test-utils';
import { main } from '../../src/cli/main';
import {
  chunkSize,
  MAX_AUTO_THREADS,
  MIN_TARGETS_PER_THREAD,
  threadCount,
  workerUrl,
} from '../../src/cli/commands/solve-threads';
import { JsonLines } from '../../src/cli/commands/solve-output';
import { setUpTargets } from '../../src/cli/commands/solve-setup';
import { readTargets, TargetRunner } from '../../src/cli/commands/solve-targets';
import { readBvh } from '../../src/bvh';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const WALK = fileURLToPath(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-threads-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** The built CLI as a process (bin/kinelab.mjs rebuilds build/cli when a source is newer). */
function kinelab(args: string[], env: Record<string, string> = {}): SpawnSyncReturns<Buffer> {
  return spawnSync(process.execPath, ['bin/kinelab.mjs', ...args], {
    cwd: ROOT,
    env: { ...process.env, ...env },
    maxBuffer: 1 << 28,
    timeout: 120_000,
  });
}

async function inProcess(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  let stdout = '',
    stderr = '';
  const code = await main(args, {
    stdout: (t) => {
      stdout += t;
    },
    stderr: (t) => {
      stderr += t;
    },
  });
  return { code, stdout, stderr };
}

// Targets around the walk's left hand, some out of reach, with a base that is not an
// ancestor (the left ankle stays put, the root moves): every kind of line.
const COUNT = 3000;
const csv = join(dir, 'targets.csv');
const args = [
  'solve',
  WALK,
  '--effector',
  'lWrist',
  '--base',
  'lAnkle',
  '--frame',
  '20',
  '--max-iter',
  '30',
  '--targets',
  csv,
];
beforeAll(() => {
  const rand = seededRandom(11);
  const rows = ['# x,y,z'];
  for (let i = 0; i < COUNT; i++)
    rows.push([0.3 + 1.2 * (rand() - 0.5), 1.0 + 1.2 * (rand() - 0.5), 0.3 + 1.2 * (rand() - 0.5)].join(','));
  writeFileSync(csv, `${rows.join('\n')}\n`);
  kinelab(['--version']); // build once here, not inside a timed spawn
});

describe('kinelab solve --threads', () => {
  it('prints the same bytes on 1 and 3 threads as the in-process command (which runs on one)', async () => {
    const one = kinelab([...args, '--threads', '1']);
    const three = kinelab([...args, '--threads', '3']);
    // Every chunk solved by the two workers (none by the main thread), written in order.
    const workers = kinelab([...args, '--threads', '3'], { KINELAB_TEST_THREADS: 'workers-only' });
    expect(one.stderr.toString()).toBe('');
    expect(three.stderr.toString()).toBe('');
    expect(workers.stderr.toString()).toBe('');
    expect([one.status, three.status, workers.status]).toEqual([0, 0, 0]);
    const lines = one.stdout.toString('utf8').trim().split('\n');
    expect(lines.length).toBe(COUNT);
    const statuses = new Set(lines.map((l) => JSON.parse(l).status));
    expect(statuses.has('converged')).toBe(true);
    expect(statuses.size).toBeGreaterThan(1);
    expect(Buffer.compare(three.stdout, one.stdout)).toBe(0);
    expect(Buffer.compare(workers.stdout, one.stdout)).toBe(0);
    const here = await inProcess(...args);
    expect(here.code).toBe(0);
    expect(here.stdout).toBe(one.stdout.toString('utf8'));
  }, 120_000);

  it('reports a bad CSV line as FILE:LINE:COLUMN before any solving, and exits 1', () => {
    const bad = join(dir, 'bad.csv');
    const rows = Array.from({ length: 4000 }, (_, i) => `0.3,1.0,${(0.1 + i / 10000).toFixed(4)}`);
    rows[3210] = '0.3,1.0,0.3e';
    writeFileSync(bad, `${rows.join('\n')}\n`);
    const r = kinelab(['solve', WALK, '--effector', 'lWrist', '--targets', bad, '--threads', '3']);
    expect(r.status).toBe(1);
    expect(r.stdout.length).toBe(0);
    expect(r.stderr.toString()).toBe(`${bad}:3211:9: "0.3e" is not a finite number\n`);
  }, 60_000);

  it('reports a solver thread that fails as one line, exit 1, and does not hang', () => {
    // Enough targets that the main thread is still solving when the workers fail on their first chunk.
    const many = join(dir, 'many.csv');
    const rand = seededRandom(5);
    writeFileSync(
      many,
      Array.from({ length: 20_000 }, () => `${0.3 + 0.4 * (rand() - 0.5)},${1 + 0.4 * (rand() - 0.5)},0.3`).join('\n'),
    );
    const r = kinelab(['solve', WALK, '--effector', 'lWrist', '--targets', many, '--threads', '3'], {
      KINELAB_TEST_THREADS: 'fail',
    });
    expect(r.error).toBeUndefined(); // not killed by the timeout
    expect(r.status).toBe(1);
    const stderr = r.stderr.toString();
    expect(stderr.split('\n').length, stderr).toBe(2);
    expect(stderr).toMatch(
      /^kinelab solve: solver thread [12] failed: injected fault \(KINELAB_TEST_THREADS=fail\) at chunk \d+\n$/,
    );
  }, 120_000);

  it('refuses --threads 0, --threads x and --threads without --targets as usage errors (exit 2)', async () => {
    const cases: [string[], RegExp][] = [
      [['--threads', '0'], /--threads must be at least 1, not 0/],
      [['--threads', 'x'], /--threads must be a whole number, not "x"/],
      [['--threads', '1.5'], /--threads must be a whole number, not "1.5"/],
    ];
    for (const [extra, message] of cases) {
      const r = await inProcess('solve', WALK, '--effector', 'lWrist', '--targets', csv, ...extra);
      expect(r.code, extra.join(' ')).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr).toMatch(message);
      expect(r.stderr.split('\n').length).toBe(2);
    }
    const single = await inProcess('solve', WALK, '--effector', 'lWrist', '--target', '0.3,1,0.3', '--threads', '2');
    expect(single.code).toBe(2);
    expect(single.stderr).toMatch(/--threads shares the targets of --targets/);
    const spawned = kinelab(['solve', WALK, '--effector', 'lWrist', '--targets', csv, '--threads', '0']);
    expect(spawned.status).toBe(2);
    expect(spawned.stderr.toString()).toBe('kinelab solve: --threads must be at least 1, not 0\n');
    // A usage error found after the workers started ends them too: one line, exit 2, no hang.
    const late = kinelab(['solve', WALK, '--effector', 'lWristX', '--targets', csv, '--threads', '3']);
    expect(late.error).toBeUndefined();
    expect(late.status).toBe(2);
    expect(late.stdout.length).toBe(0);
    expect(late.stderr.toString()).toBe('kinelab solve: --effector: no joint named "lWristX"\n');
  }, 60_000);

  it('says --threads in its usage text', () => {
    const r = kinelab(['solve', '--help']);
    expect(r.status).toBe(0);
    expect(r.stdout.toString()).toMatch(/--threads N\|auto/);
  }, 30_000);
});

describe('TargetRunner.solveChunk', () => {
  it('does the same bytes as run() into one buffer, in buffers of their own that a later chunk leaves untouched', () => {
    const clip = readBvh(readFileSync(WALK, 'utf8'));
    const spec = { effectors: ['lWrist'], base: 'lAnkle', solver: 'lm', maxIter: 30 } as const;
    const xyz = readTargets(csv, readFileSync(csv, 'utf8')).subarray(0, 3 * 60);
    let whole = '';
    const out = new JsonLines((t) => {
      whole += t;
    });
    new TargetRunner(setUpTargets(clip, 20, spec)).run(xyz, 0, 60, out);
    out.flush();
    // A fresh runner, as a worker has: three chunks of 20, one after another on one state.
    const runner = new TargetRunner(setUpTargets(clip, 20, spec));
    const text = (parts: Uint8Array[]): string => parts.map((b) => Buffer.from(b).toString('utf8')).join('');
    const copies: string[] = [];
    const chunks = [0, 20, 40].map((from) => {
      const parts = runner.solveChunk(xyz, from, from + 20);
      copies.push(text(parts)); // as it was when handed over
      return parts;
    });
    for (const c of copies) expect(c.split('\n').length).toBe(21);
    expect(copies.join('')).toBe(whole);
    // Each chunk still holds its own lines (not overwritten by the next), each buffer its own ArrayBuffer (transferable).
    expect(chunks.map(text)).toEqual(copies);
    const buffers = chunks.flat().map((b) => b.buffer);
    expect(new Set(buffers).size).toBe(buffers.length);
  });
});

describe('workerUrl', () => {
  it('finds no worker when the command runs from TypeScript source', () => {
    expect(workerUrl()).toBeUndefined();
  });
});

describe('threadCount', () => {
  it('does one thread without workers, whatever was asked', () => {
    expect(threadCount(4, 100_000, false)).toBe(1);
    expect(threadCount('auto', 100_000, false)).toBe(1);
  });

  it('does auto: the free cores, at most MAX_AUTO_THREADS, and 1 below the break-even', () => {
    const many = 10_000_000;
    expect(threadCount('auto', many, true, 2, 0.1)).toBe(2);
    expect(threadCount('auto', many, true, 2, 0.9)).toBe(2); // one core free: this thread and one worker
    expect(threadCount('auto', many, true, 2, 1.2)).toBe(1);
    expect(threadCount('auto', many, true, 2, 7.5)).toBe(1);
    expect(threadCount('auto', many, true, 8, 3)).toBe(6);
    expect(threadCount('auto', many, true, 64, 0)).toBe(MAX_AUTO_THREADS);
    expect(threadCount('auto', MIN_TARGETS_PER_THREAD - 1, true, 8, 0)).toBe(1);
    expect(threadCount('auto', 10, true, 8, 0)).toBe(1);
    expect(threadCount('auto', 2 * MIN_TARGETS_PER_THREAD, true, 8, 0)).toBe(2);
    // By default, this machine's cores and load.
    expect(threadCount('auto', many, true)).toBeGreaterThanOrEqual(1);
    expect(threadCount('auto', many, true)).toBeLessThanOrEqual(Math.min(availableParallelism(), MAX_AUTO_THREADS));
  });

  it('does what was asked, but never more threads than chunks of targets', () => {
    expect(threadCount(3, 100_000, true, 2, 9)).toBe(3);
    expect(threadCount(16, 100_000, true)).toBe(16);
    expect(threadCount(8, 600, true)).toBe(Math.ceil(600 / chunkSize(600, 8)));
    expect(threadCount(5, 1, true)).toBe(1);
  });
});

describe('chunkSize', () => {
  it('does about 16 chunks a thread within [250, 4000] targets', () => {
    expect(chunkSize(50_000, 2)).toBe(Math.ceil(50_000 / 32));
    expect(chunkSize(1000, 4)).toBe(250);
    expect(chunkSize(10_000_000, 2)).toBe(4000);
  });
});
