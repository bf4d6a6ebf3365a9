import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';
import { readBvh } from '../../src/bvh';
import { requireFinite } from '../../src/cli/finite';
import { RunError } from '../../src/cli/errors';

const WALK = fileURLToPath(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-finite-'));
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

const chain = ({ offset = '0 1 0', value = '0', frameTime = '0.1' } = {}): string => {
  const path = join(dir, `chain-${offset}-${value}-${frameTime}.bvh`.replace(/ /g, '_'));
  writeFileSync(
    path,
    [
      'HIERARCHY',
      'ROOT hips',
      '{',
      'OFFSET 0 0 0',
      'CHANNELS 2 Xposition Zrotation',
      'JOINT leg',
      '{',
      `OFFSET ${offset}`,
      'CHANNELS 1 Xrotation',
      'End Site',
      '{',
      'OFFSET 0 -1 0',
      '}',
      '}',
      '}',
      'MOTION',
      'Frames: 1',
      `Frame Time: ${frameTime}`,
      `${value} 30 10`,
      '',
    ].join('\n'),
  );
  return path;
};

describe('kinelab fk and bvh info on huge numbers', () => {
  it('refuse an OFFSET or a position beyond ±1e9 as FILE:LINE:COL, exit 1, nothing on stdout', async () => {
    for (const cmd of [['fk'], ['bvh', 'info']]) {
      const big = chain({ offset: '1e308 0 0' });
      expect(await run(...cmd, big)).toEqual({
        code: 1,
        stdout: '',
        stderr: `${big}:8:8: an OFFSET number: "1e308" is beyond ±1e9, the largest coordinate kinelab accepts\n`,
      });
      const far = chain({ value: '1e308' });
      expect((await run(...cmd, far)).stderr).toBe(
        `${far}:19:1: frame 0, value 1 (hips.Xposition): "1e308" is beyond ±1e9, the largest coordinate` +
          ' kinelab accepts\n',
      );
    }
  });

  it('refuse a frame time of 1e-320 or 1e308 s, naming the range', async () => {
    for (const t of ['1e-320', '1e308']) {
      const f = chain({ frameTime: t });
      expect(await run('bvh', 'info', f)).toEqual({
        code: 1,
        stdout: '',
        stderr: `${f}:18:13: the frame time "${t}" is outside 1e-6 … 3600 s, the frame times kinelab accepts\n`,
      });
    }
  });

  it('print finite numbers for the largest coordinates and angles they accept', async () => {
    const f = chain({ offset: '1e9 -1e9 1e9', value: '-1e9' });
    const fk = await run('fk', f);
    expect(fk.code).toBe(0);
    const positions = JSON.parse(fk.stdout).frames[0].positions.flat();
    expect(positions.every(Number.isFinite)).toBe(true);
    const info = await run('bvh', 'info', f, '--format', 'json');
    const json = JSON.parse(info.stdout);
    expect([...json.bounds.min, ...json.bounds.max, json.duration].every(Number.isFinite)).toBe(true);
    const text = await run('bvh', 'info', f);
    expect(text.stdout).not.toMatch(/NaN|Infinity|null/);
  });
});

describe('kinelab solve on huge targets', () => {
  it('refuses a --target component beyond ±1e9 in one line, exit 2, for every solver', async () => {
    for (const solver of ['lm', 'gn', 'gd', 'ccd']) {
      const r = await run('solve', WALK, '--effector', 'lWrist', '--target=-1e154,1e154,0', '--solver', solver);
      expect(r).toEqual({
        code: 2,
        stdout: '',
        stderr:
          'kinelab solve: --target: "-1e154" in "-1e154,1e154,0" is beyond ±1e9,' +
          ' the largest coordinate kinelab accepts\n',
      });
    }
  });

  it('refuses a --targets line beyond ±1e9 at its line and column', async () => {
    const csv = join(dir, 'far.csv');
    writeFileSync(csv, '0.1,0.2,0.3\n0.1, 2e9,0.3\n');
    expect(await run('solve', WALK, '--effector', 'lWrist', '--targets', csv, '--threads', '1')).toEqual({
      code: 1,
      stdout: '',
      stderr: `${csv}:2:6: "2e9" is beyond ±1e9, the largest coordinate kinelab accepts\n`,
    });
  });

  it('solves the farthest target it accepts with finite numbers and writes a BVH it reads back', async () => {
    for (const solver of ['lm', 'gn', 'gd', 'ccd']) {
      const out = join(dir, `far-${solver}.bvh`);
      const r = await run(
        'solve',
        WALK,
        '--effector',
        'lWrist',
        '--target=-1e9,1e9,1e9',
        '--solver',
        solver,
        '--out',
        out,
      );
      expect(r.code, r.stderr).toBe(0);
      expect(r.stdout).not.toMatch(/NaN|Infinity|null/);
      const result = JSON.parse(r.stdout);
      expect(Number.isFinite(result.error)).toBe(true);
      expect(Array.from(readBvh(readFileSync(out, 'utf8')).motion).every(Number.isFinite)).toBe(true);
    }
  });
});

describe('requireFinite', () => {
  it('passes finite values and names the place of the first that is not', () => {
    expect(() => requireFinite('frame 3', [1, 2, 3])).not.toThrow();
    expect(() => requireFinite('frame 3', [1, Number.NaN, Infinity])).toThrow(RunError);
    expect(() => requireFinite('frame 3', [1, -Infinity])).toThrow(
      /^frame 3: the result -Infinity is not a finite number/,
    );
    expect(() => requireFinite('frame 3', [Number.NaN, 1], 1)).not.toThrow();
  });
});
