/**
 * What a lesson step plays: a solver's recorded Trace, or forward kinematics shown
 * joint by joint. All three share one shape, a list of events (event 0 is the start)
 * and values that hold for the whole trace, so that the cursor, `expect` and the
 * narration's live values work the same on each.
 */
import { createFkState, forwardKinematics, pointToWorld } from '../kinematics/fk';
import { fkLeafToRootSteps, fkRootToLeafSteps } from '../kinematics/fk-steps';
import { relativeRotation, rotationsFromOrientations } from '../kinematics/orientation';
import type { Skeleton } from '../kinematics/skeleton';
import type { Trace } from '../trace/trace';
import type { RunSpec } from './schema';
import { StateError } from './scene';
import { listNames } from './issues';

export type TraceKind = RunSpec['trace'];

export interface LessonTrace {
  readonly kind: TraceKind;
  /** Event 0 is the start; each later event is one step of the method (a joint of FK, a CCD joint, an LM trial, …). */
  readonly events: readonly Readonly<Record<string, unknown>>[];
  /** Values of the whole trace: status, iterations, solver, targets, … */
  readonly summary: Readonly<Record<string, unknown>>;
  /** The solver's own trace, for a 'solve' step. */
  readonly solve?: Trace;
}

export function fromSolverTrace(trace: Trace): LessonTrace {
  return {
    kind: 'solve',
    events: trace.events,
    solve: trace,
    summary: {
      status: trace.status, iterations: trace.iterations, solver: trace.solver, options: trace.options,
      dofNames: trace.dofNames, effectorNames: trace.effectorNames, targets: trace.targets, target: trace.targets[0],
      eventCount: trace.events.length,
    },
  };
}

const tuple = (a: ArrayLike<number>, o: number, n: number) => Array.from({ length: n }, (_, k) => a[o + k]);

/**
 * Root-to-leaf FK, one event per joint in topological order: R_i, l (the joint's
 * offset in its parent's frame, the lecture's l_{i−1}), Q_parent, p_parent, the bone in
 * world axes Ql = Q_parent l, and the results Q_i = Q_parent R_i, p_i = p_parent + Q_parent l. Also Rrecovered =
 * Q_parentᵀ Q_i (which must equal R_i), and with `relativeTo` = j, Rrel = Q_jᵀ Q_i.
 */
export function fkRootToLeafTrace(skeleton: Skeleton, theta: Float64Array, relativeTo?: number): LessonTrace {
  const steps = fkRootToLeafSteps(skeleton, theta);
  const s = forwardKinematics(skeleton, theta, createFkState(skeleton));
  const recovered = rotationsFromOrientations(skeleton, s.Q, new Float64Array(4 * skeleton.jointCount));
  const th = Array.from(theta);
  const events: Record<string, unknown>[] = [{ type: 'start', theta: th, joint: -1 }];
  for (const st of steps) {
    const e: Record<string, unknown> = {
      type: 'fk-joint', theta: th, joint: st.joint, name: st.name, parent: st.parent,
      R: st.R, l: st.t, Qparent: st.Qparent, pParent: st.pParent, Ql: st.QparentT, Q: st.Q, p: st.p,
      Rrecovered: tuple(recovered, 4 * st.joint, 4),
    };
    if (relativeTo !== undefined) e.Rrel = Array.from(relativeRotation(s.Q, st.joint, relativeTo, [0, 0, 0, 0]));
    events.push(e);
  }
  const last = skeleton.jointCount - 1;
  return {
    kind: 'fk', events,
    summary: {
      joints: skeleton.joints.map((j) => j.name), dofNames: skeleton.dofs.map((d) => d.name),
      positions: steps.map((x) => x.p), orientations: steps.map((x) => x.Q), end: steps[last]?.p, eventCount: events.length,
    },
  };
}

/**
 * Leaf-to-root FK of a point x₀ in joint k's frame: one event per joint from k up to
 * the root, each x ← l + R_i x (the lecture's x ← l_{i−1} + R_i x). The summary
 * holds the same point by root-to-leaf FK, xRootToLeaf = p_k + Q_k x₀, to compare.
 */
export function fkLeafToRootTrace(skeleton: Skeleton, theta: Float64Array, k: number, x0: readonly [number, number, number]): LessonTrace {
  const steps = fkLeafToRootSteps(skeleton, theta, k, x0);
  const s = forwardKinematics(skeleton, theta, createFkState(skeleton));
  const xRootToLeaf = Array.from(pointToWorld(s, k, x0, [0, 0, 0]));
  const th = Array.from(theta);
  const events: Record<string, unknown>[] = [{ type: 'start', theta: th, joint: k, name: skeleton.joints[k].name, x: [...x0] }];
  for (const st of steps) {
    events.push({ type: 'fk-leaf-step', theta: th, joint: st.joint, name: st.name, R: st.R, l: st.t, xBefore: st.xBefore, Rx: st.Rx, x: st.x });
  }
  return {
    kind: 'fk-leaf-to-root', events,
    summary: {
      joints: skeleton.joints.map((j) => j.name), dofNames: skeleton.dofs.map((d) => d.name),
      x0: [...x0], frame: skeleton.joints[k].name, xRootToLeaf, xLeafToRoot: steps.at(-1)?.x ?? [...x0], eventCount: events.length,
    },
  };
}

/**
 * The event the cursor stands on after `count` units of `granularity` from the start:
 *  - 'event': event `count` (0 is the start);
 *  - 'iteration': the last event of iteration `count` (the first with endsIteration);
 *    for FK every joint is one iteration;
 *  - an event type (e.g. 'ccd-joint', 'lm-trial'): the count-th event of that type.
 * `end`, or a count past the trace, stands on the last event.
 */
export function cursorOf(trace: LessonTrace, run: Pick<RunSpec, 'granularity' | 'count'>): number {
  const { events } = trace;
  const last = events.length - 1;
  const g = run.granularity;
  const fk = trace.kind !== 'solve';
  if (g !== 'event' && g !== 'iteration' && !events.some((e) => e.type === g)) {
    const types = [...new Set(events.map((e) => String(e.type)))];
    throw new StateError(['run', 'granularity'], `no "${g}" events in this ${trace.kind === 'solve' ? `${String(trace.summary.solver)} ` : ''}trace (expected iteration, event, or one of its event types: ${listNames(types)})`);
  }
  if (run.count === 'end') return last;
  const n = run.count;
  if (n === 0) return 0;
  if (g === 'event' || (g === 'iteration' && fk)) return Math.min(n, last);
  let seen = 0;
  for (let i = 1; i < events.length; i++) {
    const e = events[i];
    if (g === 'iteration' ? e.endsIteration === true && (e.iteration as number) >= n : e.type === g && ++seen === n) return i;
  }
  return last;
}
