import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';
import { readBvh } from '../../src/bvh';
import { record } from '../../src/solvers/run';
import { setUpSolve } from '../../src/cli/commands/solve-setup';
import { solveTraced } from '../../src/cli/commands/solve-trace';
import { MAX_ITERATIONS_CEILING } from '../../src/solvers/work-bounds';
import type { SolverKind } from '../../src/trace/trace';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const WALK = fileURLToPath(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-trace-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

async function run(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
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

/**
 * Two bones, 1 and 0.001 long, the short one at 45°; the target is where the tip is
 * with the short bone at 90°. Gradient descent crawls there: the short bone's column
 * of J is 1000 times shorter, so each Armijo step moves it a hair and the error falls a
 * little in every one of 2,000,000 iterations (it neither converges with --tol 0 nor stalls).
 */
const CRAWL = [
  'HIERARCHY',
  'ROOT base',
  '{',
  'OFFSET 0 0 0',
  'CHANNELS 1 Zrotation',
  'JOINT tip',
  '{',
  'OFFSET 1 0 0',
  'CHANNELS 1 Zrotation',
  'End Site',
  '{',
  'OFFSET 0.001 0 0',
  '}',
  '}',
  '}',
  'MOTION',
  'Frames: 1',
  'Frame Time: 0.1',
  '0 45',
  '',
].join('\n');
const crawl = join(dir, 'crawl.bvh');
writeFileSync(crawl, CRAWL);

describe('solveTraced', () => {
  it('writes the same JSON as record(), byte for byte, and leaves the same result as an untraced solve', async () => {
    const clip = readBvh(readFileSync(WALK, 'utf8'));
    for (const solver of ['lm', 'gn', 'gd', 'ccd', 'two-joint'] as SolverKind[]) {
      const base = solver === 'two-joint' ? 'lShoulder' : undefined;
      const spec = { effectors: ['lWrist'], solver, base, maxIter: 30 };
      const setup = setUpSolve(clip, 0, spec, [[0.3, 1.0, 0.3]]);
      const file = join(dir, `${solver}.json`);
      const state = setup.entry.solver.init(setup.problem, setup.theta0, setup.options);
      solveTraced(setup.entry.solver, setup.problem, setup.options, state, file);
      const recorded = record(setup.entry.solver, setup.problem, setup.theta0, setup.options);
      expect(readFileSync(file, 'utf8'), solver).toBe(JSON.stringify(recorded));
      const args = [
        'solve',
        WALK,
        '--effector',
        'lWrist',
        '--target',
        '0.3,1.0,0.3',
        '--solver',
        solver,
        '--max-iter',
        '30',
        ...(base ? ['--base', base] : []),
      ];
      const traced = await run(...args, '--trace', file);
      expect(traced.code).toBe(0);
      expect(traced.stdout).toBe((await run(...args)).stdout);
    }
  });
});

describe('kinelab solve --max-iter', () => {
  it(`refuses more than ${MAX_ITERATIONS_CEILING} iterations with exit 2, and says so in --help`, async () => {
    const solve = ['solve', WALK, '--effector', 'lWrist', '--target', '0.3,1,0.3'];
    expect(await run(...solve, '--max-iter', '9007199254740991')).toEqual({
      code: 2,
      stdout: '',
      stderr: `kinelab solve: --max-iter must be at most ${MAX_ITERATIONS_CEILING}, not 9007199254740991\n`,
    });
    expect((await run(...solve, '--max-iter', '10000000', '--solver', 'ccd')).code).toBe(0);
    expect((await run('solve', '--help')).stdout).toContain(
      `--max-iter N        iteration limit, at most ${MAX_ITERATIONS_CEILING}`,
    );
  });
});

describe('kinelab solve --trace', () => {
  it('streams a 500,000-iteration gradient descent to its file within a 64 MB heap', () => {
    // The trace of this solve is about 540 MB of JSON, a million events: held in memory they
    // would take gigabytes. /dev/null takes the file without filling the disk. (The same at
    // 2,000,000 iterations and 256 MB takes four times as long.)
    const args = [
      '--max-old-space-size=64',
      'bin/kinelab.mjs',
      'solve',
      crawl,
      '--effector',
      'tip_end',
      '--target',
      '1,0.001,0',
      '--solver',
      'gd',
      '--tol',
      '0',
      '--max-iter',
      '500000',
      '--trace',
      '/dev/null',
    ];
    const p = spawnSync(process.execPath, args, { cwd: ROOT, encoding: 'utf8' });
    expect(p.stderr).toBe('');
    expect(p.status).toBe(0);
    expect(JSON.parse(p.stdout)).toMatchObject({ status: 'max-iterations', iterations: 500_000 });
  }, 120_000);

  it('writes a Trace the readers of trace files read: every event, then the status and iterations', async () => {
    const file = join(dir, 'crawl.json');
    const r = await run(
      'solve',
      crawl,
      '--effector',
      'tip_end',
      '--target',
      '1,0.001,0',
      '--solver',
      'gd',
      '--tol',
      '0',
      '--max-iter',
      '2000',
      '--trace',
      file,
    );
    const text = readFileSync(file, 'utf8');
    const t = JSON.parse(text);
    expect(Object.keys(t)).toEqual([
      'version',
      'solver',
      'options',
      'dofNames',
      'effectorNames',
      'targets',
      'events',
      'status',
      'iterations',
    ]);
    expect(t).toMatchObject({
      version: 1,
      solver: 'gd',
      status: 'max-iterations',
      iterations: 2000,
      dofNames: ['base.Zrotation', 'tip.Zrotation'],
    });
    const iterations = t.events.filter((e: { type: string }) => e.type === 'gd-iteration');
    expect(iterations).toHaveLength(2000);
    const errors = iterations.map((e: { error: number }) => e.error);
    expect(errors.every((e: number, i: number) => i === 0 || e < errors[i - 1])).toBe(true);
    expect(t.events.at(-1).error).toBe(JSON.parse(r.stdout).error);
  });
});
