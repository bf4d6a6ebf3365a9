/**
 * The BVH writer: writeBvh(clip) gives text that readBvh reads back to the same clip
 * (same hierarchy, channels, frame time and every motion value bit for bit). Numbers
 * are printed with JavaScript's shortest round-trip form, and −0 as "-0".
 *
 * It refuses (BvhClipError) a clip with a value the reader would refuse (limits.ts): a
 * position channel beyond ±MAX_COORDINATE or a value that is not finite, before
 * writing anything, so what it writes is always a file kinelab reads.
 *
 * Indentation is one tab per level up to 32 levels and no deeper: BVH ignores it, and
 * indenting a 20,000-joint chain fully would make the file quadratic in its depth.
 */
import { isCoordinate } from '../kinematics/magnitudes';
import { BvhClipError, clipSpecs, type BvhClip } from './clip';
import { coordinateProblem } from './limits';

const MAX_INDENT = 32;

/** The shortest text that reads back as exactly v, keeping the sign of zero. */
export function formatNumber(v: number): string {
  return Object.is(v, -0) ? '-0' : String(v);
}

/** Throws BvhClipError at the first motion value the reader would refuse. */
export function checkWritable(clip: BvhClip): void {
  const { motion, channels, channelCount: C } = clip;
  for (let i = 0; i < motion.length; i++) {
    const v = motion[i];
    const c = channels[i % C];
    if (c.kind === 'rotation' ? Number.isFinite(v) : isCoordinate(v)) continue;
    const where = `frame ${Math.floor(i / C)}, ${clip.skeleton.joints[c.joint].name}.${c.name}`;
    const problem = Number.isFinite(v) ? coordinateProblem(String(v)) : `${v} is not a finite number`;
    throw new BvhClipError(`${where}: ${problem}`);
  }
}

export function writeBvh(clip: BvhClip): string {
  checkWritable(clip);
  const specs = clipSpecs(clip);
  const { joints } = clip.skeleton;
  const out: string[] = ['HIERARCHY'];
  const indents: string[] = [];
  const indent = (depth: number): string => {
    const d = Math.min(depth, MAX_INDENT);
    return (indents[d] ??= '\t'.repeat(d));
  };
  // Nodes are depth-first; `open` holds the path of nodes whose brace is still open.
  const open: number[] = [];
  const close = (): void => {
    open.pop();
    out.push(`${indent(open.length)}}`);
  };
  specs.forEach((s, i) => {
    while (open.length > 0 && open[open.length - 1] !== s.parent) close();
    const pad = indent(open.length);
    const inner = indent(open.length + 1);
    const [x, y, z] = s.offset;
    out.push(s.endSite ? `${pad}End Site` : `${pad}${s.parent < 0 ? 'ROOT' : 'JOINT'} ${joints[i].name}`, `${pad}{`);
    out.push(`${inner}OFFSET ${formatNumber(x)} ${formatNumber(y)} ${formatNumber(z)}`);
    if (!s.endSite) {
      const channels = s.channels ?? [];
      out.push(`${inner}CHANNELS ${channels.length}${channels.map((c) => ` ${c}`).join('')}`);
    }
    open.push(i);
  });
  while (open.length > 0) close();

  const { motion, frameCount, channelCount: C } = clip;
  out.push('MOTION', `Frames: ${frameCount}`, `Frame Time: ${formatNumber(clip.frameTime)}`);
  const row: string[] = new Array(C);
  for (let f = 0; f < frameCount; f++) {
    for (let c = 0; c < C; c++) row[c] = formatNumber(motion[f * C + c]);
    out.push(row.join(' '));
  }
  // With no channels a frame is an empty line; otherwise the file ends with a line break.
  return `${out.join('\n')}\n`;
}
