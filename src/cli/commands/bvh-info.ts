/**
 * `kinelab bvh info FILE.bvh [--format text|json]`: what a BVH file holds: its joints
 * and End Sites, their DOFs and channel orders, frame count, frame time, duration,
 * and the box every node stays inside over the whole clip (FK over every frame).
 */
import { basename } from 'node:path';
import { clipBounds, clipDuration, type BvhClip, type ClipBounds } from '../../bvh';
import { parseChoice, parseFlags, stringFlag } from '../args';
import type { Command, Io } from '../command';
import { firstNonFinite, nonFiniteError, requireFinite } from '../finite';
import { readClipFile } from './fk';

const FORMATS = ['text', 'json'] as const;
/** Deeper nodes are not indented further, so a 20,000-joint chain prints in linear size. */
const MAX_INDENT = 16;

const usage = `FILE.bvh [--format text|json]
Joints and End Sites with their DOFs and channel orders, frame count, frame time, duration,
and the bounding box of every node over every frame (in the file's length unit).
  --format text|json  text (default): a summary and a table of nodes; json: the same as one object`;

export const bvhInfoCommand: Command = {
  path: ['bvh', 'info'],
  summary: 'what a BVH file holds: hierarchy, DOFs, channel orders, frames, duration, bounds',
  usage,
  run(args: string[], io: Io): number {
    const flags = parseFlags(args, { format: { type: 'string' } }, ['FILE.bvh']);
    const format = parseChoice('--format', stringFlag(flags, 'format', 'text'), FORMATS);
    const file = flags.positionals[0];
    const clip = readClipFile(file);
    const bounds = clipBounds(clip);
    checkFinite(clip, bounds);
    io.stdout(
      format === 'json' ? `${JSON.stringify(infoJson(file, clip, bounds), null, 2)}\n` : infoText(file, clip, bounds),
    );
    return 0;
  },
};

/** Every bound is finite (the reader's limits keep them so), or a RunError naming the node. */
function checkFinite(clip: BvhClip, bounds: ClipBounds): void {
  for (const a of [bounds.min, bounds.max]) {
    const bad = firstNonFinite(a);
    if (bad < 0) continue;
    throw nonFiniteError(`the bounds of node "${clip.skeleton.joints[Math.floor(bad / 3)].name}"`, a[bad]);
  }
  requireFinite('the bounds of the clip', [...bounds.allMin, ...bounds.allMax, clipDuration(clip), 1 / clip.frameTime]);
}

/** Up to 6 significant digits, no exponent for ordinary sizes, −0 as 0. */
function fmt(v: number): string {
  const s = Number(v.toPrecision(6));
  return s === 0 ? '0' : String(s);
}

const vec = (a: ArrayLike<number>, o = 0): string => `(${fmt(a[o])}, ${fmt(a[o + 1])}, ${fmt(a[o + 2])})`;
const plural = (n: number, word: string): string => `${n} ${word}${n === 1 ? '' : 's'}`;

/** Each node's channel names in file order, in one pass over the channels (not one per node). */
function channelsByNode(clip: BvhClip): string[][] {
  const out: string[][] = clip.skeleton.joints.map(() => []);
  for (const c of clip.channels) out[c.joint].push(c.name);
  return out;
}

/** The object `--format json` prints. Linear in nodes + channels. */
export function infoJson(file: string, clip: BvhClip, bounds: ClipBounds): object {
  const { skeleton } = clip;
  const channels = channelsByNode(clip);
  return {
    file: basename(file),
    nodeCount: skeleton.jointCount,
    jointCount: skeleton.joints.filter((j) => !j.endSite).length,
    endSiteCount: skeleton.joints.filter((j) => j.endSite).length,
    roots: skeleton.roots.map((r) => skeleton.joints[r].name),
    dofCount: skeleton.dofCount,
    channelCount: clip.channelCount,
    frameCount: clip.frameCount,
    frameTime: clip.frameTime,
    duration: clipDuration(clip),
    bounds: { min: clip.frameCount > 0 ? bounds.allMin : null, max: clip.frameCount > 0 ? bounds.allMax : null },
    nodes: skeleton.joints.map((j, i) => ({
      name: j.name,
      parent: j.parent,
      endSite: j.endSite,
      offset: j.offset,
      channels: channels[i],
      dofs: j.dofs.map((d) => d.name),
      rotationOrder: clip.rotationOrder[i],
      min: Array.from(bounds.min.subarray(3 * i, 3 * i + 3)),
      max: Array.from(bounds.max.subarray(3 * i, 3 * i + 3)),
    })),
  };
}

/** The text `--format text` prints. Linear in nodes + channels. */
export function infoText(file: string, clip: BvhClip, bounds: ClipBounds): string {
  const { skeleton } = clip;
  const channelsOf = channelsByNode(clip);
  const endSites = skeleton.joints.filter((j) => j.endSite).length;
  const rotations = skeleton.dofs.filter((d) => d.kind === 'rotation').length;
  const N = clip.frameCount,
    dt = clip.frameTime;
  const fps = Number((1 / dt).toPrecision(4));
  const lines = [
    `file        ${file}`,
    `nodes       ${skeleton.jointCount} (${plural(skeleton.jointCount - endSites, 'joint')}, ${plural(endSites, 'End Site')}), ${plural(skeleton.roots.length, 'root')}: ${skeleton.roots.map((r) => skeleton.joints[r].name).join(', ')}`,
    `DOFs        ${skeleton.dofCount} (${rotations} rotations, ${skeleton.dofCount - rotations} translations), one per channel`,
    `frames      ${N}, frame time ${fmt(dt)} s (${fps} fps)`,
    `duration    ${fmt(clipDuration(clip))} s from the first frame to the last (${N} × ${fmt(dt)} s = ${fmt(N * dt)} s of playback)`,
    `bounds      ${N > 0 ? `${vec(bounds.allMin)} to ${vec(bounds.allMax)} over every node and frame` : 'rest pose only (no frames)'}`,
    '',
  ];
  // Table of nodes, indented by depth.
  const depth = new Int32Array(skeleton.jointCount);
  const rows = skeleton.joints.map((j, i) => {
    depth[i] = j.parent < 0 ? 0 : depth[j.parent] + 1;
    const channels = channelsOf[i];
    return [
      `${'  '.repeat(Math.min(depth[i], MAX_INDENT))}${j.name}`,
      j.endSite ? 'End Site' : String(j.dofs.length),
      j.endSite ? '' : channels.length > 0 ? channels.join(' ') : '(none)',
      vec(bounds.min, 3 * i),
      vec(bounds.max, 3 * i),
    ];
  });
  const head = ['node', 'DOFs', 'channels (file order)', 'min over frames', 'max over frames'];
  const widths = head.map((h, c) => rows.reduce((w, r) => Math.max(w, r[c].length), h.length));
  const line = (r: string[]): string =>
    r
      .map((cell, c) => (c === r.length - 1 ? cell : cell.padEnd(widths[c])))
      .join('  ')
      .trimEnd();
  lines.push(line(head), ...rows.map(line), '');
  return lines.join('\n');
}
