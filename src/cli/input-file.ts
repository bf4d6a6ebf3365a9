/**
 * Reading the files named on the command line (`bvh info FILE`, `fk FILE`, `solve FILE`,
 * `--targets FILE`): a regular file or a pipe (`--targets <(…)`, `/dev/stdin` fed by a
 * pipe), nothing else. A directory, a device (/dev/zero, a terminal) or a socket is
 * refused by its type before any byte is read; a file over MAX_INPUT_BYTES is refused
 * before reading (its size) and while reading (a pipe, or a file that grows), so that no
 * input can make the CLI hold more than the reader can. A pipe is opened without waiting
 * for a writer: a named pipe that no writer opens within PIPE_WRITER_WAIT_MS is refused
 * instead of blocking forever. Every failure is an InputError naming the file; the file's
 * bytes never appear in the message.
 */
import { closeSync, constants, fstatSync, openSync, readSync, statSync, type Stats } from 'node:fs';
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
  /** How long a pipe may go without a writer (default PIPE_WRITER_WAIT_MS). */
  readonly pipeWriterWaitMs?: number;
  /** Says what a line is, for the message about a line over maxLineBytes (e.g. "a line of --targets"). */
  readonly lineNoun?: string;
}

const tooLarge = (file: string, max: number, bytes?: number): InputError =>
  new InputError(
    `${bytes === undefined ? 'larger than' : `${bytes} bytes, over`} the limit of ${max} bytes` +
      `${max === MAX_INPUT_BYTES ? ` (${MAX_INPUT_TEXT}, the longest text the reader can hold)` : ''}` +
      ' for an input file',
    file,
  );

/** How long a pipe may go without a writer before it is refused: 10 s. */
export const PIPE_WRITER_WAIT_MS = 10_000;

const SLEEP = new Int32Array(new SharedArrayBuffer(4));
/** Blocks this thread for `ms` (the CLI reads synchronously; nothing else runs meanwhile). */
const sleep = (ms: number): void => void Atomics.wait(SLEEP, 0, 0, ms);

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
    // O_NONBLOCK: opening a named pipe returns at once instead of waiting for a writer.
    fd = openSync(file, st.isFIFO() ? constants.O_RDONLY | constants.O_NONBLOCK : constants.O_RDONLY);
  } catch (err) {
    throw new InputError(fsReason(err), file);
  }
  try {
    // The path may have changed between the stat and the open: check what was opened.
    const opened = fstatSync(fd);
    const openedKind = kindOf(opened);
    if (openedKind !== undefined) {
      throw new InputError(`this is ${openedKind}, not a file: give a regular file or a pipe`, file);
    }
    return readAll(fd, file, max, options, opened.isFIFO());
  } finally {
    closeSync(fd);
  }
}

/**
 * Reads `fd` to its end. A pipe opened without blocking reads 0 bytes both at its end and
 * while no writer has it open, and fails with EAGAIN while a writer has written nothing
 * yet: so it waits (sleeping, a few ms to 50 ms at a time) until a writer has shown up and
 * gone, or PIPE_WRITER_WAIT_MS has passed with none.
 */
function readAll(fd: number, file: string, max: number, options: ReadInputOptions, pipe: boolean): string {
  const maxLine = options.maxLineBytes ?? Infinity;
  const chunks: Buffer[] = [];
  let total = 0;
  let line = 1;
  let lineBytes = 0;
  let writerSeen = false;
  const wait = options.pipeWriterWaitMs ?? PIPE_WRITER_WAIT_MS;
  const start = Date.now();
  let nap = 1;
  for (;;) {
    const chunk = Buffer.allocUnsafe(SLICE);
    let n: number;
    try {
      n = readSync(fd, chunk, 0, SLICE, null);
    } catch (err) {
      if (!pipe || (err as NodeJS.ErrnoException).code !== 'EAGAIN') throw new InputError(fsReason(err), file);
      writerSeen = true;
      n = -1;
    }
    if (n === 0 && (!pipe || writerSeen)) break;
    if (n <= 0) {
      if (!writerSeen && Date.now() - start > wait) {
        throw new InputError(`a pipe that nothing wrote to in ${wait / 1000} s (no writer opened it)`, file);
      }
      sleep(nap);
      nap = Math.min(2 * nap, 50);
      continue;
    }
    writerSeen = true;
    nap = 1;
    total += n;
    if (total > max) throw tooLarge(file, max);
    if (maxLine !== Infinity) {
      for (let from = 0; ;) {
        const nl = chunk.indexOf(10, from);
        const end = nl < 0 || nl >= n ? n : nl;
        lineBytes += end - from;
        if (lineBytes > maxLine) {
          throw new InputError(
            `the line is longer than ${maxLine} bytes, the limit for ${options.lineNoun ?? 'a line'}`,
            file,
            line,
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
