/**
 * The series a lesson step's plots draw, built from its recorded trace: the error at
 * the start and at the end of every iteration, and LM's trials (λ, ρ and whether each
 * was accepted) at their own x; and the stop of the cursor nearest to an x clicked
 * on a plot.
 */
import type { AlignMeasure } from '../../analysis/race';
import type { TraceEvent } from '../../trace/trace';
import { plotX, type PlotSeries } from '../../ui/plots';

/** The error curve and the LM trial series of a solve, at the plots' x of each event (`xs`, plotX). */
export function solvePlotSeries(events: readonly TraceEvent[], xs: readonly number[] = plotX(events)): PlotSeries {
  const d: PlotSeries = { x: [], error: [], trialX: [], lambda: [], rho: [], accepted: [] };
  events.forEach((e, i) => {
    if (e.endsIteration || i === 0) { d.x.push(xs[i]); d.error.push(e.error); }
    if (e.type === 'lm-trial') {
      d.trialX.push(xs[i]);
      d.lambda.push(e.lambda);
      // A trial whose error is not finite has no ρ: a gap in the curve.
      d.rho.push(Number.isFinite(e.rho) ? e.rho : null);
      d.accepted.push(e.accepted);
    }
  });
  return d;
}

/** The stop (an index into `stops`) whose event's x is nearest to `x`; the first of equals. */
export function nearestStop(stops: ArrayLike<number>, xOf: (event: number) => number, x: number): number {
  let best = 0;
  for (let p = 0; p < stops.length; p++) if (Math.abs(xOf(stops[p]) - x) < Math.abs(xOf(stops[best]) - x)) best = p;
  return best;
}

/** What a race's shared axis counts, as the race plot's axis names it. */
export function raceMeasureName(align: AlignMeasure): string {
  return align === 'function' ? 'function evaluations' : align === 'jacobian' ? 'Jacobian evaluations' : 'iterations';
}
