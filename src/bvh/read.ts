/**
 * The BVH reader: text in, a BvhClip out, or a BvhParseError that says where the
 * file stops making sense and what was expected there.
 *
 * It is one pass over the text with an explicit stack of open joints (no recursion,
 * so a 20,000-joint chain reads like any other file) and no line splitting (so it is
 * linear in the file size). Accepted: a byte-order mark; LF, CRLF or CR line ends;
 * tabs; keywords and channel names in any letter case; joint names with spaces or
 * colons (a name is the rest of its line); several ROOT hierarchies; any channels in
 * any order on any joint; every number form JavaScript reads. Each frame is one line.
 */
import { BvhClipError, channelFromName, makeClip, type BvhClip, type BvhJointSpec, type ChannelName } from './clip';
import { BvhParseError } from './errors';
import { isCoordinate } from '../kinematics/magnitudes';
import { coordinateProblem, frameTimeProblem } from './limits';
import { Scanner } from './scanner';

interface OpenJoint {
  readonly index: number;
  readonly name: string;
  readonly line: number;
}

interface NodeSpec {
  name?: string;
  parent: number;
  offset: [number, number, number];
  channels: ChannelName[];
  endSite: boolean;
}

const CHANNEL_LIST = 'Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation';

/** Reads BVH text. Throws BvhParseError (with line and column) on anything malformed. */
export function readBvh(text: string): BvhClip {
  const s = new Scanner(text);
  if (!s.next())
    throw s.errorAtToken(
      text.length === 0
        ? 'the file is empty, expected HIERARCHY'
        : 'the file holds only whitespace, expected HIERARCHY',
    );
  if (!s.tokenIs('HIERARCHY')) throw s.errorAtToken(`expected HIERARCHY, found ${s.found()}`);
  const hierarchyLine = s.tokLine;

  const specs = readHierarchy(s);
  const { motion, frameCount, frameTime } = readMotion(s, specs);
  try {
    return makeClip(specs as BvhJointSpec[], motion, frameCount, frameTime);
  } catch (err) {
    // readHierarchy has already checked everything makeClip checks; this is a safety net.
    if (err instanceof BvhClipError) throw new BvhParseError(err.message, hierarchyLine, 1);
    throw err;
  }
}

/** HIERARCHY … up to and including the MOTION keyword. */
function readHierarchy(s: Scanner): NodeSpec[] {
  const specs: NodeSpec[] = [];
  const nameLines = new Map<string, number>();
  const open: OpenJoint[] = [];
  // `pending` says the current token has been read but not yet handled.
  let pending = false;
  for (;;) {
    if (!pending) s.next();
    pending = false;
    if (open.length === 0) {
      if (s.tokenIs('ROOT')) pending = readNode(s, specs, nameLines, open, -1, 'ROOT');
      else if (s.tokenIs('MOTION') && specs.length > 0) return specs;
      else if (s.tokEnd === s.tokStart)
        throw s.errorAtToken(`the file ends before MOTION: expected ${specs.length > 0 ? 'ROOT or MOTION' : 'ROOT'}`);
      else if (s.tokenIs('}'))
        throw s.errorAtToken('found an extra } after the last joint was closed: expected ROOT or MOTION');
      else throw s.errorAtToken(`expected ${specs.length > 0 ? 'ROOT or MOTION' : 'ROOT'}, found ${s.found()}`);
      continue;
    }
    const top = open[open.length - 1];
    if (s.tokenIs('JOINT')) pending = readNode(s, specs, nameLines, open, top.index, 'JOINT');
    else if (s.tokenIs('END')) readEndSite(s, specs, top.index);
    else if (s.tokenIs('}')) open.pop();
    else if (s.tokEnd === s.tokStart)
      throw s.errorAtToken(`the file ends inside joint "${top.name}" (opened at line ${top.line}): expected }`);
    else if (s.tokenIs('MOTION') || s.tokenIs('ROOT')) {
      throw s.errorAtToken(
        `found ${s.token()} while joint "${top.name}" (opened at line ${top.line}) is still open: expected }`,
      );
    } else throw s.errorAtToken(`expected JOINT, End Site or } in joint "${top.name}", found ${s.found()}`);
  }
}

/**
 * ROOT or JOINT: name, {, OFFSET, optional CHANNELS. Pushes the joint on `open`.
 * Returns true if it read one token past the joint's header (when CHANNELS is absent).
 */
