/**
 * The languages Kinelab's lessons and exercises are written in. English is the source:
 * a lesson file holds its steps (scene, state, expect, predict answers) once, with the
 * English words; each other language has only the words, in lessons/<language>/ beside it
 * (translation.ts reads them), checked against the source by `lesson check`.
 */
export const LANGUAGES = ['en', 'zh'] as const;
export type Language = (typeof LANGUAGES)[number];

export const SOURCE_LANGUAGE: Language = 'en';
/** The languages other than the source, each a folder of lessons/. */
export const TRANSLATED: readonly Exclude<Language, 'en'>[] = ['zh'];

export const LANGUAGE_NAMES: Readonly<Record<Language, string>> = { en: 'English', zh: '中文' };

export function isLanguage(s: string): s is Language {
  return (LANGUAGES as readonly string[]).includes(s);
}

/** lessons/07-ccd.md → lessons/zh/07-ccd.md: where a lesson's words in `language` are kept. */
export function translationPath(file: string, language: Exclude<Language, 'en'>): string {
  const slash = file.lastIndexOf('/');
  return `${file.slice(0, slash + 1)}${language}/${file.slice(slash + 1)}`;
}
