/**
 * `kinelab fk FILE.bvh [--frames all|N|A:B] [--format json|csv]`: the world position
 * of every node (joints and End Sites, in file order) in each selected frame, by
 * root-to-leaf FK (p_i = p_parent + Q_parent t_i).
 */
import { BvhParseError, poseAtFrame, readBvh, type BvhClip } from '../../bvh';
import { createFkState, forwardKinematics } from '../../kinematics/fk';
import { parseChoice, parseFlags, parseFrameRange, resolveFrameRange, stringFlag } from '../args';
import type { Command, Io } from '../command';
import { InputError } from '../errors';
import { firstNonFinite, nonFiniteError } from '../finite';
import { readInputFile } from '../input-file';

/**
 * Reads and parses a BVH file (a regular file or a pipe, at most MAX_INPUT_BYTES); a malformed
 * or unreadable file becomes an InputError (FILE:LINE:COLUMN: message).
 */
export function readClipFile(file: string): BvhClip {
  const text = readInputFile(file);
  try {
    return readBvh(text);
  } catch (err) {
    if (err instanceof BvhParseError) throw new InputError(err.reason, file, err.line, err.column);
    throw err;
  }
}

/** Collects output and hands it to io.stdout in large pieces, so a long clip streams without one giant string. */
export class OutputBuffer {
  private parts: string[] = [];
  private size = 0;
  constructor(
    private readonly io: Io,
    private readonly limit = 1 << 20,
  ) {}
  write(text: string): void {
    this.parts.push(text);
    this.size += text.length;
    if (this.size >= this.limit) this.flush();
  }
  flush(): void {
    if (this.parts.length > 0) this.io.stdout(this.parts.join(''));
    this.parts = [];
    this.size = 0;
  }
}

/** A CSV field, quoted (RFC 4180) if it holds a comma, a quote, a line break or edge spaces. */
export function csvField(text: string): string {
  return /[",\r\n]|^\s|\s$/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

/** A number as JSON and CSV print it: shortest round-trip form, −0 as 0. */
const num = (v: number): string => (v === 0 ? '0' : String(v));

/** Frame times without float noise: 3 × 0.016667 prints as 0.050001, not 0.050001000000000004. */
const frameTimeAt = (clip: BvhClip, k: number): number => Number((k * clip.frameTime).toPrecision(12));

const FORMATS = ['json', 'csv'] as const;

const usage = `FILE.bvh [--frames all|N|A:B] [--format json|csv]
World positions of every node (joints and End Sites, in file order), in the file's length unit.
  --frames all|N|A:B  frames counted from 0: all (default), frame N, or A:B for frames A to B-1
                      (like a Python slice; "A:" runs to the end, ":B" starts at 0)
  --format json|csv   json (default): {"names", "parents", "frameTime", "frames": [{"frame", "positions": [[x,y,z], ...]}]}
                      csv: a header row frame,time,NAME.x,NAME.y,NAME.z,... then one row per frame`;

export const fkCommand: Command = {
  path: ['fk'],
  summary: 'forward kinematics of a BVH clip: world positions of every joint and End Site',
  usage,
  run(args: string[], io: Io): number {
    const flags = parseFlags(args, { frames: { type: 'string' }, format: { type: 'string' } }, ['FILE.bvh']);
    const range = parseFrameRange('--frames', stringFlag(flags, 'frames', 'all'));
    const format = parseChoice('--format', stringFlag(flags, 'format', 'json'), FORMATS);
    const file = flags.positionals[0];
    const clip = readClipFile(file);
    const [start, end] = resolveFrameRange('--frames', range, clip.frameCount);
    const out = new OutputBuffer(io);
    if (format === 'json') writeJson(clip, start, end, out);
    else writeCsv(clip, start, end, out);
    out.flush();
    return 0;
  },
};

/**
 * Runs FK for frames [start, end) and calls `emit` with each frame's p (3 per node),
 * checked finite first (a RunError naming the frame and node otherwise).
 */
function forEachFrame(clip: BvhClip, start: number, end: number, emit: (k: number, p: Float64Array) => void): void {
  const { skeleton } = clip;
  const state = createFkState(skeleton);
  const theta = new Float64Array(skeleton.dofCount);
  for (let k = start; k < end; k++) {
    forwardKinematics(skeleton, poseAtFrame(clip, k, theta), state);
    const bad = firstNonFinite(state.p);
    if (bad >= 0) throw nonFiniteError(`frame ${k}, node "${skeleton.joints[Math.floor(bad / 3)].name}"`, state.p[bad]);
    emit(k, state.p);
  }
}

function writeJson(clip: BvhClip, start: number, end: number, out: OutputBuffer): void {
  const { joints, jointCount: n } = clip.skeleton;
  out.write(
    `{"names":${JSON.stringify(joints.map((j) => j.name))},"parents":${JSON.stringify(joints.map((j) => j.parent))},`,
  );
  out.write(`"frameTime":${num(clip.frameTime)},"frames":[`);
  forEachFrame(clip, start, end, (k, p) => {
    const points: string[] = new Array(n);
    for (let i = 0; i < n; i++) points[i] = `[${num(p[3 * i])},${num(p[3 * i + 1])},${num(p[3 * i + 2])}]`;
    out.write(`${k > start ? ',' : ''}\n{"frame":${k},"positions":[${points.join(',')}]}`);
  });
  out.write('\n]}\n');
}

function writeCsv(clip: BvhClip, start: number, end: number, out: OutputBuffer): void {
  const { joints, jointCount: n } = clip.skeleton;
  const header = ['frame', 'time'];
  for (const j of joints) header.push(csvField(`${j.name}.x`), csvField(`${j.name}.y`), csvField(`${j.name}.z`));
  out.write(`${header.join(',')}\n`);
  const row: string[] = new Array(2 + 3 * n);
  forEachFrame(clip, start, end, (k, p) => {
    row[0] = String(k);
    row[1] = num(frameTimeAt(clip, k));
    for (let i = 0; i < 3 * n; i++) row[2 + i] = num(p[i]);
    out.write(`${row.join(',')}\n`);
  });
}
