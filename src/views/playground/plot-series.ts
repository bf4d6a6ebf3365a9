/**
 * What the playground's plots show, built from the recorded trace (never re-computed):
 * playgroundPlotSeries() gives the error per iteration, LM's λ and ρ per trial, and the
 * method's own second plot (the error and λ, ρ are ui/plot-series.ts's solveSeries).
 *
 * The second plot, for a method without LM's trials (methodPlot):
 *  - Gauss–Newton: the step length ‖Δθ‖ and cond(J) per iteration, both on log
 *    scales, so the step's blow-up is seen next to the conditioning that causes it;
 *  - gradient descent: ‖Δθ‖ and the step length α per iteration;
 *  - CCD: the angle |φ| each joint step turns (degrees, log), joint by joint;
 *  - two-joint IK: nothing to plot (a note says why).
 */
import { palette } from '../../explain/palette';
import { plotX, type MethodPlot, type PlotSeries } from '../../ui/plots';
import { solveSeries } from '../../ui/plot-series';
import type { GdIterationEvent, GnIterationEvent, Trace, TraceEventOf, TraceEventType } from '../../trace/trace';
import { t } from '../../i18n';

const finite = (v: unknown): number | null => (typeof v === 'number' && Number.isFinite(v) ? v : null);
/** ‖Δθ‖ of an event's step, or null when it has none. */
const stepNorm = (e: StepEvent): number | null =>
  e.type === 'gn-iteration' ? finite(e.stepNorm) : Math.hypot(...e.dTheta);
/** The events that carry a whole iteration's step. */
type StepEvent = GdIterationEvent | GnIterationEvent;
const span = (colour: string, text: string) => `<span style="color:${colour}">${text}</span>`;

/** The plots' data for a trace (null: no trace recorded, empty plots); `xs` is plotX of its events. */
export function playgroundPlotSeries(trace: Trace | null): { readonly series: PlotSeries; readonly xs: number[] } {
  const xs = trace ? plotX(trace.events) : [];
  const series: PlotSeries = { ...solveSeries(trace?.events ?? [], xs), ...(trace ? methodPlot(trace, xs) : {}) };
  return { series, xs };
}

export interface MethodPlotContent {
  readonly method?: MethodPlot;
  readonly emptyText?: string;
}

/** `xs[i]` is event i's position on the plots' iteration axis. */
export function methodPlot(trace: Trace, xs: readonly number[]): MethodPlotContent {
  const pick = <K extends TraceEventType>(type: K) =>
    trace.events
      .map((e, i) => ({ e, x: xs[i] }))
      .filter((p): p is { e: TraceEventOf<K>; x: number } => p.e.type === type);
  switch (trace.solver) {
    case 'gn':
      // The step's blow-up beside the conditioning that causes it.
      return stepAndSecond(
        pick('gn-iteration'),
        t().playground.plotGn(span(palette.step, '‖Δθ‖'), span(palette.ellipsoid, 'cond(J)')),
        'cond(J)',
        palette.ellipsoid,
        (e) => finite(e.cond),
      );
    case 'gd':
      return stepAndSecond(
        pick('gd-iteration'),
        t().playground.plotGd(span(palette.step, '‖Δθ‖'), span(palette.muted, 'α')),
        'α',
        palette.muted,
        (e) => finite(e.alpha),
      );
    case 'ccd': {
      const steps = pick('ccd-joint');
      return {
        method: {
          title: t().playground.plotCcd(span(palette.step, '|φ|')),
          x: steps.map((p) => p.x),
          series: [
            {
              label: '|φ|°',
              colour: palette.step,
              log: true,
              values: steps.map((p) => {
                const a = finite(p.e.angle);
                return a === null ? null : (Math.abs(a) * 180) / Math.PI;
              }),
            },
          ],
        },
      };
    }
    case 'two-joint':
      return {
        emptyText: t().playground.plotTwoJoint,
      };
    default:
      return {};
  }
}

/** ‖Δθ‖ per iteration and a second quantity (dashed), both on log scales. */
function stepAndSecond<E extends StepEvent>(
  it: readonly { e: E; x: number }[],
  title: string,
  label: string,
  colour: string,
  value: (e: E) => number | null,
): MethodPlotContent {
  return {
    method: {
      title,
      x: it.map((p) => p.x),
      series: [
        { label: '‖Δθ‖', colour: palette.step, values: it.map((p) => stepNorm(p.e)), log: true },
        { label, colour, values: it.map((p) => value(p.e)), log: true, dash: true },
      ],
    },
  };
}
