/**
 * The trace's plots (uPlot, loaded on first use): the error ‖r‖ against iteration
 * on a log scale, λ (log scale) and ρ per LM trial, and (when asked for) the trust
 * radius μ beside ‖DΔθ‖ per trial. All show the playback cursor as a vertical line,
 * and a click on any moves the cursor there. With `reveal` they draw only up to the
 * cursor, on axes fixed by the whole solve (plot-reveal.ts).
 *
 * x is the iteration; an event inside an iteration sits at a fraction of the way
 * to the next one, so "iteration 3" on the axis is where iteration 3 ends.
 */
import type uPlotType from 'uplot';
import { palette } from '../explain/palette';
import { textNumber } from '../explain/tex';
import { afterFirstPaint } from './formula-panel';
import type { TraceEvent } from '../trace/trace';
import { decadeFilter, decades, floorLog, rhoRange, WHOLE_INCRS, wholeValues, yRange } from './plot-axes';
import { extentOf, seriesUpTo } from './plot-reveal';
import { muPlotOptions, muTitle } from './mu-plot';
import { t } from '../i18n';

export { logTickLabels, rhoRange, WHOLE_INCRS } from './plot-axes';

type UPlot = typeof uPlotType;
let uplotPromise: Promise<UPlot> | null = null;
function loadUplot(): Promise<UPlot> {
  uplotPromise ??= Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]).then(([m]) => m.default);
  return uplotPromise;
}

export interface PlotSeries {
  readonly x: number[];
  /** The error at each x (null: not drawn, past the cursor of a step that reveals in order). */
  readonly error: (number | null)[];
  /** λ and ρ per trial (same length as trialX); empty when the method has no trials. */
  readonly trialX: number[];
  readonly lambda: (number | null)[];
  readonly rho: (number | null)[];
  readonly accepted: (boolean | null)[];
  /** Per trial: the trust radius μ (null in the damped form, which has none) and the step's ‖DΔθ‖. */
  readonly radius: (number | null)[];
  readonly scaledStep: (number | null)[];
  /**
   * For a method without LM's trials, what the second plot shows instead (GN's step
   * length and cond(J), GD's step, CCD's joint angles); absent = a short note.
   */
  readonly method?: MethodPlot;
  /** The note in the second plot's place when there is neither trials nor a method plot. */
  readonly emptyText?: string;
}

/** One or two series against the iteration axis, each on its own scale (left, right). */
export interface MethodPlot {
  /** The heading, as HTML (symbols in their colours). */
  readonly title: string;
  readonly x: number[];
  readonly series: readonly MethodSeries[];
}

export interface MethodSeries {
  readonly label: string;
  readonly colour: string;
  readonly values: (number | null)[];
  /** A log scale (for quantities that span decades: cond(J), ‖Δθ‖, α). */
  readonly log: boolean;
  readonly dash?: boolean;
}

/** The LM plot's heading, as HTML, in the page's language. */
const lmTitle = () =>
  t().plots.lmTitle(`<span style="color:${palette.lambda}">λ</span>`, `<span style="color:${palette.rho}">ρ</span>`);

/** A log scale's values, with 0 (a converged error, λ = 0) at the floor and gaps kept. */
const logValues = (v: readonly (number | null)[]) => v.map((x) => (x === null ? null : floorLog(x)));

/** One plot drawn, and how its data is taken from the series (all of it, or up to the cursor). */
interface Drawn {
  readonly u: uPlotType;
  readonly data: (d: PlotSeries) => uPlotType.AlignedData;
}

export interface TracePlotsOptions {
  /** Draw only up to the cursor (a lesson step: nothing of what comes after it). */
  readonly reveal?: boolean;
}

export class TracePlots {
  readonly errorHost = document.createElement('div');
  readonly trialHost = document.createElement('div');
  /** The trust radius μ and ‖DΔθ‖ per trial; its box is hidden until a view shows it. */
  readonly muHost = document.createElement('div');
  private drawn: Drawn[] = [];
  private data: PlotSeries | null = null;
  private cursorX = 0;
  private readonly ro: ResizeObserver;
  private U: UPlot | null = null;
  private readonly trialTitle: HTMLElement;

  constructor(
    host: HTMLElement,
    private readonly onSeek: (x: number) => void,
    private readonly options: TracePlotsOptions = {},
  ) {
    const box = (title: string, el: HTMLElement, key: string) => {
      const wrap = document.createElement('div');
      wrap.className = 'plot';
      wrap.dataset.plot = key;
      const h = document.createElement('h3');
      h.innerHTML = title;
      wrap.append(h, el);
      host.appendChild(wrap);
      return wrap;
    };
    box(t().plots.errorTitle(`<span style="color:${palette.residual}">‖r‖</span>`), this.errorHost, 'error');
    this.trialTitle = box(lmTitle(), this.trialHost, 'trials').querySelector('h3')!;
    box(muTitle(), this.muHost, 'mu').hidden = true;
    this.ro = new ResizeObserver(() => this.resize());
    this.ro.observe(host);
    afterFirstPaint(
      () =>
        void loadUplot().then((U) => {
          this.U = U;
          if (this.data) this.setData(this.data);
        }),
    );
  }

