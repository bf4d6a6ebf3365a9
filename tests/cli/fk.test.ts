import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import { main } from '../../src/cli/main';
import { parseFrameRange, parseNumber, parseVec3, resolveFrameRange } from '../../src/cli/args';
import { UsageError } from '../../src/cli/errors';
import { poseAtFrame, readBvh } from '../../src/bvh';
import { createFkState, forwardKinematics } from '../../src/kinematics';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const WALK = fileURLToPath(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url));
const walk = readBvh(readFileSync(WALK, 'utf8'));

/** Runs `kinelab args…` in-process and captures what it prints. */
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

function tempFile(name: string, text: string): string {
  const path = join(mkdtempSync(join(tmpdir(), 'kinelab-fk-')), name);
  writeFileSync(path, text);
  return path;
}

/** World positions of frame k by our FK, 3 per node. */
function positionsAt(k: number): Float64Array {
  return forwardKinematics(walk.skeleton, poseAtFrame(walk, k), createFkState(walk.skeleton)).p;
}

describe('kinelab fk', () => {
  it("prints names, parents, frameTime and every frame's positions as JSON", async () => {
    const { code, stdout, stderr } = await run('fk', WALK);
    expect(stderr).toBe('');
    expect(code).toBe(0);
    const out = JSON.parse(stdout);
    expect(Object.keys(out)).toEqual(['names', 'parents', 'frameTime', 'frames']);
    expect(out.names).toEqual(walk.skeleton.joints.map((j) => j.name));
    expect(out.names).toContain('lWrist_end');
    expect(out.parents).toEqual(Array.from(walk.skeleton.parents));
    expect(out.frameTime).toBe(0.016667);
    expect(out.frames.length).toBe(182);
    for (const k of [0, 100, 181]) {
      expect(out.frames[k].frame).toBe(k);
      expect(out.frames[k].positions.length).toBe(25);
      expect(out.frames[k].positions.flat()).toEqual(Array.from(positionsAt(k)));
    }
  });

  it('selects frames with --frames N, A:B (B excluded), A: and :B', async () => {
    const frames = async (sel: string): Promise<number[]> =>
      JSON.parse((await run('fk', WALK, '--frames', sel)).stdout).frames.map((f: { frame: number }) => f.frame);
    expect(await frames('7')).toEqual([7]);
    expect(await frames('3:6')).toEqual([3, 4, 5]);
    expect(await frames('179:')).toEqual([179, 180, 181]);
    expect(await frames(':2')).toEqual([0, 1]);
    expect((await frames('all')).length).toBe(182);
    expect(await frames('0:182')).toHaveLength(182);
  });

  it('prints CSV: a header frame,time,NAME.x,NAME.y,NAME.z,… and one row per frame', async () => {
    const { code, stdout } = await run('fk', WALK, '--frames', '10:13', '--format', 'csv');
    expect(code).toBe(0);
    const rows = stdout
      .trimEnd()
      .split('\n')
      .map((r) => r.split(','));
    expect(rows.length).toBe(4);
    expect(rows[0].slice(0, 5)).toEqual(['frame', 'time', 'RootJoint.x', 'RootJoint.y', 'RootJoint.z']);
    expect(rows[0].length).toBe(2 + 3 * 25);
    expect(rows[0].at(-1)).toBe('rToeJoint_end.z');
    expect(rows[2][0]).toBe('11');
    expect(Number(rows[2][1])).toBeCloseTo(11 * 0.016667, 12);
    expect(rows[2].slice(2).map(Number)).toEqual(Array.from(positionsAt(11)));
  });

  it('quotes CSV names that hold commas or quotes', async () => {
    const file = tempFile(
      'odd.bvh',
      'HIERARCHY\nROOT a,b "c"\n{\n OFFSET 1 2 3\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n',
    );
    const { code, stdout } = await run('fk', file, '--format', 'csv');
    expect(code).toBe(0);
    expect(stdout).toBe('frame,time,"a,b ""c"".x","a,b ""c"".y","a,b ""c"".z"\n0,0,1,2,3\n');
  });

  it('refuses bad flags with exit 2, naming the flag', async () => {
    const cases: [string[], string][] = [
      [['fk', WALK, '--frames', '182'], 'kinelab fk: --frames 182: the clip has 182 frames, 0 to 181\n'],
      [['fk', WALK, '--frames', '0:500'], 'kinelab fk: --frames 0:500: the clip has 182 frames, 0 to 181\n'],
      [
        ['fk', WALK, '--frames', '5:5'],
        'kinelab fk: --frames 5:5 selects no frames (A:B means frames A to B − 1, so B must be greater than A)\n',
      ],
      [
        ['fk', WALK, '--frames', '-1'],
        'kinelab fk: --frames must be all, N or A:B with frame numbers counted from 0, not "-1"\n',
      ],
      [
        ['fk', WALK, '--frames=-1'],
        'kinelab fk: --frames must be all, N or A:B with frame numbers counted from 0, not "-1"\n',
      ],
      [
        ['fk', WALK, '--frames', 'x'],
        'kinelab fk: --frames must be all, N or A:B with frame numbers counted from 0, not "x"\n',
      ],
      [['fk', WALK, '--frames'], 'kinelab fk: --frames needs a value\n'],
      [['fk', WALK, '--format', 'xml'], 'kinelab fk: --format must be json or csv, not "xml"\n'],
      [['fk', WALK, '--color'], 'kinelab fk: unknown flag --color (flags: --frames, --format)\n'],
      [['fk'], 'kinelab fk: missing FILE.bvh\n'],
      [['fk', WALK, 'extra.bvh'], 'kinelab fk: unexpected argument "extra.bvh" after FILE.bvh\n'],
    ];
    for (const [args, message] of cases) {
      const { code, stdout, stderr } = await run(...args);
      expect({ args, code, stderr, stdout }).toEqual({ args, code: 2, stderr: message, stdout: '' });
    }
  });

  it('reports a malformed file as FILE:LINE:COLUMN: message with exit 1', async () => {
    const text = readFileSync(WALK, 'utf8').split('\n');
    text[129] = text[129].replace(/\s+\S+\s*$/, '');
    const file = tempFile('cut.bvh', text.join('\n'));
    const { code, stdout, stderr } = await run('fk', file);
    expect(code).toBe(1);
    expect(stdout).toBe('');
    expect(stderr).toBe(`${file}:130:1: frame 5 has 62 values, expected 63\n`);
    const missing = await run('fk', join(tmpdir(), 'no-such-kinelab-file.bvh'));
    expect(missing).toEqual({
      code: 1,
      stdout: '',
      stderr: `${join(tmpdir(), 'no-such-kinelab-file.bvh')}: no such file or folder (ENOENT)\n`,
    });
  });

  it('runs as a real process: node bin/kinelab.mjs', () => {
    const out = execFileSync('node', ['bin/kinelab.mjs', 'fk', WALK, '--frames', '2'], { cwd: ROOT, encoding: 'utf8' });
    expect(JSON.parse(out).frames[0].positions.flat()).toEqual(Array.from(positionsAt(2)));
    const bad = spawnSync('node', ['bin/kinelab.mjs', 'fk', tempFile('empty.bvh', '')], {
      cwd: ROOT,
      encoding: 'utf8',
    });
    expect(bad.status).toBe(1);
    expect(bad.stderr).toMatch(/^.*empty\.bvh:1:1: the file is empty, expected HIERARCHY\n$/);
    const usage = spawnSync('node', ['bin/kinelab.mjs', 'fk', WALK, '--format', 'yaml'], {
      cwd: ROOT,
      encoding: 'utf8',
    });
    expect(usage.status).toBe(2);
  });
});

