import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';
import { parseFlags } from '../../src/cli/args';
import { UsageError } from '../../src/cli/errors';
import { readBvh } from '../../src/bvh';

const WALK = fileURLToPath(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-details-'));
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
const SOLVE = ['solve', WALK, '--effector', 'lWrist', '--target', '0.3,1.0,0.3'];

describe('parseFlags', () => {
  it('refuses a flag given twice, and keeps the flags that take a list', () => {
    const spec = {
      frame: { type: 'string' },
      verbose: { type: 'boolean' },
      effector: { type: 'string', multiple: true },
    } as const;
    expect(() => parseFlags(['--frame', '1', '--frame', '2'], spec)).toThrow(
      new UsageError('--frame is given twice: give it once'),
    );
    expect(() => parseFlags(['--frame=1', '--frame=1'], spec)).toThrow('--frame is given twice');
    expect(() => parseFlags(['--verbose', '--verbose'], spec)).toThrow('--verbose is given twice');
    expect(parseFlags(['--effector', 'a', '--effector', 'b', '--frame', '3'], spec).values).toEqual({
      effector: ['a', 'b'],
      frame: '3',
    });
  });
});

describe('kinelab with a repeated flag', () => {
  it('exits 2 with one line, for every command', async () => {
    expect(await run(...SOLVE, '--solver', 'gd', '--solver', 'ccd')).toEqual({
      code: 2,
      stdout: '',
      stderr: 'kinelab solve: --solver is given twice: give it once\n',
    });
    expect(await run('fk', WALK, '--frames', '0', '--frames', '1')).toEqual({
      code: 2,
      stdout: '',
      stderr: 'kinelab fk: --frames is given twice: give it once\n',
    });
    expect((await run('bvh', 'info', WALK, '--format', 'json', '--format=text')).code).toBe(2);
    // --effector and --target are lists: several effectors are solved jointly.
    const two = await run(...SOLVE, '--effector', 'rWrist', '--target', '-0.3,1.0,0.3');
    expect(two.code, two.stderr).toBe(0);
  });
});

describe('kinelab solve --out and --trace', () => {
  it('refuse a folder that does not exist before solving, with nothing on stdout', async () => {
    const missing = join(dir, 'no-such-folder'),
      out = join(missing, 'solved.bvh');
    expect(await run(...SOLVE, '--out', out)).toEqual({
      code: 2,
      stdout: '',
      stderr: `kinelab solve: --out ${out}: the folder ${missing} does not exist\n`,
    });
    expect(await run(...SOLVE, '--trace', out)).toEqual({
      code: 2,
      stdout: '',
      stderr: `kinelab solve: --trace ${out}: the folder ${missing} does not exist\n`,
    });
    expect(existsSync(join(dir, 'no-such-folder'))).toBe(false);
    expect((await run(...SOLVE, '--out', dir)).stderr).toBe(
      `kinelab solve: --out ${dir} is a folder: give a file name\n`,
    );
  });

  it('write into a folder that exists', async () => {
    const out = join(dir, 'solved.bvh');
    const r = await run(...SOLVE, '--out', out);
    expect(r.code).toBe(0);
    expect(readBvh(readFileSync(out, 'utf8')).frameCount).toBe(182);
  });

  it('writes the numbers of the file for every value the solve left alone', async () => {
    const out = join(dir, 'kept.bvh');
    const r = await run(...SOLVE, '--out', out);
    const solved = JSON.parse(r.stdout).dofs as Record<string, number>;
    const a = readFileSync(WALK, 'utf8').trim().split(/\s+/),
      b = readFileSync(out, 'utf8').trim().split(/\s+/);
    expect(b).toHaveLength(a.length);
    let changed = 0;
    for (let i = 0; i < a.length; i++) {
      if (Number.isNaN(Number(a[i]))) expect(b[i]).toBe(a[i]);
      else if (Number(b[i]) !== Number(a[i])) changed++;
    }
    // Only frame 0's values on the path from the root to lWrist (21 rotations) may change.
    expect(changed).toBeGreaterThan(0);
    expect(changed).toBeLessThanOrEqual(Object.keys(solved).length);
  });
});
