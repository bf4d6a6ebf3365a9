/**
 * The lessons bundled with the page: every lessons/*.md (but the README) is read at
 * build time as text (import.meta.glob with ?raw) and parsed here, in the page, with
 * the same parser the CLI's `lesson check` uses. A lesson whose front matter is broken
 * still has an entry (its id taken from the file name), so its link shows the error
 * while the other lessons keep working.
 *
 * Each lesson's words in another language (lessons/zh/*.md) are read the same way and
 * put over the source's steps (localize.ts): the library of a language holds the lessons
 * in that language, a step whose words are at fault in the source's words, and the faults
 * of the words among the lesson's own.
 *
 * In `npm run dev` an edited lesson file re-runs this module (Vite HMR); the new
 * library is announced with a `kinelab:lessons` event so an open lesson view can
 * re-render the same step in place instead of reloading the page.
 */
import { formatIssue, parseLesson, sortIssues, type Lesson, type LessonIssue } from '../../lessons';
import { language as currentLanguage, t, type Language } from '../../i18n';
import { localizeEntry, type Translations } from './localize';

const sources = import.meta.glob<string>('/lessons/*.md', { query: '?raw', import: 'default', eager: true });
const zhSources = import.meta.glob<string>('/lessons/zh/*.md', { query: '?raw', import: 'default', eager: true });

export interface LessonEntry {
  /** The link id: the lesson's own id, or for a broken lesson its file name without the order prefix. */
  readonly id: string;
  /** The path shown in errors, as the CLI prints it: lessons/07-ccd.md. */
  readonly file: string;
  readonly text: string;
  /** Undefined when the front matter is broken. In a translated library, the lesson in that language. */
  readonly lesson?: Lesson;
  /** Parse and resolve faults, in file order (then the faults of the words in the library's language). */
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

function libraryOf(entries: LessonEntry[]): LessonLibrary {
  return {
    entries,
    find: (id) => entries.find((e) => e.id === id) ?? entries.find((e) => idFromFile(e.file) === id),
  };
}

/**
 * Parses lesson texts by file path; `translations` (lessons/zh/… → text) gives the words of
 * `language`, put over the sources. Exported for the tests of broken and translated lessons.
 */
export function buildLibrary(
  files: Readonly<Record<string, string>>,
  translations: Translations = {},
  language: Language = 'en',
): LessonLibrary {
  const source = sourceLibrary(files);
  return language === 'en' ? source : translatedLibrary(source, translations, language);
}

function sourceLibrary(files: Readonly<Record<string, string>>): LessonLibrary {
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
  return libraryOf(entries);
}

/** The source's lessons in `language`: its parsed entries with the words laid over them, not parsed again. */
function translatedLibrary(source: LessonLibrary, translations: Translations, language: Language): LessonLibrary {
  return libraryOf(source.entries.map((entry) => localizeEntry(entry, translations, language)));
}

const libraries = new Map<Language, LessonLibrary>();
/** After a hot update: the new module's libraries (its files are the edited ones). */
let updated: ((language: Language) => LessonLibrary) | null = null;

/** The lessons in `language` (the page's by default), built on first use. */
export function lessonLibrary(language: Language = currentLanguage()): LessonLibrary {
  if (updated) return updated(language);
  let lib = libraries.get(language);
  if (!lib) {
    lib =
      language === 'en'
        ? sourceLibrary(sources)
        : translatedLibrary(lessonLibrary('en'), language === 'zh' ? zhSources : {}, language);
    libraries.set(language, lib);
  }
  return lib;
}

/** The first faults of an entry as `file:line: field: message` lines. */
export function issueLines(entry: LessonEntry, max = 12): string[] {
  const lines = entry.issues.slice(0, max).map(formatIssue);
  if (entry.issues.length > max) lines.push(t().lesson.moreFaults(String(entry.issues.length - max)));
  return lines;
}

export const LESSONS_UPDATED = 'kinelab:lessons';

if (import.meta.hot) {
  import.meta.hot.accept((mod) => {
    if (!mod) return;
    const next = mod as unknown as { lessonLibrary(language?: Language): LessonLibrary };
    updated = (language) => next.lessonLibrary(language);
    window.dispatchEvent(new CustomEvent(LESSONS_UPDATED));
  });
}