describe('kinelab --help', () => {
  it('lists fk and bvh info with their flags', async () => {
    const { code, stdout } = await run('--help');
    expect(code).toBe(0);
    expect(stdout).toContain('  fk  ');
    expect(stdout).toContain('--frames all|N|A:B');
    expect(stdout).toContain('--format json|csv');
    expect(stdout).toContain('  bvh info  ');
  });
});

describe('parseFrameRange', () => {
  it('reads all, N, A:B, A: and :B, and resolves them against the clip', () => {
    expect(resolveFrameRange('--frames', parseFrameRange('--frames', 'all'), 10)).toEqual([0, 10]);
    expect(resolveFrameRange('--frames', parseFrameRange('--frames', '4'), 10)).toEqual([4, 5]);
    expect(resolveFrameRange('--frames', parseFrameRange('--frames', '2:5'), 10)).toEqual([2, 5]);
    expect(resolveFrameRange('--frames', parseFrameRange('--frames', '7:'), 10)).toEqual([7, 10]);
    expect(resolveFrameRange('--frames', parseFrameRange('--frames', ':3'), 10)).toEqual([0, 3]);
    expect(() => resolveFrameRange('--frames', parseFrameRange('--frames', '0'), 0)).toThrow(
      '--frames 0: the clip has 0 frames',
    );
    for (const bad of ['', '1.5', 'a:b', '3:1', '1:2:3', '-2'])
      expect(() => parseFrameRange('--frames', bad)).toThrow(UsageError);
  });
});

describe('parseVec3', () => {
  it('reads x,y,z and names the part that is not a number', () => {
    expect(parseVec3('--target', '0.5,-1,2e-3')).toEqual([0.5, -1, 0.002]);
    expect(() => parseVec3('--target', '1,2')).toThrow('--target must be three numbers x,y,z, not "1,2"');
    expect(() => parseVec3('--target', '1,,3')).toThrow('--target: "" in "1,,3" is not a number (expected x,y,z)');
    expect(() => parseVec3('--target', '1,NaN,3')).toThrow('--target: "NaN" in "1,NaN,3" is not a number');
  });
});

describe('parseNumber', () => {
  it('checks finiteness, whole numbers and bounds, naming the flag', () => {
    expect(parseNumber('--lambda', '0.01', { min: 0 })).toBe(0.01);
    expect(parseNumber('--iterations', '20', { integer: true, min: 1 })).toBe(20);
    expect(() => parseNumber('--iterations', '2.5', { integer: true })).toThrow(
      '--iterations must be a whole number, not "2.5"',
    );
    expect(() => parseNumber('--lambda', '-1', { min: 0 })).toThrow('--lambda must be at least 0, not -1');
    expect(() => parseNumber('--lambda', 'Infinity')).toThrow('--lambda must be a number, not "Infinity"');
    expect(() => parseNumber('--lambda', ' ')).toThrow(UsageError);
  });
});
