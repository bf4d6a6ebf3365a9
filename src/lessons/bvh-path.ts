/**
 * Where a lesson's `scene.bvh.file` may point: a `.bvh` file in the lesson's folder or
 * below it, named by a relative path. The CLI (files on disk) and the page (files
 * bundled from lessons/) both resolve the field here, so they refuse the same paths
 * with the same words. What only a file system can tell (a symbolic link that leads
 * out, a device or FIFO, the size on disk) the CLI checks after this, with the
 * messages below.
 */

/** The largest BVH file a lesson may load: 16 MiB, a hundred times the lab's 60 fps walk. */
export const MAX_LESSON_BVH_BYTES = 16 * 1024 * 1024;

const SCHEME_OR_DRIVE = /^[A-Za-z][A-Za-z0-9+.-]*:/;
// eslint-disable-next-line no-control-regex -- control characters are what this refuses
const CONTROL = /[\u0000-\u001f\u007f]/;

/**
 * The file's path relative to the lesson's folder, with `/` between folders and no `.`
 * segments ("walk.bvh", "clips/walk.bvh"). Throws an Error whose message says what is
 * wrong with the path; the path is only ever named, never read.
 */
export function lessonBvhPath(file: string): string {
  if (CONTROL.test(file)) throw new Error('the path contains a control character');
  if (SCHEME_OR_DRIVE.test(file)) {
    throw new Error(`"${file}" is a URL or a drive: give a path relative to the lesson, e.g. walk.bvh`);
  }
  if (file.startsWith('/') || file.startsWith('\\')) {
    throw new Error(`"${file}" is an absolute path: give a path relative to the lesson, e.g. walk.bvh`);
  }
  if (file.includes('\\')) throw new Error(`"${file}": write / between folders, not \\`);
  const parts = file.split('/').filter((seg) => seg !== '' && seg !== '.');
  if (parts.includes('..')) {
    throw new Error(`"${file}" leaves the lesson's folder (..): a lesson's BVH files live in its folder or below it`);
  }
  if (parts.length === 0 || !parts[parts.length - 1].endsWith('.bvh')) {
    throw new Error(`"${file}" is not a .bvh file: a lesson loads only BVH files, named *.bvh`);
  }
  return parts.join('/');
}

/** The message for a path that resolves (through a symbolic link) to a place outside the lesson's folder. */
export function leavesFolderMessage(shown: string): string {
  return (
    `${shown} leads out of the lesson's folder (a symbolic link): ` +
    "a lesson's BVH files live in its folder or below it"
  );
}

/** The message for a path that names something other than a regular file. */
export function notRegularMessage(shown: string, kind: string): string {
  return `${shown} is ${kind}, not a regular file: a lesson loads only BVH files`;
}

/** The message for a file over MAX_LESSON_BVH_BYTES (its size, when known). */
export function bvhTooLargeMessage(shown: string, bytes?: number): string {
  const size = bytes === undefined ? 'larger than' : `${bytes} bytes, over`;
  return `${shown} is ${size} the limit of ${MAX_LESSON_BVH_BYTES} bytes (16 MiB) for a lesson's BVH file`;
}

/** The message for a file with more than one hard link (`what`: "a lesson's BVH file", "a lesson"). */
export function hardLinkedMessage(shown: string, links: number, what: string): string {
  return (
    `${shown === '' ? 'the file' : shown} has ${links} hard links: refused for ${what}, because a hard link ` +
    "cannot be told from the file it shares its bytes with, which may lie outside the lesson's folder; copy the file instead"
  );
}
