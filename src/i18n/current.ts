/**
 * The page's language, chosen once at start (choose.ts) and changed by the switch in
 * the top bar. Views read their words through `t()` when they render; a change of
 * language remounts the view (app.ts), so nothing holds a word across a change.
 */
import type { Language } from '../lessons/languages';
import { chooseLanguage, htmlLang } from './choose';
import { catalogue, loadCatalogue, type Messages } from './messages';

/** The localStorage key of the reader's choice. */
export const LANGUAGE_KEY = 'kinelab:lang';

let current: Language = 'en';
let words: Messages = catalogue('en');

export function language(): Language {
  return current;
}

/** The current language's messages. */
export function t(): Messages {
  return words;
}

/** Sets the language for what renders next, and `<html lang>`. Does not store it (see rememberLanguage). */
export function useLanguage(language: Language): void {
  current = language;
  words = catalogue(language);
  if (typeof document !== 'undefined') document.documentElement.lang = htmlLang(language);
}

/** Keeps the reader's choice for their next visit; storage may be off (private windows), which is fine. */
export function rememberLanguage(language: Language): void {
  try {
    localStorage.setItem(LANGUAGE_KEY, language);
  } catch {
    /* the choice lasts for this page only */
  }
}

function storedLanguage(): string | null {
  try {
    return localStorage.getItem(LANGUAGE_KEY);
  } catch {
    return null;
  }
}

/**
 * Chooses the language from the link (`?lang=` before or inside the hash), the stored choice and the
 * browser, and fetches its words; the page starts once they are there.
 */
export async function startLanguage(): Promise<Language> {
  const hashQuery = location.hash.includes('?') ? location.hash.slice(location.hash.indexOf('?') + 1) : '';
  const param = new URLSearchParams(hashQuery).get('lang') ?? new URLSearchParams(location.search).get('lang');
  let chosen = chooseLanguage({ param, stored: storedLanguage(), preferred: navigator.languages ?? [] });
  try {
    await loadCatalogue(chosen);
  } catch {
    // Its words could not be fetched (offline): the page starts in English rather than not at all.
    chosen = 'en';
  }
  useLanguage(chosen);
  return chosen;
}