function readNode(
  s: Scanner,
  specs: NodeSpec[],
  nameLines: Map<string, number>,
  open: OpenJoint[],
  parent: number,
  keyword: string,
): boolean {
  const line = s.tokLine;
  let name = s.restOfLine();
  let braceSeen = false;
  // "JOINT Hips {" on one line: the brace is not part of the name.
  if (name.endsWith('{')) {
    name = name.slice(0, -1).trimEnd();
    braceSeen = true;
  }
  if (name.length === 0) throw s.errorAtToken(`expected a joint name after ${keyword}, found end of line`);
  if (/[{}]/.test(name)) throw s.errorAtToken(`a joint name cannot contain a brace, found "${name}"`);
  const previous = nameLines.get(name);
  if (previous !== undefined)
    throw s.errorAtToken(`joint name "${name}" is already used at line ${previous}: every joint needs its own name`);
  nameLines.set(name, line);
  if (!braceSeen) expectBrace(s, `${keyword} ${name}`);
  const offset = readOffset(s, name);
  const index = specs.length;
  const spec: NodeSpec = { name, parent, offset, channels: [], endSite: false };
  specs.push(spec);
  open.push({ index, name, line });
  s.next();
  if (!s.tokenIs('CHANNELS')) return true;
  readChannels(s, spec.channels);
  return false;
}

/** End Site { OFFSET x y z } — a named point, closed right after its OFFSET. */
function readEndSite(s: Scanner, specs: NodeSpec[], parent: number): void {
  if (!s.nextOnLine() || !s.tokenIs('SITE')) throw s.errorAtToken(`expected Site after End, found ${s.found()}`);
  const rest = s.restOfLine();
  if (rest !== '' && rest !== '{') throw s.errorAtToken(`expected { after End Site, found ${s.found()}`);
  if (rest === '') expectBrace(s, 'End Site');
  const offset = readOffset(s, `End Site of "${specs[parent].name}"`);
  specs.push({ parent, offset, channels: [], endSite: true });
  s.next();
  if (!s.tokenIs('}'))
    throw s.errorAtToken(`expected } to close the End Site (an End Site holds only an OFFSET), found ${s.found()}`);
}

function expectBrace(s: Scanner, after: string): void {
  s.next();
  if (!s.tokenIs('{')) throw s.errorAtToken(`expected { after ${after}, found ${s.found()}`);
}

/** OFFSET x y z, all on one line. */
function readOffset(s: Scanner, owner: string): [number, number, number] {
  s.next();
  if (!s.tokenIs('OFFSET')) throw s.errorAtToken(`expected OFFSET in "${owner}", found ${s.found()}`);
  const offset: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < 3; k++) {
    if (!s.nextOnLine()) throw s.errorAtToken(`OFFSET needs 3 numbers, found ${k}`);
    offset[k] = s.expectFiniteNumber('an OFFSET number');
    if (!isCoordinate(offset[k])) throw s.errorAtToken(`an OFFSET number: ${coordinateProblem(s.found())}`);
  }
  if (s.nextOnLine()) throw s.errorAtToken(`OFFSET has more than 3 numbers: expected end of line, found ${s.found()}`);
  return offset;
}

/** CHANNELS n name1 … name_n, all on one line. */
function readChannels(s: Scanner, out: ChannelName[]): void {
  if (!s.nextOnLine()) throw s.errorAtToken('expected the number of channels after CHANNELS, found end of line');
  const n = s.tokenNumber();
  if (!Number.isSafeInteger(n) || n < 0)
    throw s.errorAtToken(`expected the number of channels (a whole number ≥ 0) after CHANNELS, found ${s.found()}`);
  for (let j = 0; j < n; j++) {
    if (!s.nextOnLine()) throw s.errorAtToken(`expected ${n} channel names after CHANNELS ${n}, found ${j}`);
    const c = channelFromName(s.token());
    if (!c) throw s.errorAtToken(`unknown channel ${s.found()}: expected ${CHANNEL_LIST}`);
    out.push(c);
  }
  if (s.nextOnLine())
    throw s.errorAtToken(`CHANNELS ${n} lists more than ${n} channel names: expected end of line, found ${s.found()}`);
}

/**
 * The current token is a "Key:" of the MOTION section (checked by the caller), or
 * "Key:value" with no space. Leaves the value as the current token.
 */
function readHeaderValue(s: Scanner, upperKey: string, what: string): void {
  if (s.tokenIs(upperKey)) {
    if (!s.nextOnLine()) throw s.errorAtToken(`expected ${what}, found end of line`);
  } else {
    s.tokStart += upperKey.length;
    s.tokColumn += upperKey.length;
  }
}

