/**
 * The trust region per LM trial: the radius μ (solid) and the step's ‖DΔθ‖ (dashed) on
 * one log scale, so that ‖DΔθ‖ ≤ μ reads as the dashed curve under the solid one (or
 * just over it, within the secular equation's tolerance σ). The damped form has no
 * radius: there only ‖DΔθ‖ is drawn.
 *
 * The trace names these the other way round from the lessons: in an LM trial event
 * `radius` is μ and `mu` is ‖DΔθ‖ (trace.ts); solveSeries reads them into `radius`
 * and `scaledStep`.
 */
import type uPlotType from 'uplot';
import { palette } from '../explain/palette';
import { decadeFilter, decades } from './plot-axes';
import type { PlotSeries } from './plots';
import { t } from '../i18n';

/** The μ plot's heading, as HTML, in the page's language. */
export const muTitle = (): string =>
  t().plots.muTitle(`<span style="color:${palette.ink}">μ</span>`, `<span style="color:${palette.step}">‖DΔθ‖</span>`);

/** What the trace plots share with this one: the x scale and axis, an axis maker, a y scale from the whole solve. */
export interface PlotKit {
  readonly xScale: uPlotType.Scale;
  readonly xAxis: uPlotType.Axis;
  readonly axis: (extra: Partial<uPlotType.Axis>, log: boolean) => uPlotType.Axis;
  readonly yScale: (values: readonly (number | null)[], log: boolean) => uPlotType.Scale;
  readonly fmt: (u: uPlotType, v: number | null) => string;
}

/** The scales, axes and series of the μ plot (its data: trialX, radius, scaledStep). */
export function muPlotOptions(d: PlotSeries, kit: PlotKit): Pick<uPlotType.Options, 'scales' | 'axes' | 'series'> {
  // One scale for both: the point is to compare them.
  const both = [...d.radius, ...d.scaledStep].map((v) => (v === null ? null : Math.max(v, 1e-16)));
  return {
    scales: { x: kit.xScale, len: kit.yScale(both, true) },
    axes: [kit.xAxis, kit.axis({ scale: 'len', size: 60, values: decades, filter: decadeFilter }, true)],
    series: [
      {},
      {
        label: 'μ',
        scale: 'len',
        stroke: palette.ink,
        width: 2.5,
        points: { show: true, size: 7, fill: palette.ink },
        value: kit.fmt,
      },
      {
        label: '‖DΔθ‖',
        scale: 'len',
        stroke: palette.step,
        width: 2,
        dash: [6, 4],
        points: { show: true, size: 7, fill: palette.step },
        value: kit.fmt,
      },
    ],
  };
}
