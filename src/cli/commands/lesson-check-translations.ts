/**
 * `lesson check` for a lesson's words in the other languages: a folder of lessons that
 * has a lessons/<language>/ folder is written in that language too, so every lesson in it
 * needs its file there (languages.ts), whose words readTranslation checks against the
 * source, and whose narration must typeset like the source's.
 */
import { existsSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { type Lesson, type LessonIssue } from '../../lessons';
import { TRANSLATED, translationPath, type Language } from '../../lessons/languages';
import { readTranslation, type LessonTexts } from '../../lessons/translation';
import { MAX_LESSON_MATH_CHARS, lessonTooLargeMessage, MAX_LESSON_BYTES } from '../../lessons/limits';
import { inspectNarration } from '../../explain/markdown';
import { hardLinkedMessage } from '../../lessons/bvh-path';
import { readRegularFile, realPathInside, type ReadRules } from './lesson-check-files';

const RULES: ReadRules = {
  maxBytes: MAX_LESSON_BYTES,
  tooLarge: lessonTooLargeMessage,
  notRegular: (kind) => `this is ${kind}, not a regular file: a lesson's words are a Markdown file`,
  hardLinked: (links) => hardLinkedMessage('', links, "a lesson's words"),
};

/** The languages a lesson folder is written in besides the source: those with a folder in it. */
export function folderLanguages(lessonFile: string): Exclude<Language, 'en'>[] {
  const folder = dirname(lessonFile);
  return TRANSLATED.filter((l) => {
    const dir = join(folder, l);
    return existsSync(dir) && statSync(dir).isDirectory();
  });
}

/** Checks the lesson's words in every language of its folder; returns the words that read. */
export function checkTranslations(source: Lesson, issues: LessonIssue[]): LessonTexts[] {
  const out: LessonTexts[] = [];
  for (const language of folderLanguages(source.file)) {
    const file = translationPath(source.file, language);
    if (!existsSync(file)) {
      issues.push({
        file: source.file,
        line: 1,
        path: [],
        message: `no ${language} words for this lesson: ${file} is missing (lessons/README.md, "Languages")`,
      });
      continue;
    }
    let text: string;
    try {
      text = readRegularFile(realPathInside(dirname(file), file, ''), '', RULES);
    } catch (err) {
      issues.push({ file, line: 1, path: [], message: (err as Error).message });
      continue;
    }
    const result = readTranslation(text, file, source, language);
    issues.push(...result.issues);
    if (!result.texts) continue;
    const budget = { left: MAX_LESSON_MATH_CHARS };
    for (const words of result.texts.steps.values()) {
      if (!words.narration.text) continue;
      const report = inspectNarration(words.narration.text, budget);
      for (const p of report.problems)
        issues.push({ file, line: words.narration.line + p.line, path: ['narration'], message: p.message });
    }
    out.push(result.texts);
  }
  return out;
}