  private size(el: HTMLElement): { width: number; height: number } {
    const r = el.parentElement!.getBoundingClientRect();
    return { width: Math.max(120, Math.floor(r.width)), height: Math.max(80, Math.floor(r.height - 22)) };
  }

  private resize(): void {
    for (const { u } of this.drawn) u.setSize(this.size(u.root.parentElement!));
  }

  private cursorHook() {
    return (u: uPlotType) => {
      const x = u.valToPos(this.cursorX, 'x', true);
      const ctx = u.ctx;
      ctx.save();
      ctx.strokeStyle = palette.ink;
      ctx.lineWidth = 2 * devicePixelRatio;
      ctx.setLineDash([6 * devicePixelRatio, 4 * devicePixelRatio]);
      ctx.beginPath();
      ctx.moveTo(x, u.bbox.top);
      ctx.lineTo(x, u.bbox.top + u.bbox.height);
      ctx.stroke();
      ctx.restore();
    };
  }

  /** The series as drawn now: all of it, or (reveal) only up to the cursor. */
  private shown(d: PlotSeries): PlotSeries {
    return this.options.reveal ? seriesUpTo(d, this.cursorX) : d;
  }

  /** Draws a plot of `opts` in `host`, its data from the series shown; a click on it seeks. */
  private draw(opts: uPlotType.Options, host: HTMLElement, d: PlotSeries, data: Drawn['data']): void {
    const u = new this.U!({ ...opts, hooks: { draw: [this.cursorHook()] } }, data(this.shown(d)), host);
    u.over.addEventListener('click', (e) => {
      const x = u.posToVal((e as MouseEvent).offsetX, 'x');
      if (Number.isFinite(x)) this.onSeek(x);
    });
    u.over.style.cursor = 'pointer';
    this.drawn.push({ u, data });
  }

