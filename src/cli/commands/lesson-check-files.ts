/**
 * Reading the files `kinelab lesson check` is given or led to, so that a lesson can make
 * it read nothing but lesson files: regular files only (a FIFO, /dev/stdin or /dev/zero
 * is refused by its type before it is opened), a size limit checked before reading and
 * again while reading, and BVH files only inside the lesson's folder after every symbolic
 * link is followed. A file with more than one hard link is refused too: a hard link is
 * the file it links to, wherever that lies, and nothing on the link tells where the other
 * names are. A refused file is named in the message, never quoted.
 */
import { closeSync, constants, fstatSync, openSync, readSync, realpathSync, statSync, type Stats } from 'node:fs';
import { isAbsolute, relative, sep } from 'node:path';
import { leavesFolderMessage } from '../../lessons/bvh-path';

export interface ReadRules {
  readonly maxBytes: number;
  /** The refusal for a file over maxBytes (its size when the file system gives it). */
  tooLarge(bytes?: number): string;
  /** The refusal for a directory, device, FIFO or socket (`kind` says which). */
  notRegular(kind: string): string;
  /** The refusal for a file with `links` > 1 hard links. */
  hardLinked(links: number): string;
}

/** What a file that is not a regular one is, for a message. */
function kindOf(st: Stats): string {
  if (st.isDirectory()) return 'a directory';
  if (st.isFIFO()) return 'a FIFO (named pipe)';
  if (st.isCharacterDevice()) return 'a character device';
  if (st.isBlockDevice()) return 'a block device';
  if (st.isSocket()) return 'a socket';
  return 'not a file';
}

/** Why a path cannot be opened; `shown` is empty when the message is about the file it is reported against. */
function errnoMessage(err: unknown, shown: string): string {
  const code = (err as NodeJS.ErrnoException).code;
  const name = shown === '' ? '' : ` ${shown}`;
  if (code === 'ENOENT' || code === 'ENOTDIR') return `no such file${name}`;
  if (code === 'ELOOP') return `too many symbolic links${name === '' ? '' : ` in${name}`}`;
  if (code === 'EACCES' || code === 'EPERM') return `permission denied${name === '' ? '' : ` to read${name}`}`;
  return `cannot read${name === '' ? ' the file' : name} (${code ?? 'unknown error'})`;
}

// Read in slices so that a file that grows past the limit after its stat is still cut off.
const SLICE = 64 * 1024;

/**
 * The text of a regular file of at most `rules.maxBytes` bytes. Throws an Error naming
 * `shown` (the path as the user should see it, or '' for the file an issue is already
 * reported against) when the file is missing, of another type or too large; the file's
 * bytes never appear in a message.
 */
export function readRegularFile(path: string, shown: string, rules: ReadRules): string {
  let st: Stats;
  try {
    st = statSync(path);
  } catch (err) {
    throw new Error(errnoMessage(err, shown), { cause: err });
  }
  if (!st.isFile()) throw new Error(rules.notRegular(kindOf(st)));
  // A hard link cannot be told from the file it shares its bytes with, which may lie outside the folder.
  if (st.nlink > 1) throw new Error(rules.hardLinked(st.nlink));
  if (st.size > rules.maxBytes) throw new Error(rules.tooLarge(st.size));
  let fd: number;
  try {
    // O_NONBLOCK: if the path became a FIFO since the stat, open returns instead of waiting for a writer.
    fd = openSync(path, constants.O_RDONLY | (constants.O_NONBLOCK ?? 0));
  } catch (err) {
    throw new Error(errnoMessage(err, shown), { cause: err });
  }
  try {
    const opened = fstatSync(fd);
    if (!opened.isFile()) throw new Error(rules.notRegular(kindOf(opened)));
    if (opened.nlink > 1) throw new Error(rules.hardLinked(opened.nlink));
    const chunks: Buffer[] = [];
    let total = 0;
    for (;;) {
      const chunk = Buffer.allocUnsafe(SLICE);
      const n = readSync(fd, chunk, 0, SLICE, null);
      if (n === 0) break;
      total += n;
      if (total > rules.maxBytes) throw new Error(rules.tooLarge());
      chunks.push(n === SLICE ? chunk : chunk.subarray(0, n));
    }
    return Buffer.concat(chunks, total).toString('utf8');
  } finally {
    closeSync(fd);
  }
}

/**
 * The real path of `path` if it lies inside the real path of `folder` (every symbolic
 * link followed on both); otherwise an Error saying it leads out.
 */
export function realPathInside(
  folder: string,
  path: string,
  shown: string,
  leaves: (shown: string) => string = leavesFolderMessage,
): string {
  let root: string;
  let real: string;
  try {
    root = realpathSync(folder);
    real = realpathSync(path);
  } catch (err) {
    throw new Error(errnoMessage(err, shown), { cause: err });
  }
  const rel = relative(root, real);
  if (rel === '' || rel === '..' || rel.startsWith(`..${sep}`) || isAbsolute(rel)) {
    throw new Error(leaves(shown));
  }
  return real;
}
