/**
 * The message catalogues: one per language, each a tree of areas (one file per area in
 * en/ and zh/). English defines the shape; every other catalogue is typed as `Messages`,
 * so a key missing from it, or one it has and English has not, is a type error. A
 * message with values is a function of them, so each language orders its own words.
 */
import { en } from './en';
import { zh } from './zh';
import type { Language } from '../lessons/languages';

export type Messages = typeof en;

const catalogues: Readonly<Record<Language, Messages>> = { en, zh };

export function catalogue(language: Language): Messages {
  return catalogues[language];
}