  setData(d: PlotSeries): void {
    this.data = d;
    const U = this.U;
    if (!U) return;
    for (const { u } of this.drawn) u.destroy();
    this.drawn = [];
    this.errorHost.textContent = '';
    this.trialHost.textContent = '';
    this.muHost.textContent = '';
    const font = `${Math.round(parseFloat(getComputedStyle(document.documentElement).fontSize) * 0.78)}px system-ui, sans-serif`;
    const axis = (extra: Partial<uPlotType.Axis> = {}, log = false): uPlotType.Axis => ({
      font,
      stroke: palette.muted,
      ticks: { show: false },
      grid: { stroke: '#e3e6ec', width: 1, ...(log ? { filter: decadeFilter } : {}) },
      ...extra,
    });
    const fmt = (_u: uPlotType, v: number | null) => (v === null ? '–' : textNumber(v, 3));
    // Both plots span the error plot's iterations, so the cursor lines stand at the same x.
    const x0 = d.x.length ? d.x[0] : 0,
      x1 = d.x.length ? d.x[d.x.length - 1] : 1;
    const xScale: uPlotType.Scale = {
      time: false,
      range: (_u, min, max) => [Math.min(min, x0), Math.max(max, x1, x0 + 1)],
    };
    // A y scale's range from the whole solve (as uPlot would range it), not from what is drawn so far.
    const yScale = (values: readonly (number | null)[], log: boolean): uPlotType.Scale => {
      const ext = extentOf(values, log);
      if (!ext) return log ? { distr: 3 } : { auto: true };
      const r = log ? U.rangeLog(ext[0], ext[1], 10, false) : U.rangeNum(ext[0], ext[1], 0.1, true);
      return log ? { distr: 3, range: () => [r[0], r[1]] } : { auto: true, range: () => [r[0], r[1]] };
    };
    // The label sits right under the tick values (uPlot's default axis height leaves a gap).
    const xAxis = () =>
      axis({
        label: t().plots.iteration,
        labelFont: font,
        labelSize: 16,
        labelGap: 0,
        size: 26,
        incrs: WHOLE_INCRS,
        values: wholeValues,
      });
    const common = (host: HTMLElement) => ({
      ...this.size(host),
      legend: { show: false },
      cursor: { drag: { x: false, y: false }, points: { show: false } },
    });
    this.draw(
      {
        ...common(this.errorHost),
        scales: { x: xScale, y: yScale(logValues(d.error), true) },
        axes: [xAxis(), axis({ size: 60, values: decades, filter: decadeFilter }, true)],
        series: [
          {},
          {
            label: '‖r‖',
            stroke: palette.residual,
            width: 2.5,
            points: { show: true, size: 6, fill: palette.residual },
            value: fmt,
          },
        ],
      },
      this.errorHost,
      d,
      (s) => [s.x, logValues(s.error)],
    );
    if (d.trialX.length > 0 && !this.muHost.parentElement!.hidden)
      this.draw(
        { ...common(this.muHost), ...muPlotOptions(d, { xScale, xAxis: xAxis(), axis, yScale, fmt }) },
        this.muHost,
        d,
        (s) => [s.trialX, logValues(s.radius), logValues(s.scaledStep)],
      );

    if (d.trialX.length === 0 && d.method && d.method.x.length > 0) {
      const m = d.method;
      this.trialTitle.innerHTML = m.title;
      this.trialHost.parentElement!.dataset.plot = 'method';
      const scales: uPlotType.Scales = { x: xScale };
      const axes: uPlotType.Axis[] = [xAxis()];
      m.series.forEach((s, k) => {
        const key = `s${k}`;
        scales[key] = yScale(s.log ? logValues(s.values) : s.values, s.log);
        axes.push(
          s.log
            ? axis(
                {
                  scale: key,
                  side: k === 0 ? 3 : 1,
                  size: 60,
                  stroke: s.colour,
                  values: decades,
                  filter: decadeFilter,
                  ...(k > 0 ? { grid: { show: false } } : {}),
                },
                k === 0,
              )
            : axis({
                scale: key,
                side: k === 0 ? 3 : 1,
                size: 50,
                stroke: s.colour,
                ...(k > 0 ? { grid: { show: false } } : {}),
              }),
        );
      });
      this.draw(
        {
          ...common(this.trialHost),
          scales,
          axes,
          series: [
            {},
            ...m.series.map((s, k) => ({
              label: s.label,
              scale: `s${k}`,
              stroke: s.colour,
              width: s.dash ? 2 : 2.5,
              ...(s.dash ? { dash: [6, 4] } : {}),
              points: { show: true, size: 6, fill: s.colour },
              value: fmt,
            })),
          ],
        },
        this.trialHost,
        d,
        (sd) => [sd.method!.x, ...sd.method!.series.map((s) => (s.log ? logValues(s.values) : s.values))],
      );
    } else if (d.trialX.length === 0) {
      this.trialTitle.innerHTML = lmTitle();
      this.trialHost.parentElement!.dataset.plot = 'trials';
      const p = document.createElement('p');
      p.className = 'empty';
      p.textContent = d.emptyText ?? t().plots.onlyLm;
      this.trialHost.appendChild(p);
    } else {
      this.trialTitle.innerHTML = lmTitle();
      this.trialHost.parentElement!.dataset.plot = 'trials';
      const rho = extentOf(d.rho);
      this.draw(
        {
          ...common(this.trialHost),
          // ρ's scale always spans 0 … 1, where the accept and λ-update thresholds lie, whatever the outliers.
          scales: {
            x: xScale,
            lambda: yScale(logValues(d.lambda), true),
            rho: { auto: true, range: (_u, min, max) => (rho ? rhoRange(rho[0], rho[1]) : rhoRange(min, max)) },
          },
          axes: [
            xAxis(),
            axis({ scale: 'lambda', size: 60, stroke: palette.lambda, values: decades, filter: decadeFilter }, true),
            axis({ scale: 'rho', side: 1, size: 50, stroke: palette.rho, grid: { show: false } }),
          ],
          series: [
            {},
            {
              label: 'λ',
              scale: 'lambda',
              stroke: palette.lambda,
              width: 2.5,
              points: { show: true, size: 7, fill: palette.lambda },
              value: fmt,
            },
            {
              label: 'ρ',
              scale: 'rho',
              stroke: palette.rho,
              width: 2,
              dash: [6, 4],
              points: { show: true, size: 7, fill: palette.rho },
              value: fmt,
            },
          ],
        },
        this.trialHost,
        d,
        (s) => [s.trialX, logValues(s.lambda), s.rho],
      );
    }
  }

  setCursor(x: number): void {
    this.cursorX = x;
    const d = this.data;
    // Revealing: the data up to the new cursor, on the same (fixed) scales; otherwise only the cursor line moves.
    const shown = d && this.options.reveal ? this.shown(d) : null;
    for (const { u, data } of this.drawn) {
      if (shown) u.setData(data(shown), false);
      else u.redraw(false, false);
    }
  }

  /**
   * What each plot draws (for tests): its key (data-plot), its first y scale's range, and per
   * series the last x with a value (−1: none).
   */
  get drawnTo(): { plot: string; y: [number, number] | null; to: number[] }[] {
    return this.drawn.map(({ u }) => ({
      plot: u.root.parentElement?.parentElement?.dataset.plot ?? '',
      y: yRange(u),
      to: u.data.slice(1).map((ys) => {
        for (let i = ys.length - 1; i >= 0; i--) if (ys[i] !== null && ys[i] !== undefined) return u.data[0][i];
        return -1;
      }),
    }));
  }

  dispose(): void {
    this.ro.disconnect();
    for (const { u } of this.drawn) u.destroy();
    this.drawn = [];
  }
}

/** x of every event on the plots: its iteration, plus a fraction for the events inside one. */
export function plotX(events: readonly TraceEvent[]): number[] {
  const xs: number[] = new Array(events.length);
  let i = 0;
  while (i < events.length) {
    // An iteration's events run up to and including the one that ends it.
    let j = i;
    while (j < events.length - 1 && !events[j].endsIteration) j++;
    const count = j - i + 1;
    const it = events[j].iteration;
    for (let k = i; k <= j; k++) xs[k] = count === 1 ? it : it - 1 + (k - i + 1) / count;
    i = j + 1;
  }
  return xs;
}
