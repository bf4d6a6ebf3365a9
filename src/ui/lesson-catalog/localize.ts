/**
 * A library entry in another language: the words of lessons/<language>/<file> over the
 * source's steps (localizeLesson). A step whose words are at fault keeps the source's
 * words; the faults of the words join the lesson's own, so they show where the source's
 * do (the lesson list, the last step's fault box, the page of a lesson that cannot be read).
 * A lesson without words in the language is shown in the source's.
 */
import { readTranslation, localizeLesson } from '../../lessons/translation';
import { translationPath, type Language } from '../../lessons/languages';
import { sortIssues } from '../../lessons';
import type { LessonEntry } from './library';

/** The words' texts by path, as import.meta.glob gives them: "/lessons/zh/07-ccd.md" → text. */
export type Translations = Readonly<Record<string, string>>;

export function localizeEntry(entry: LessonEntry, translations: Translations, language: Language): LessonEntry {
  const source = entry.lesson;
  if (language === 'en' || !source) return entry;
  const file = translationPath(entry.file, language);
  const text = translations[`/${file}`] ?? translations[file];
  if (text === undefined) return entry;
  let result: ReturnType<typeof readTranslation>;
  try {
    result = readTranslation(text, file, source, language);
  } catch (err) {
    // A fault in the reader must not take the lesson down: it stays in the source's words.
    const message = `internal error while reading the words: ${(err as Error).message}`;
    return { ...entry, issues: [...entry.issues, { file, line: 1, path: [], message }] };
  }
  const issues = [...entry.issues, ...sortIssues(result.issues)];
  if (!result.texts) return { ...entry, issues };
  return { ...entry, lesson: localizeLesson(source, result.texts), issues };
}
