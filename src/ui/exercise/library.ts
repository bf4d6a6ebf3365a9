/**
 * The exercises bundled with the page: every lessons/exercises/<id>/ file (exercise.md,
 * starter.js, reference.js, mistakes/*.js) and the data files in lessons/exercises/data/ are
 * read at build time as text (import.meta.glob with ?raw), and each exercise.md is parsed with
 * the parser the CLI's `lesson check` uses; each exercise.zh.md gives its words in Chinese. The
 * grader's definitions come from the catalog; an exercise is listed when it has both.
 */
import './zod-jitless';
import { parseExerciseText, type ExerciseContent } from '../../exercises/content';
import { EXERCISES } from '../../exercises/catalog';
import type { ExerciseDefinition } from '../../exercises/exercise';
import { language, type Language } from '../../i18n';
import { TRANSLATED } from '../../lessons/languages';
import { readExerciseWords, type ExerciseWords } from '../../exercises/content';

const files = import.meta.glob<string>('/lessons/exercises/**/*.{md,js,bvh}', {
  query: '?raw',
  import: 'default',
  eager: true,
});

const PREFIX = '/lessons/exercises/';

export interface PageExercise {
  readonly def: ExerciseDefinition;
  /** Undefined when exercise.md is missing or broken (then `faults` says why). */
  readonly content?: ExerciseContent;
  readonly faults: readonly string[];
  /** The words in each other language whose exercise.<lang>.md reads (English is `content`). */
  readonly translations: Readonly<Partial<Record<Language, ExerciseWords>>>;
  /** Why a translation could not be read ("file:line: message"); the page then shows the English. */
  readonly translationFaults: readonly string[];
  readonly starter: string;
  /** The text of each data file the fixed cases read, by name. */
  readonly data: Readonly<Record<string, string>>;
}

/** The text of lessons/exercises/<path>, or undefined. */
export function exerciseFile(path: string): string | undefined {
  return files[PREFIX + path];
}

let cache: PageExercise[] | undefined;

/** Every exercise of the catalog, in its order, with its words, starter and data. */
export function pageExercises(): readonly PageExercise[] {
  cache ??= EXERCISES.map((def) => {
    const md = exerciseFile(`${def.id}/exercise.md`);
    const parsed =
      md === undefined ? { faults: [`lessons/exercises/${def.id}/exercise.md is missing`] } : parseExerciseText(md);
    const data: Record<string, string> = {};
    for (const name of def.dataFiles ?? []) {
      const text = exerciseFile(`data/${name}`);
      if (text !== undefined) data[name] = text;
    }
    const translations: Partial<Record<Language, ExerciseWords>> = {};
    const translationFaults: string[] = [];
    for (const lang of TRANSLATED) {
      const file = `${def.id}/exercise.${lang}.md`;
      const text = exerciseFile(file);
      if (text === undefined) continue;
      try {
        translations[lang] = readExerciseWords(text, PREFIX.slice(1) + file);
      } catch (err) {
        translationFaults.push((err as Error).message);
      }
    }
    return {
      def,
      content: parsed.content,
      translations,
      translationFaults,
      faults: parsed.faults.map((f) => `lessons/exercises/${def.id}/exercise.md:${f}`),
      starter: exerciseFile(`${def.id}/starter.js`) ?? `${def.signature} {\n  // Your code here.\n}\n`,
      data,
    };
  });
  return cache;
}

export function pageExercise(id: string): PageExercise | undefined {
  return pageExercises().find((e) => e.def.id === id);
}

/**
 * The title, statement and hints in the page's language: the translation when there is one,
 * else the English; undefined when exercise.md itself cannot be read.
 */
export function exerciseWords(ex: PageExercise): ExerciseWords | undefined {
  const c = ex.content;
  if (!c) return undefined;
  return ex.translations[language()] ?? { title: c.title, statement: c.statement, hints: [...c.hints] };
}

/** The link of an exercise's page. */
export const exerciseHref = (id: string): string => `#/exercise/${encodeURIComponent(id)}`;