function readMotion(s: Scanner, specs: NodeSpec[]): { motion: Float64Array; frameCount: number; frameTime: number } {
  s.next();
  if (!s.tokenIs('FRAMES:') && !s.token().toUpperCase().startsWith('FRAMES:'))
    throw s.errorAtToken(`expected Frames: after MOTION, found ${s.found()}`);
  const framesLine = s.tokLine;
  readHeaderValue(s, 'FRAMES:', 'the number of frames after Frames:');
  const frameCount = s.tokenNumber();
  if (!Number.isSafeInteger(frameCount) || frameCount < 0)
    throw s.errorAtToken(`expected the number of frames (a whole number ≥ 0), found ${s.found()}`);
  const countLine = s.tokLine,
    countColumn = s.tokColumn;
  if (s.nextOnLine()) throw s.errorAtToken(`expected end of line after Frames: ${frameCount}, found ${s.found()}`);

  s.next();
  if (!s.tokenIs('FRAME')) throw s.errorAtToken(`expected Frame Time: after Frames:, found ${s.found()}`);
  if (!s.nextOnLine() || !(s.tokenIs('TIME:') || s.token().toUpperCase().startsWith('TIME:')))
    throw s.errorAtToken(`expected Time: after Frame, found ${s.found()}`);
  readHeaderValue(s, 'TIME:', 'the frame time after Frame Time:');
  const frameTime = s.tokenNumber();
  if (!(frameTime > 0) || !Number.isFinite(frameTime))
    throw s.errorAtToken(`expected the frame time (seconds, a number > 0), found ${s.found()}`);
  const timeProblem = frameTimeProblem(frameTime, s.found());
  if (timeProblem) throw s.errorAtToken(timeProblem);
  if (s.nextOnLine()) throw s.errorAtToken(`expected end of line after Frame Time: ${frameTime}, found ${s.found()}`);

  let C = 0;
  for (const spec of specs) C += spec.channels.length;
  const remaining = s.length - s.pos;
  // Never allocate for a lying frame count: C values need at least 2C − 1 characters
  // and a line break after them, so at most ⌊(remaining + 1) / 2C⌋ frames can follow.
  // Reading stops with "the file ends after k frames" long before that many are read.
  const capacity = C > 0 ? Math.min(frameCount, Math.floor((remaining + 1) / (2 * C))) : 0;
  if (C === 0 && frameCount > 0) {
    // With no channels each frame is an empty line; a count the file cannot hold is a lie.
    let room = 0;
    for (let p = s.pos; p < s.length; p++) if (s.text.charCodeAt(p) === 10) room++;
    if (frameCount > room) {
      throw new BvhParseError(
        `Frames: ${frameCount} cannot fit: the skeleton has no channels, so each frame is an empty line, and the file has room for ${room}`,
        countLine,
        countColumn,
      );
    }
  }
  const motion = new Float64Array(capacity * C);
  if (C > 0) readFrames(s, specs, motion, frameCount, C, framesLine);
  if (s.next()) {
    const extra = Number.isFinite(s.tokenNumber()) ? 'more frame data' : s.found();
    throw s.errorAtToken(
      `expected end of file after ${frameCount} frames (Frames: ${frameCount} at line ${framesLine}), found ${extra}`,
    );
  }
  return { motion, frameCount, frameTime };
}

/**
 * The frame lines: exactly C finite numbers on each, position channels within
 * ±MAX_COORDINATE. Blank lines between frames are skipped.
 */
function readFrames(
  s: Scanner,
  specs: NodeSpec[],
  motion: Float64Array,
  N: number,
  C: number,
  framesLine: number,
): void {
  const positions = positionColumns(specs);
  for (let f = 0; f < N; f++) {
    if (!s.skipSpace()) {
      throw s.errorHere(
        `the file ends after ${f} frame${f === 1 ? '' : 's'}, expected ${N} (Frames: ${N} at line ${framesLine})`,
      );
    }
    const line = s.line,
      start = s.pos;
    // f < capacity whenever this frame can be complete; a write past the end is a no-op.
    const count = s.readNumberLine(motion, f * C, C);
    if (count < 0) {
      const k = -count - 1;
      const where = `frame ${f}, value ${k + 1}${k < C ? ` (${channelLabel(specs, k)})` : ''}`;
      if (Number.isNaN(s.tokenNumber()) && !s.tokenIs('NAN'))
        throw s.errorAtToken(`${where}: expected a number, found ${s.found()}`);
      throw s.errorAtToken(`${where}: ${s.found()} is not a finite number`);
    }
    if (count !== C) throw new BvhParseError(`frame ${f} has ${count} values, expected ${C}`, line, 1);
    const base = f * C;
    for (let j = 0; j < positions.length; j++) {
      const k = positions[j];
      if (isCoordinate(motion[base + k])) continue;
      s.tokenAt(start, k);
      throw s.errorAtToken(`frame ${f}, value ${k + 1} (${channelLabel(specs, k)}): ${coordinateProblem(s.found())}`);
    }
  }
}

/** The columns of the position channels (file order), the ones bounded by MAX_COORDINATE. */
function positionColumns(specs: NodeSpec[]): Int32Array {
  const out: number[] = [];
  let c = 0;
  for (const spec of specs)
    for (const name of spec.channels) {
      if (name.endsWith('position')) out.push(c);
      c++;
    }
  return Int32Array.from(out);
}

/** "lHip.Xrotation" for channel c in file order (used only for error messages). */
function channelLabel(specs: NodeSpec[], c: number): string {
  for (const spec of specs) {
    if (c < spec.channels.length) return `${spec.name}.${spec.channels[c]}`;
    c -= spec.channels.length;
  }
  return `channel ${c}`;
}
