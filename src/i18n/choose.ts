/**
 * Which language the page speaks: a `lang` in the link wins (an instructor's link opens
 * in the language it was made in), then the reader's own choice from the switch (kept in
 * localStorage), then the browser's preferred languages, then English.
 */
import { isLanguage, type Language } from '../lessons/languages';

export interface LanguageInputs {
  /** `?lang=` from the link, if any. */
  readonly param?: string | null;
  /** The choice stored by the language switch, if any. */
  readonly stored?: string | null;
  /** navigator.languages, most preferred first. */
  readonly preferred?: readonly string[];
}

/** "zh", "zh-CN", "zh-Hans-CN", "ZH_tw" → zh; "en-GB" → en; anything else → undefined. */
export function languageOf(tag: string | null | undefined): Language | undefined {
  const base = tag?.trim().toLowerCase().split(/[-_]/)[0] ?? '';
  return isLanguage(base) ? base : undefined;
}

export function chooseLanguage(inputs: LanguageInputs): Language {
  return (
    languageOf(inputs.param) ??
    languageOf(inputs.stored) ??
    inputs.preferred?.map(languageOf).find((l) => l !== undefined) ??
    'en'
  );
}

/** The BCP 47 tag for `<html lang>`: screen readers and CJK font selection read it. */
export function htmlLang(language: Language): string {
  return language === 'zh' ? 'zh-CN' : 'en';
}
