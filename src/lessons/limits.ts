/**
 * The limits of a lesson file, stated once. Each bounds the work of checking a lesson
 * (in `kinelab lesson check` and in the page) far above what a real lesson needs; the
 * longest lesson in lessons/ is 16 KB. A file over a limit is refused with a message
 * that names the limit. lessons/README.md lists them.
 */

/** The largest lesson file: 256 KiB. */
export const MAX_LESSON_BYTES = 256 * 1024;

/** The message for a lesson file over MAX_LESSON_BYTES (its size, when known). */
export function lessonTooLargeMessage(bytes?: number): string {
  const size = bytes === undefined ? 'larger than' : `${bytes} bytes, over`;
  return `the file is ${size} the limit of ${MAX_LESSON_BYTES} bytes (256 KiB) for a lesson`;
}
