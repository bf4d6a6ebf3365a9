/**
 * The message catalogues: one per language, each a tree of areas (one file per area in
 * en/ and zh/). English defines the shape; every other catalogue is typed as `Messages`,
 * so a key missing from it, or one it has and English has not, is a type error. A
 * message with values is a function of them, so each language orders its own words.
 */
import { en } from './en';
import type { Language } from '../lessons/languages';

export type Messages = typeof en;

/**
 * English is in the page's first script (it is the fallback); another language is a chunk of
 * its own, fetched when it is chosen (loadCatalogue), so a reader downloads only the words
 * they read besides English.
 */
const catalogues: Partial<Record<Language, Messages>> = { en };
const loaders: Readonly<Record<Exclude<Language, 'en'>, () => Promise<Messages>>> = {
  zh: () => import('./zh').then((m) => m.zh),
};

/** Fetches `language`'s catalogue once; after it resolves, catalogue(language) is that language's. */
export async function loadCatalogue(language: Language): Promise<void> {
  if (language === 'en' || catalogues[language]) return;
  catalogues[language] = await loaders[language]();
}

/** A catalogue loaded (or registered) before: the language's words, English until then. */
export function registerCatalogue(language: Language, messages: Messages): void {
  catalogues[language] = messages;
}

export function catalogue(language: Language): Messages {
  return catalogues[language] ?? en;
}
