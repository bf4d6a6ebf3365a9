/**
 * The lessons bundled with the page: every lessons/*.md (but the README) is read at
 * build time as text (import.meta.glob with ?raw) and parsed here, in the page, with
 * the same parser the CLI's `lesson check` uses. A lesson whose front matter is broken
 * still has an entry (its id taken from the file name), so its link shows the error
 * while the other lessons keep working.
 *
 * In `npm run dev` an edited lesson file re-runs this module (Vite HMR); the new
 * library is announced with a `kinelab:lessons` event so an open lesson view can
 * re-render the same step in place instead of reloading the page.
 */
import { formatIssue, parseLesson, sortIssues, type Lesson, type LessonIssue } from '../../lessons';

const sources = import.meta.glob<string>('/lessons/*.md', { query: '?raw', import: 'default', eager: true });

export interface LessonEntry {
  /** The link id: the lesson's own id, or for a broken lesson its file name without the order prefix. */
  readonly id: string;
  /** The path shown in errors, as the CLI prints it: lessons/07-ccd.md. */
  readonly file: string;
  readonly text: string;
  /** Undefined when the front matter is broken. */
  readonly lesson?: Lesson;
  /** Parse and resolve faults, in file order. */
  readonly issues: readonly LessonIssue[];
  /** Position in the list: the front matter's order, broken lessons last. */
  readonly order: number;
}

export interface LessonLibrary {
  readonly entries: readonly LessonEntry[];
  find(id: string): LessonEntry | undefined;
}

/** "lessons/07-ccd.md" → "ccd". */
export function idFromFile(file: string): string {
  const base = file.replace(/^.*\//, '').replace(/\.md$/i, '');
  return base.replace(/^\d+[-_]/, '').toLowerCase();
}

/** Parses lesson texts by file path; exported for the tests of broken lessons. */
export function buildLibrary(files: Readonly<Record<string, string>>): LessonLibrary {
  const entries: LessonEntry[] = [];
  for (const [path, text] of Object.entries(files)) {
    const file = path.replace(/^\//, '');
    if (/(^|\/)readme\.md$/i.test(file)) continue;
    let result: ReturnType<typeof parseLesson>;
    try {
      result = parseLesson(text, file);
    } catch (err) {
      // A parser bug must not take the other lessons down with it.
      result = {
        issues: [{ file, line: 1, path: [], message: `internal error while parsing: ${(err as Error).message}` }],
      };
    }
    const lesson = result.lesson;
    entries.push({
      id: lesson?.meta.id ?? idFromFile(file),
      file,
      text,
      lesson,
      issues: sortIssues(result.issues),
      order: lesson?.meta.order ?? Number.MAX_SAFE_INTEGER,
    });
  }
  entries.sort((a, b) => a.order - b.order || (a.file < b.file ? -1 : 1));
  return {
    entries,
    find: (id) => entries.find((e) => e.id === id) ?? entries.find((e) => idFromFile(e.file) === id),
  };
}

let library = buildLibrary(sources);

export function lessonLibrary(): LessonLibrary {
  return library;
}

/** The first faults of an entry as `file:line: field: message` lines. */
export function issueLines(entry: LessonEntry, max = 12): string[] {
  const lines = entry.issues.slice(0, max).map(formatIssue);
  if (entry.issues.length > max) lines.push(`… and ${entry.issues.length - max} more`);
  return lines;
}

export const LESSONS_UPDATED = 'kinelab:lessons';

if (import.meta.hot) {
  import.meta.hot.accept((mod) => {
    if (!mod) return;
    library = (mod as unknown as { lessonLibrary(): LessonLibrary }).lessonLibrary();
    window.dispatchEvent(new CustomEvent(LESSONS_UPDATED));
  });
}
