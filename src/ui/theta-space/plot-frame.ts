/**
 * The axes around a θ-plane plot (the θ-space landscape and the basin maps), as HTML:
 * tick labels and axis names are text laid out by the browser, so they scale with the
 * page's type (a projector's larger rem), are never clipped by a canvas edge, and cost
 * no canvas pixels. What is drawn inside the axes goes into `plot`, which the caller
 * fills with a small data canvas (scaled by CSS) and SVG overlays.
 *
 *   const frame = createPlotFrame();
 *   container.append(frame.element);
 *   frame.setAxes({ range: [-Math.PI, Math.PI], angle: true, name: 'θ₁' }, { range: …, angle: true, name: 'θ₂' });
 *   frame.plot.append(canvas);
 *
 * Layout (plot-frame.css): a grid of [y name | y ticks | plot] over [x ticks] and
 * [x name]; the frame's padding leaves room for the half of an end tick label that
 * reaches past the plot's edge.
 */
import { degrees, ticks } from './plane';
import './plot-frame.css';

export interface AxisSpec {
  readonly range: readonly [number, number];
  /** A rotation's axis (ticks in degrees at multiples of 90° for a full turn) or a translation's (metres). */
  readonly angle: boolean;
  readonly name: string;
}

export interface PlotFrame {
  readonly element: HTMLElement;
  /** The plot area: position: relative; children fill it with `inset: 0`. */
  readonly plot: HTMLElement;
  /** Writes the ticks and names; does nothing when they are the ones on show. */
  setAxes(x: AxisSpec, y: AxisSpec): void;
}

function div(cls: string): HTMLDivElement {
  const e = document.createElement('div');
  e.className = cls;
  return e;
}

/** A tick label as the axis shows it: degrees for a rotation, metres to 2 decimals otherwise. */
function tickLabel(v: number, angle: boolean): string {
  return angle ? degrees(v) : v.toFixed(2);
}

/** Where a value sits along a range, in percent from its low end (clamped, 0 for an empty range). */
function percent(v: number, [lo, hi]: readonly [number, number]): number {
  const t = hi > lo ? (v - lo) / (hi - lo) : 0;
  return 100 * Math.max(0, Math.min(1, t));
}

export function createPlotFrame(): PlotFrame {
  const element = div('plot-frame');
  const yName = div('pf-yname');
  const yTicks = div('pf-yticks');
  const plot = div('pf-plot');
  const xTicks = div('pf-xticks');
  const xName = div('pf-xname');
  element.append(yName, yTicks, plot, xTicks, xName);
  let shown = '';

  const tickSpans = (axis: AxisSpec, vertical: boolean): HTMLElement[] =>
    ticks(axis.range[0], axis.range[1], axis.angle).map((t) => {
      const s = document.createElement('span');
      s.textContent = tickLabel(t, axis.angle);
      // θ_b grows upwards, so its low end is at the bottom.
      if (vertical) s.style.top = `${100 - percent(t, axis.range)}%`;
      else s.style.left = `${percent(t, axis.range)}%`;
      return s;
    });

  return {
    element,
    plot,
    setAxes(x: AxisSpec, y: AxisSpec) {
      const key = JSON.stringify([x, y]);
      if (key === shown) return;
      shown = key;
      xTicks.replaceChildren(...tickSpans(x, false));
      yTicks.replaceChildren(...tickSpans(y, true));
      xName.textContent = x.name;
      yName.textContent = y.name;
    },
  };
}
