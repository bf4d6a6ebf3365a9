/**
 * `kinelab lesson check [FILES|DIRS]`: validates lesson files and runs every step's
 * `expect` headless. Prints one `file:line: message` per fault on stderr and exits 1
 * if there is any, else prints a summary and exits 0. A broken lesson never stops
 * the others from being checked.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import type { Command, Io } from '../command';
import { UsageError } from '../errors';
import { checkLesson, formatIssue, sortIssues, type BvhLoader, type LessonIssue } from '../../lessons';
import { lessonSolver } from '../../lessons/solvers';
import { inspectNarration } from '../../ui/lesson/markdown';
import { poseAtFrame, readBvh, type BvhClip } from '../../bvh';

const USAGE = `[FILES|DIRS ...]
    Checks lesson files (every *.md of a directory except README.md; default: lessons).
    Exit 0 when every file parses and every step's expect holds; otherwise exit 1 with
    one FILE:LINE: message per fault.`;

/** The lesson files named by the arguments, in a stable order. */
export function lessonFiles(args: readonly string[]): string[] {
  const out: string[] = [];
  for (const a of args.length ? args : ['lessons']) {
    let st;
    try {
      st = statSync(a);
    } catch {
      throw new UsageError(`${a}: no such file or directory`);
    }
    if (st.isDirectory()) {
      const names = readdirSync(a).filter((n) => n.endsWith('.md') && n.toLowerCase() !== 'readme.md').sort();
      for (const n of names) out.push(join(a, n));
    } else out.push(a);
  }
  return out;
}

/** Reads BVH scenes from files relative to the lesson, each file parsed once. */
function bvhLoaderFor(lessonFile: string, clips: Map<string, BvhClip>): BvhLoader {
  return (file) => {
    const path = resolve(dirname(lessonFile), file);
    let clip = clips.get(path);
    if (!clip) {
      let text: string;
      try {
        text = readFileSync(path, 'utf8');
      } catch (err) {
        throw new Error((err as NodeJS.ErrnoException).code === 'ENOENT' ? `no such file ${relative(process.cwd(), path) || path}` : (err as Error).message, { cause: err });
      }
      try {
        clip = readBvh(text);
      } catch (err) {
        throw new Error(`${file}: ${(err as Error).message}`, { cause: err });
      }
      clips.set(path, clip);
    }
    const c = clip;
    return { skeleton: c.skeleton, frameCount: c.frameCount, pose: (frame) => poseAtFrame(c, frame) };
  };
}

export interface CheckSummary {
  readonly files: number;
  readonly steps: number;
  readonly issues: LessonIssue[];
}

export function checkLessonFiles(files: readonly string[]): CheckSummary {
  const issues: LessonIssue[] = [];
  const ids = new Map<string, string>();
  const clips = new Map<string, BvhClip>();
  let steps = 0;
  for (const file of files) {
    let text: string;
    try {
      text = readFileSync(file, 'utf8');
    } catch (err) {
      issues.push({ file, line: 1, path: [], message: (err as NodeJS.ErrnoException).code === 'ENOENT' ? 'no such file' : (err as Error).message });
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
    const other = ids.get(lesson.meta.id);
    if (other) issues.push({ file, line: idLine(text), path: ['id'], message: `lesson id "${lesson.meta.id}" is already used by ${other}` });
    else ids.set(lesson.meta.id, file);
  }
  return { files: files.length, steps, issues: sortIssues(issues) };
}

function idLine(text: string): number {
  const i = text.split(/\r\n|\r|\n/).findIndex((l) => /^id\s*:/.test(l));
  return i < 0 ? 1 : i + 1;
}

export const lessonCheckCommand: Command = {
  path: ['lesson', 'check'],
  summary: 'validate lesson files and check every step\'s expectations headless',
  usage: USAGE,
  run(args: string[], io: Io): number {
    const flag = args.find((a) => a.startsWith('-'));
    if (flag) throw new UsageError(`unknown flag ${flag}`);
    const files = lessonFiles(args);
    if (files.length === 0) throw new UsageError(`no lesson files in ${args.join(' ') || 'lessons'}`);
    const { steps, issues } = checkLessonFiles(files);
    for (const i of issues) io.stderr(`${formatIssue(i)}\n`);
    const lessons = `${files.length} lesson${files.length === 1 ? '' : 's'}`;
    if (issues.length > 0) {
      const bad = new Set(issues.map((i) => i.file)).size;
      io.stderr(`${issues.length} fault${issues.length === 1 ? '' : 's'} in ${bad} of ${lessons}\n`);
      return 1;
    }
    io.stdout(`${lessons}, ${steps} steps: every step parses and every expectation holds\n`);
    return 0;
  },
};
