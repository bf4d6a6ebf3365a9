/**
 * Reading the files named on the command line (`bvh info FILE`, `fk FILE`, `solve FILE`,
 * `--targets FILE`): a regular file or a pipe (`--targets <(…)`, `/dev/stdin` fed by a
 * pipe), nothing else. A directory, a device (/dev/zero, a terminal) or a socket is
 * refused by its type before any byte is read; a file over MAX_INPUT_BYTES is refused
 * before reading (its size) and while reading (a pipe, or a file that grows), so that no
 * input can make the CLI hold more than the reader can. Every failure is an InputError
 * naming the file; the file's bytes never appear in the message.
 */
import { closeSync, fstatSync, openSync, readSync, statSync, type Stats } from 'node:fs';
import { InputError } from './errors';
import { fsReason } from './fs-errors';

/**
 * The largest input file: 512 MiB less 24 bytes, the longest string V8 can make
 * (buffer.constants.MAX_STRING_LENGTH in Node 20), which the BVH reader needs the text
 * in. A 60 fps clip of a 60-joint body is about 3 kB a frame, so this is 48 hours of motion.
 */
export const MAX_INPUT_BYTES = 536_870_888;

/** How --help and the README state MAX_INPUT_BYTES. */
export const MAX_INPUT_TEXT = '512 MiB';

/** What a path that is neither a regular file nor a pipe is, for a message. */
function kindOf(st: Stats): string | undefined {
  if (st.isFile() || st.isFIFO()) return undefined;
  if (st.isDirectory()) return 'a directory';
  if (st.isCharacterDevice()) return 'a character device';
  if (st.isBlockDevice()) return 'a block device';
  if (st.isSocket()) return 'a socket';
  return 'not a regular file';
}

export interface ReadInputOptions {
  /** The largest input, in bytes (default MAX_INPUT_BYTES, which no caller may exceed). */
  readonly maxBytes?: number;
  /** The longest line, in bytes: a longer one is refused at its line (a stream with no line break ends there). */
  readonly maxLineBytes?: number;
  /** Says what a line is, for the message about a line over maxLineBytes (e.g. "a line of --targets"). */
  readonly lineNoun?: string;
}

const tooLarge = (file: string, max: number, bytes?: number): InputError => new InputError(
  `${bytes === undefined ? 'larger than' : `${bytes} bytes, over`} the limit of ${max} bytes`
  + `${max === MAX_INPUT_BYTES ? ` (${MAX_INPUT_TEXT}, the longest text the reader can hold)` : ''} for an input file`, file,
);

// Read in slices so that a pipe or a growing file is cut off at the limit, not after it.
const SLICE = 1 << 20;

/** The text (UTF-8) of a regular file or a pipe at `file`; an InputError naming the file for anything else. */
export function readInputFile(file: string, options: ReadInputOptions = {}): string {
  let st: Stats;
  try {
    st = statSync(file);
  } catch (err) {
    throw new InputError(fsReason(err), file);
  }
  const kind = kindOf(st);
  if (kind !== undefined) throw new InputError(`this is ${kind}, not a file: give a regular file or a pipe`, file);
  const max = Math.min(options.maxBytes ?? MAX_INPUT_BYTES, MAX_INPUT_BYTES);
  if (st.isFile() && st.size > max) throw tooLarge(file, max, st.size);
  let fd: number;
  try {
    fd = openSync(file, 'r');
  } catch (err) {
    throw new InputError(fsReason(err), file);
  }
  try {
    // The path may have changed between the stat and the open: check what was opened.
    const opened = fstatSync(fd);
    const openedKind = kindOf(opened);
    if (openedKind !== undefined) throw new InputError(`this is ${openedKind}, not a file: give a regular file or a pipe`, file);
    return readAll(fd, file, max, options);
  } finally {
    closeSync(fd);
  }
}

function readAll(fd: number, file: string, max: number, options: ReadInputOptions): string {
  const maxLine = options.maxLineBytes ?? Infinity;
  const chunks: Buffer[] = [];
  let total = 0;
  let line = 1;
  let lineBytes = 0;
  for (;;) {
    const chunk = Buffer.allocUnsafe(SLICE);
    let n: number;
    try {
      n = readSync(fd, chunk, 0, SLICE, null);
    } catch (err) {
      throw new InputError(fsReason(err), file);
    }
    if (n === 0) break;
    total += n;
    if (total > max) throw tooLarge(file, max);
    if (maxLine !== Infinity) {
      for (let from = 0; ;) {
        const nl = chunk.indexOf(10, from);
        const end = nl < 0 || nl >= n ? n : nl;
        lineBytes += end - from;
        if (lineBytes > maxLine) {
          throw new InputError(
            `the line is longer than ${maxLine} bytes, the limit for ${options.lineNoun ?? 'a line'}`, file, line,
          );
        }
        if (end === n) break;
        line++;
        lineBytes = 0;
        from = end + 1;
      }
    }
    chunks.push(n === SLICE ? chunk : chunk.subarray(0, n));
  }
  return Buffer.concat(chunks, total).toString('utf8');
}
