/**
 * The work of `kinelab lesson check`: parse every lesson, run every step headless and
 * collect the faults. Kept apart from lesson-check.ts because it pulls in the lesson
 * runner, KaTeX, markdown-it, zod and yaml, which `kinelab --help` and the other
 * commands should not have to load.
 */
import { dirname, relative, resolve } from 'node:path';
import { checkLesson, sortIssues, type BvhLoader, type LessonIssue } from '../../lessons';
import { lessonSolver } from '../../lessons/solvers';
import { inspectNarration } from '../../explain/markdown';
import { poseAtFrame, readBvh, type BvhClip } from '../../bvh';
import {
  bvhTooLargeMessage,
  hardLinkedMessage,
  lessonBvhPath,
  MAX_LESSON_BVH_BYTES,
  notRegularMessage,
} from '../../lessons/bvh-path';
import { lessonTooLargeMessage, MAX_LESSON_BYTES } from '../../lessons/limits';
import { readRegularFile, realPathInside, type ReadRules } from './lesson-check-files';
import { checkTranslations } from './lesson-check-translations';

export { formatIssue } from '../../lessons';

/**
 * Reads BVH scenes from files in the lesson's folder (lessonBvhPath says which paths
 * qualify), each file parsed once.
 */
function bvhLoaderFor(lessonFile: string, clips: Map<string, BvhClip>): BvhLoader {
  return (file) => {
    const folder = dirname(lessonFile);
    const path = resolve(folder, lessonBvhPath(file));
    const shown = relative(process.cwd(), path) || path;
    const real = realPathInside(folder, path, shown);
    let clip = clips.get(real);
    if (!clip) {
      const text = readRegularFile(real, shown, {
        maxBytes: MAX_LESSON_BVH_BYTES,
        tooLarge: (bytes) => bvhTooLargeMessage(shown, bytes),
        notRegular: (kind) => notRegularMessage(shown, kind),
        hardLinked: (links) => hardLinkedMessage(shown, links, "a lesson's BVH file"),
      });
      try {
        clip = readBvh(text);
      } catch (err) {
        throw new Error(`${file}: ${(err as Error).message}`, { cause: err });
      }
      clips.set(real, clip);
    }
    const c = clip;
    return {
      skeleton: c.skeleton,
      frameCount: c.frameCount,
      frameTime: c.frameTime,
      pose: (frame) => poseAtFrame(c, frame),
    };
  };
}

const LESSON_FILE_RULES: ReadRules = {
  maxBytes: MAX_LESSON_BYTES,
  tooLarge: lessonTooLargeMessage,
  notRegular: (kind) => `this is ${kind}, not a regular file: a lesson is a Markdown file`,
  hardLinked: (links) => hardLinkedMessage('', links, 'a lesson'),
};

/** The message for a lesson file that is a symbolic link to a place outside its folder. */
const lessonLeavesFolder = (): string =>
  'the file is a symbolic link out of its folder: ' +
  'a lesson is read only from its own folder (a link inside the folder is fine)';

export interface CheckSummary {
  readonly files: number;
  readonly steps: number;
  readonly issues: LessonIssue[];
  /** The ids of the lessons that parsed, for the exercises that name them. */
  readonly lessonIds: ReadonlySet<string>;
}

export function checkLessonFiles(files: readonly string[]): CheckSummary {
  const issues: LessonIssue[] = [];
  const ids = new Map<string, string>();
  const clips = new Map<string, BvhClip>();
  let steps = 0;
  for (const file of files) {
    let text: string;
    try {
      // Read through its real path, checked to lie in the folder the lesson is named in.
      const real = realPathInside(dirname(resolve(file)), file, '', lessonLeavesFolder);
      text = readRegularFile(real, '', LESSON_FILE_RULES);
    } catch (err) {
      issues.push({ file, line: 1, path: [], message: (err as Error).message });
      continue;
    }
    let result;
    try {
      result = checkLesson(text, file, { solvers: lessonSolver, loadBvh: bvhLoaderFor(file, clips), inspectNarration });
    } catch (err) {
      // A bug in a solver or the runner is reported against this file; the others still run.
      issues.push({ file, line: 1, path: [], message: `internal error while checking: ${(err as Error).message}` });
      continue;
    }
    issues.push(...result.issues);
    const lesson = result.lesson;
    if (!lesson) continue;
    steps += lesson.steps.length;
    checkTranslations(lesson, issues);
    const other = ids.get(lesson.meta.id);
    if (other)
      issues.push({
        file,
        line: idLine(text),
        path: ['id'],
        message: `lesson id "${lesson.meta.id}" is already used by ${other}`,
      });
    else ids.set(lesson.meta.id, file);
  }
  return { files: files.length, steps, issues: sortIssues(issues), lessonIds: new Set(ids.keys()) };
}

function idLine(text: string): number {
  const i = text.split(/\r\n|\r|\n/).findIndex((l) => /^id\s*:/.test(l));
  return i < 0 ? 1 : i + 1;
}
