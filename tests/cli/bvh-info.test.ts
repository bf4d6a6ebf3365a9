import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import { main } from '../../src/cli/main';
import { clipBounds, makeClip, readBvh, type BvhJointSpec } from '../../src/bvh';
import { infoJson, infoText } from '../../src/cli/commands/bvh-info';

const FILE = (name: string): string => fileURLToPath(new URL(`../fixtures/bvh/${name}`, import.meta.url));
const WALK = FILE('games105_walk60.bvh');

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

describe('kinelab bvh info', () => {
  it('summarises joints, DOFs, frames, frame time, duration and bounds', async () => {
    const { code, stdout, stderr } = await run('bvh', 'info', WALK);
    expect(stderr).toBe('');
    expect(code).toBe(0);
    const lines = stdout.split('\n');
    expect(lines[1]).toBe('nodes       25 (20 joints, 5 End Sites), 1 root: RootJoint');
    expect(lines[2]).toBe('DOFs        63 (60 rotations, 3 translations), one per channel');
    expect(lines[3]).toBe('frames      182, frame time 0.016667 s (60 fps)');
    expect(lines[4]).toBe(
      'duration    3.01673 s from the first frame to the last (182 × 0.016667 s = 3.03339 s of playback)',
    );
    expect(lines[5]).toMatch(
      /^bounds {6}\(-0\.246637, -0\.0335973, 0\.0382971\) to \(0\.218101, 1\.56605, 4\.50423\) over every node and frame$/,
    );
    // The node table: one row per node, indented by depth, with channel orders.
    expect(lines[7]).toMatch(/^node +DOFs +channels \(file order\) +min over frames +max over frames$/);
    expect(lines[8]).toMatch(/^RootJoint +6 +Xposition Yposition Zposition Xrotation Yrotation Zrotation +\(/);
    expect(lines[13]).toMatch(/^ {10}lToeJoint_end +End Site +\(/);
    expect(lines.slice(8).filter((l) => l !== '').length).toBe(25);
  });

  it('gives the same facts as JSON, with per-node bounds from FK over every frame', async () => {
    const { code, stdout } = await run('bvh', 'info', WALK, '--format', 'json');
    expect(code).toBe(0);
    const info = JSON.parse(stdout);
    expect(info).toMatchObject({
      file: 'games105_walk60.bvh',
      nodeCount: 25,
      jointCount: 20,
      endSiteCount: 5,
      roots: ['RootJoint'],
      dofCount: 63,
      channelCount: 63,
      frameCount: 182,
      frameTime: 0.016667,
    });
    expect(info.duration).toBeCloseTo(181 * 0.016667, 12);
    const clip = readBvh(readFileSync(WALK, 'utf8'));
    const bounds = clipBounds(clip);
    expect(info.nodes[11]).toMatchObject({
      name: 'lWrist',
      parent: 10,
      endSite: false,
      channels: ['Xrotation', 'Yrotation', 'Zrotation'],
      rotationOrder: 'XYZ',
    });
    expect(info.nodes[11].dofs).toEqual(['lWrist.Xrotation', 'lWrist.Yrotation', 'lWrist.Zrotation']);
    expect(info.nodes[12]).toMatchObject({ name: 'lWrist_end', endSite: true, channels: [], dofs: [] });
    expect(info.nodes[12].min).toEqual(Array.from(bounds.min.subarray(36, 39)));
    expect(info.nodes[12].max).toEqual(Array.from(bounds.max.subarray(36, 39)));
    expect(info.bounds).toEqual({ min: bounds.allMin, max: bounds.allMax });
  });

  it('describes the fairmotion file, which has no End Sites', async () => {
    const { code, stdout } = await run('bvh', 'info', FILE('fairmotion_sinusoidal.bvh'));
    expect(code).toBe(0);
    expect(stdout).toContain('nodes       4 (4 joints, 0 End Sites), 1 root: base');
    expect(stdout).toContain('frames      120, frame time 0.0166667 s (60 fps)');
  });

  it('reports a malformed file as FILE:LINE:COLUMN: message with exit 1, and bad flags with exit 2', async () => {
    const file = join(mkdtempSync(join(tmpdir(), 'kinelab-info-')), 'bad.bvh');
    writeFileSync(
      file,
      readFileSync(WALK, 'utf8').replace(
        'CHANNELS 3 Xrotation Yrotation Zrotation',
        'CHANNELS 3 Xrotation Yrotation Wrotation',
      ),
    );
    expect(await run('bvh', 'info', file)).toEqual({
      code: 1,
      stdout: '',
      stderr: `${file}:9:40: unknown channel "Wrotation": expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation\n`,
    });
    expect(await run('bvh', 'info', WALK, '--format', 'yaml')).toEqual({
      code: 2,
      stdout: '',
      stderr: 'kinelab bvh info: --format must be text or json, not "yaml"\n',
    });
    expect(await run('bvh', 'info')).toEqual({ code: 2, stdout: '', stderr: 'kinelab bvh info: missing FILE.bvh\n' });
  });

  it('prints its own usage for --help', async () => {
    const { code, stdout } = await run('bvh', 'info', '--help');
    expect(code).toBe(0);
    expect(stdout.startsWith('Usage: kinelab bvh info FILE.bvh [--format text|json]\n')).toBe(true);
  });
});

describe('infoText and infoJson', () => {
  /** `a` behind a proxy that counts reads of its elements in reads.n. */
  const counted = <T extends object>(a: readonly T[], reads: { n: number }): readonly T[] =>
    new Proxy(a, {
      get(target, key, receiver) {
        if (typeof key === 'string' && /^\d+$/.test(key)) reads.n++;
        return Reflect.get(target, key, receiver) as unknown;
      },
    });

  it('read each channel and each node a bounded number of times however many nodes there are (linear)', () => {
    for (const joints of [200, 2000]) {
      const specs: BvhJointSpec[] = [];
      for (let i = 0; i < joints; i++) {
        specs.push({ name: `j${i}`, parent: i - 1, offset: [1, 0, 0], channels: ['Zrotation'] });
      }
      const clip = makeClip(specs, new Float64Array(joints), 1, 0.1);
      const bounds = clipBounds(clip);
      const channelReads = { n: 0 },
        nodeReads = { n: 0 };
      const skeleton = { ...clip.skeleton, joints: counted(clip.skeleton.joints, nodeReads) };
      const watched = { ...clip, channels: counted(clip.channels, channelReads), skeleton };
      const text = infoText('chain.bvh', watched, bounds);
      const json = JSON.stringify(infoJson('chain.bvh', watched, bounds));
      expect(text.split('\n')).toHaveLength(joints + 9);
      expect(JSON.parse(json).nodes).toHaveLength(joints);
      // Each text and JSON pass reads the channels once; a per-node scan of them would be joints² = 4,000,000 reads.
      expect(channelReads.n).toBeLessThanOrEqual(4 * clip.channelCount);
      expect(nodeReads.n).toBeLessThanOrEqual(12 * joints);
    }
  });
});
