/**
 * A batch's targets as the lesson figure draws them: one dot per target (its first
 * effector's point), coloured by who missed it. Worked out once per batch (the scene,
 * its framing and the legend all ask), kept while the batch lives.
 */
import type { BatchResult } from '../../analysis/batch';
import type { SolverKind } from '../../trace/trace';
import { palette } from '../../scene/palette';
import { methodColors } from '../race/method-colors';

export interface BatchDots {
  /** 3 per target: the first effector's target point. */
  readonly points: Float64Array;
  /** Per target, batchDotColour of the methods that did not converge on it. */
  readonly colours: readonly string[];
}

/**
 * A batch target's dot: ink when every method converged on it, the colour of the one
 * method that missed it, or the step colour when several did.
 */
export function batchDotColour(missedBy: readonly SolverKind[]): string {
  if (missedBy.length === 0) return palette.target;
  return missedBy.length === 1 ? methodColors[missedBy[0]] : palette.step;
}

const cache = new WeakMap<BatchResult, BatchDots>();

export function batchDots(batch: BatchResult): BatchDots {
  let dots = cache.get(batch);
  if (dots) return dots;
  const m = batch.targets.length / Math.max(batch.count, 1);
  const points = new Float64Array(3 * batch.count);
  const colours: string[] = [];
  for (let t = 0; t < batch.count; t++) {
    points.set(batch.targets.subarray(t * m, t * m + 3), 3 * t);
    colours.push(batchDotColour(batch.solvers.filter((sv) => sv.status[t] !== 'converged').map((sv) => sv.kind)));
  }
  dots = { points, colours };
  cache.set(batch, dots);
  return dots;
}
