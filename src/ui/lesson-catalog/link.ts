/**
 * The lesson links, part of Kinelab's interface (instructors put them in slides and
 * syllabi, so they must keep working):
 *
 *   #/lesson                       the list of lessons
 *   #/lesson/<id>                  a lesson's first step
 *   #/lesson/<id>/<step>           a step by its number from 1 or its id
 *   …?t=<event>                    the trace cursor (event index, 0 = the start)
 *   …&target=x,y,z&solver=<kind>   what the student changed in this step
 *   …&present | &embed | &notes    presenter mode, embed mode, the presenter's window
 */
import { SOLVER_KINDS } from '../../lessons';
import type { SolverKind } from '../../trace/trace';
import type { Route } from '../route';
import { formatRoute } from '../route';

export type LessonMode = 'normal' | 'present' | 'embed' | 'notes';

export interface LessonLink {
  /** Undefined: the list of lessons. */
  readonly lesson?: string;
  /** As written in the link: "3" or "first-joint"; undefined = the first step. */
  readonly step?: string;
  readonly mode: LessonMode;
  /** embed=… : which figure an embed shows. */
  readonly figure: EmbedFigure;
  readonly overrides: StepOverrides;
  /** Fields of the link that could not be read, as `name: reason`. */
  readonly problems: readonly string[];
}

export type EmbedFigure = 'scene' | 'theta-space' | 'plots';
const FIGURES: readonly EmbedFigure[] = ['scene', 'theta-space', 'plots'];

/** What a student may change in a step, kept in the link after the step. */
export interface StepOverrides {
  /** The trace cursor as an event index. */
  readonly t?: number;
  readonly target?: readonly [number, number, number];
  readonly solver?: SolverKind;
}

export function readLessonLink(route: Route): LessonLink {
  const [, lesson, step] = route.path;
  const q = route.query;
  const problems: string[] = [];
  const mode: LessonMode = q.has('notes')
    ? 'notes'
    : q.has('embed')
      ? 'embed'
      : q.has('present')
        ? 'present'
        : 'normal';
  let figure: EmbedFigure = 'scene';
  const e = q.get('embed');
  if (e) {
    if ((FIGURES as readonly string[]).includes(e)) figure = e as EmbedFigure;
    else problems.push(`embed: unknown figure "${e}" (expected ${FIGURES.join(', ')})`);
  }
  const o: { t?: number; target?: [number, number, number]; solver?: SolverKind } = {};
  const t = q.get('t');
  if (t !== null) {
    const n = Number(t);
    if (t.trim() !== '' && Number.isInteger(n) && n >= 0) o.t = n;
    else problems.push(`t: expected an event index ≥ 0, got "${t}"`);
  }
  const target = q.get('target');
  if (target !== null) {
    const v = target.split(',').map((s) => (s.trim() === '' ? NaN : Number(s)));
    if (v.length === 3 && v.every(Number.isFinite)) o.target = [v[0], v[1], v[2]];
    else problems.push(`target: expected three numbers x,y,z, got "${target}"`);
  }
  const solver = q.get('solver');
  if (solver !== null) {
    if ((SOLVER_KINDS as readonly string[]).includes(solver)) o.solver = solver as SolverKind;
    else problems.push(`solver: unknown solver "${solver}" (expected one of ${SOLVER_KINDS.join(', ')})`);
  }
  return { lesson, step, mode, figure, overrides: o, problems };
}

/** Metres to 0.1 mm, as the playground quantises its links. */
const q4 = (x: number) => Math.round(x * 1e4) / 1e4 + 0;

/** The link of a step: its id if it has one (stable when steps are inserted), else its number. */
export function lessonHash(
  lesson: string,
  step: string | number | undefined,
  mode: LessonMode,
  overrides: StepOverrides = {},
  figure: EmbedFigure = 'scene',
): string {
  const q = new URLSearchParams();
  if (overrides.target) q.set('target', overrides.target.map(q4).join(','));
  if (overrides.solver) q.set('solver', overrides.solver);
  if (overrides.t !== undefined) q.set('t', String(overrides.t));
  if (mode === 'present') q.set('present', '');
  if (mode === 'notes') q.set('notes', '');
  if (mode === 'embed') q.set('embed', figure === 'scene' ? '' : figure);
  const path = step === undefined ? ['lesson', lesson] : ['lesson', lesson, String(step)];
  // "?present=" reads badly in a slide: flags are written bare.
  return formatRoute(path, q).replace(/=(?=&|$)/g, '');
}
