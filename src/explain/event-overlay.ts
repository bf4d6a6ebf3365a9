/**
 * What the scene draws for one trace event: read from the event's own fields (the
 * solvers record everything a view draws, see trace.ts), never re-computed, so the
 * picture is exactly what the method saw.
 */
import type { FkState } from '../kinematics/fk';
import type { Problem } from '../solvers/problem';
import type { TraceEvent } from '../trace/trace';
import { isNums } from '../trace/fields';

export interface EventOverlay {
  readonly effector: readonly number[];
  /** J's columns for the first effector, 3 per moving DOF, and which to draw thicker. */
  readonly columns: { origin: readonly number[]; cols: Float64Array; n: number; highlight: number } | null;
  /** The full pose vector of the proposed step θ + Δθ. */
  readonly ghostTheta: Float64Array | null;
  /** CCD (and two-joint phases): pivot, effector and target points, rotation axis. */
  readonly ccd: { pivot: number[]; effector: number[]; target: number[]; axis: number[] | null } | null;
}

/** A row-major 3m × n matrix as recorded: a flat array, or an array of rows. */
export function matrixOf(v: unknown, m: number, n: number): number[] | null {
  if (isNums(v) && v.length === m * n) return v;
  if (Array.isArray(v) && v.length === m && v.every((row) => isNums(row) && row.length === n))
    return (v as number[][]).flat();
  return null;
}

export function eventOverlay(
  e: TraceEvent,
  prev: TraceEvent | null,
  problem: Problem,
  fk: FkState,
  target: readonly number[],
): EventOverlay {
  const effector = e.effectors[0] ?? [0, 0, 0];
  const { m, n } = problem;
  let columns: EventOverlay['columns'] = null;
  const J = 'J' in e ? matrixOf(e.J, m, n) : null;
  if (J) {
    const cols = new Float64Array(3 * n);
    // Column k of the first effector's rows: ∂f/∂θ_k = (J[0][k], J[1][k], J[2][k]).
    for (let k = 0; k < n; k++) for (let c = 0; c < 3; c++) cols[3 * k + c] = J[c * n + k];
    // The effector J was taken at: the start of the step (the previous event's pose).
    const at = prev?.effectors[0] ?? effector;
    columns = { origin: at, cols, n, highlight: -1 };
  }

  // The ghost and the solid chain are the two ends of the step Δθ: after an accepted
  // step the solid chain is θ + Δθ and the ghost the pose it came from; after a
  // rejected trial the solid chain stays at θ and the ghost is the rejected θ + Δθ.
  let ghostTheta: Float64Array | null = null;
  const rejected = (e.type === 'lm-trial' || e.type === 'line-search') && !e.accepted;
  const moved = prev !== null && prev.theta.some((v, k) => Math.abs(v - e.theta[k]) > 1e-12);
  if (rejected) ghostTheta = Float64Array.from(e.trial.theta);
  else if (moved && e.type !== 'end') ghostTheta = Float64Array.from(prev!.theta);

  let ccd: EventOverlay['ccd'] = null;
  if (e.type === 'ccd-joint') {
    const { pivot, effectorVector: ev, targetVector: tv } = e;
    ccd = {
      pivot,
      effector: [pivot[0] + ev[0], pivot[1] + ev[1], pivot[2] + ev[2]],
      target: [pivot[0] + tv[0], pivot[1] + tv[1], pivot[2] + tv[2]],
      axis: e.axis,
    };
  } else if (e.type === 'two-joint-phase') {
    const j = problem.skeleton.joints.findIndex((x) => x.name === e.joint);
    if (j >= 0) {
      const p = [fk.p[3 * j], fk.p[3 * j + 1], fk.p[3 * j + 2]];
      ccd = {
        pivot: p,
        effector: [...(prev?.effectors[0] ?? effector)],
        target: [target[0], target[1], target[2]],
        axis: e.axis,
      };
    }
  }
  return { effector, columns, ghostTheta, ccd };
}
