/**
 * Runs a lesson step in the page: the step's resolved state, with what the student
 * changed (target, solver) laid over it, recorded by the same runner the CLI's
 * `lesson check` uses, so the page plays exactly the trace the expectations checked.
 *
 * BVH scenes are read from files next to the lessons (lessons/**.bvh), fetched only
 * when a step needs one, parsed once, and handed to the runner's synchronous loader.
 * A fault becomes `file:line: field: message` at the line the field came from.
 */
import {
  formatIssue,
  runStep,
  StateError,
  type BvhLoader,
  type LessonStep,
  type StepRun,
  type StepState,
} from '../../lessons';
import { lessonSolver } from '../../lessons/solvers';
import { poseAtFrame, readBvh, type BvhClip } from '../../bvh';
import { bvhTooLargeMessage, lessonBvhPath, MAX_LESSON_BVH_BYTES } from '../../lessons/bvh-path';
import type { StepOverrides } from './link';

const bvhFiles = import.meta.glob<string>('/lessons/**/*.bvh', { query: '?raw', import: 'default' });
const clips = new Map<string, BvhClip>();

/** "lessons/a/b.md" + "c/d.bvh" → "/lessons/a/c/d.bvh"; throws for a path a lesson may not load (bvh-path.ts). */
function resolvePath(lessonFile: string, file: string): string {
  return `${('/' + lessonFile).split('/').slice(0, -1).join('/')}/${lessonBvhPath(file)}`;
}

/** Fetches and parses the BVH file a step's scene names (before runStep asks for it synchronously). */
export async function prepareBvh(lessonFile: string, state: StepState): Promise<void> {
  const file = state.scene?.bvh?.file;
  if (!file) return;
  let path: string;
  try {
    path = resolvePath(lessonFile, file);
  } catch {
    return; // the loader reports the refused path with its line
  }
  if (clips.has(path)) return;
  const load = bvhFiles[path];
  if (!load) return; // the loader reports the missing file with its line
  const text = await load();
  // UTF-16 length ≤ UTF-8 bytes, so a text this long is over the limit in bytes too.
  if (text.length > MAX_LESSON_BVH_BYTES)
    throw new StateError(['scene', 'bvh', 'file'], bvhTooLargeMessage(path.slice(1)));
  try {
    clips.set(path, readBvh(text));
  } catch (err) {
    throw new StateError(['scene', 'bvh', 'file'], `${file}: ${(err as Error).message}`);
  }
}

/** The runner's BVH loader for a lesson's files (after prepareBvh). */
export function loaderFor(lessonFile: string): BvhLoader {
  return (file) => {
    const path = resolvePath(lessonFile, file);
    const clip = clips.get(path);
    if (!clip)
      throw new Error(
        bvhFiles[path]
          ? `${file} is still loading`
          : `no such file ${path.slice(1)} in the site (BVH files for lessons live next to them in lessons/)`,
      );
    return { skeleton: clip.skeleton, frameCount: clip.frameCount, pose: (frame) => poseAtFrame(clip, frame) };
  };
}

/** The step's state with the student's changes laid over it. */
export function withOverrides(state: StepState, o: StepOverrides): StepState {
  let s = state;
  if (o.target && !state.effectors) s = { ...s, target: [o.target[0], o.target[1], o.target[2]] };
  // A different method starts from its own defaults (as `kind` does in a lesson file).
  if (o.solver && s.solver && o.solver !== s.solver.kind) {
    const solver: NonNullable<StepState['solver']> = { kind: o.solver };
    // The step's budget and tolerance carry over where the new method has them.
    const known = lessonSolver(o.solver)?.defaults() as Record<string, unknown> | undefined;
    if (s.solver.maxIterations !== undefined && known && 'maxIterations' in known)
      solver.maxIterations = s.solver.maxIterations;
    if (s.solver.tolerance !== undefined && known && 'tolerance' in known) solver.tolerance = s.solver.tolerance;
    // A count of one method's events (ccd-joint, lm-trial) means nothing to another: count iterations.
    const g = s.run.granularity;
    s = { ...s, solver, run: g === 'iteration' || g === 'event' ? s.run : { ...s.run, granularity: 'iteration' } };
  }
  return s;
}

export type StepOutcome =
  | { readonly ok: true; readonly run: StepRun; readonly state: StepState }
  | { readonly ok: false; readonly message: string; readonly state: StepState };

/** Runs a step; never throws for a fault in the lesson (it comes back as a located message). */
export function runLessonStep(
  file: string,
  step: LessonStep,
  overrides: StepOverrides,
  cache: Map<string, StepRun>,
): StepOutcome {
  const state = withOverrides(step.state, overrides);
  try {
    const run = runStep({ state }, { solvers: lessonSolver, loadBvh: loaderFor(file), cache });
    return { ok: true, run, state };
  } catch (err) {
    if (err instanceof StateError) {
      return {
        ok: false,
        state,
        message: formatIssue({ file, line: step.lineOf(err.path), path: err.path, message: err.message }),
      };
    }
    return { ok: false, state, message: `${file}:${step.line}: ${(err as Error).message}` };
  }
}
