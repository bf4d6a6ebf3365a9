/**
 * File-system errors in words: the CLI reports a failed read or write as one line that
 * names the file and the reason, never as an internal error.
 */

const REASONS: Record<string, string> = {
  ENOENT: 'no such file or folder',
  ENOTDIR: 'a folder on the path is not a folder',
  EISDIR: 'this is a directory, not a file',
  EACCES: 'permission denied',
  EPERM: 'operation not permitted',
  ELOOP: 'too many symbolic links',
  ENAMETOOLONG: 'the path is too long',
  ENOSPC: 'no space left on the device',
  EDQUOT: 'the disk quota is exceeded',
  EFBIG: 'the file is too large for the file system',
  EROFS: 'the file system is read-only',
  EIO: 'an input/output error on the device',
  EPIPE: 'the pipe was closed by its reader',
  EMFILE: 'too many open files',
  ENFILE: 'too many open files in the system',
  ENXIO: 'no such device',
  ENODEV: 'no such device',
  EBUSY: 'the file is busy',
  ETXTBSY: 'the file is busy',
  EAGAIN: 'the file is not ready (non-blocking)',
  EINVAL: 'the file does not support this operation',
  ERR_STRING_TOO_LONG: 'the file is larger than the longest text the reader can hold',
};

/** Whether `err` is an error from the file system (it has an errno-style code). */
export function isFsError(err: unknown): err is NodeJS.ErrnoException {
  return err instanceof Error && typeof (err as NodeJS.ErrnoException).code === 'string';
}

/** The reason of a file-system error, e.g. "no space left on the device (ENOSPC)". */
export function fsReason(err: unknown): string {
  const code = isFsError(err) ? err.code! : undefined;
  if (code === undefined) return `cannot use the file: ${(err as Error)?.message ?? String(err)}`;
  return `${REASONS[code] ?? 'the file system refused'} (${code})`;
}
