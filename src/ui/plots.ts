/**
 * The trace's plots (uPlot, loaded on first use): the error ‖r‖ against iteration
 * on a log scale, and λ (log scale) and ρ per LM trial. Both show the playback
 * cursor as a vertical line, and a click on either moves the cursor there.
 *
 * x is the iteration; an event inside an iteration sits at a fraction of the way
 * to the next one, so "iteration 3" on the axis is where iteration 3 ends.
 */
import type uPlotType from 'uplot';
import { palette } from '../explain/palette';
import { textNumber } from '../explain/tex';
import { afterFirstPaint } from './formula-panel';
import type { TraceEvent } from '../trace/trace';

type UPlot = typeof uPlotType;
let uplotPromise: Promise<UPlot> | null = null;
function loadUplot(): Promise<UPlot> {
  uplotPromise ??= Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]).then(([m]) => m.default);
  return uplotPromise;
}

export interface PlotSeries {
  readonly x: number[];
  readonly error: number[];
  /** λ and ρ per trial (same length as trialX); empty when the method has no trials. */
  readonly trialX: number[];
  readonly lambda: (number | null)[];
  readonly rho: (number | null)[];
  readonly accepted: (boolean | null)[];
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

const isDecade = (v: number) => {
  const e = Math.log10(v);
  return Math.abs(e - Math.round(e)) < 1e-9;
};
/** 2 × 10ᵏ or 5 × 10ᵏ: the in-between ticks of a log axis that spans less than two decades. */
const isHalfStep = (v: number) => {
  if (!(v > 0)) return false;
  const m = v / 10 ** Math.floor(Math.log10(v) + 1e-9);
  return Math.abs(m - 2) < 1e-6 || Math.abs(m - 5) < 1e-6;
};
/** Whether a log axis with these splits shows fewer than two powers of ten (then 2 and 5 get ticks too). */
const narrow = (vals: readonly number[]) => vals.filter((v) => v > 0 && isDecade(v)).length < 2;
/** "1e-6", "1", "0.5", "20", "2e-4": short, as a log axis label. */
const logLabel = (v: number) => {
  const e = Math.floor(Math.log10(v) + 1e-9);
  const m = Math.round(v / 10 ** e);
  if (e >= -2 && e <= 3) return String(Number((m * 10 ** e).toPrecision(1)));
  return m === 1 ? `1e${e}` : `${m}e${e}`;
};

/**
 * Labels at powers of ten on a log axis ("1e-6"), at most about five, so they never
 * collide; an axis spanning less than two decades (an error on a plateau) also labels
 * 2 × 10ᵏ and 5 × 10ᵏ, so it never shows a single number.
 */
export function logTickLabels(vals: readonly number[]): string[] {
  if (narrow(vals)) return vals.map((v) => (v > 0 && (isDecade(v) || isHalfStep(v)) ? logLabel(v) : ''));
  const exps = vals.filter((v) => isDecade(v)).map((v) => Math.round(Math.log10(v)));
  // At most about five labels: every k-th decade.
  const k = Math.max(1, Math.ceil(exps.length / 5));
  return vals.map((v) => {
    if (!isDecade(v)) return '';
    const e = Math.round(Math.log10(v));
    return e % k !== 0 ? '' : e === 0 ? '1' : `1e${e}`;
  });
}
const decades = (_u: uPlotType, vals: number[]) => logTickLabels(vals);

/** Grid lines and ticks at powers of ten on a log axis (and at 2 and 5 on a narrow one). */
const decadeFilter = (_u: uPlotType, splits: number[]) => {
  const wide = !narrow(splits);
  return splits.map((v) => (isDecade(v) || (!wide && isHalfStep(v)) ? v : null));
};

/**
 * The x axis counts iterations: ticks at whole numbers only (1, 2, 5 × 10ᵏ steps),
 * even where trials sit at fractions between them, so "1.5" never labels an axis.
 */
export const WHOLE_INCRS = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000];
const wholeValues = (_u: uPlotType, vals: number[]) => vals.map((v) => (Number.isInteger(v) ? String(v) : ''));

/**
 * ρ's axis: always 0 … 1 (reject below 0, a perfect model at 1), widened to what the
 * trials reach but never past −1 … 2. A rejected trial can have ρ = −1000 (the error
 * rose far more than the model fell); on an axis to −1000 the thresholds that decide
 * λ (ρ_low, ρ_high near 0.25 and 0.75) would be one pixel apart. Points beyond the
 * range leave the plot downwards or upwards; the readout keeps their true value.
 */
export function rhoRange(min: number, max: number): [number, number] {
  const lo = Number.isFinite(min) ? Math.max(Math.min(min, 0), -1) : 0;
  const hi = Number.isFinite(max) ? Math.min(Math.max(max, 1), 2) : 1;
  return [lo, hi];
}

const LM_TITLE = `LM: <span style="color:${palette.lambda}">λ</span> (log) and <span style="color:${palette.rho}">ρ</span> per trial`;

/** Positive values only on a log scale: 0 (a converged error) is drawn at the floor. */
const floorLog = (v: number) => (v > 1e-16 ? v : 1e-16);

export class TracePlots {
  readonly errorHost = document.createElement('div');
  readonly trialHost = document.createElement('div');
  private errorPlot: uPlotType | null = null;
  private trialPlot: uPlotType | null = null;
  private data: PlotSeries | null = null;
  private cursorX = 0;
  private readonly ro: ResizeObserver;
  private U: UPlot | null = null;
  private readonly trialTitle: HTMLElement;

  constructor(
    host: HTMLElement,
    private readonly onSeek: (x: number) => void,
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
    box(`error <span style="color:${palette.residual}">‖r‖</span> per iteration (log scale)`, this.errorHost, 'error');
    this.trialTitle = box(LM_TITLE, this.trialHost, 'trials').querySelector('h3')!;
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
    if (this.errorPlot) this.errorPlot.setSize(this.size(this.errorHost));
    if (this.trialPlot) this.trialPlot.setSize(this.size(this.trialHost));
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

  private attachClick(u: uPlotType): void {
    u.over.addEventListener('click', (e) => {
      const x = u.posToVal((e as MouseEvent).offsetX, 'x');
      if (Number.isFinite(x)) this.onSeek(x);
    });
    u.over.style.cursor = 'pointer';
  }

  setData(d: PlotSeries): void {
    this.data = d;
    const U = this.U;
    if (!U) return;
    this.errorPlot?.destroy();
    this.trialPlot?.destroy();
    this.errorPlot = null;
    this.trialPlot = null;
    this.errorHost.textContent = '';
    this.trialHost.textContent = '';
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
    // The label sits right under the tick values (uPlot's default axis height leaves a gap).
    const xAxis = () =>
      axis({
        label: 'iteration',
        labelFont: font,
        labelSize: 16,
        labelGap: 0,
        size: 26,
        incrs: WHOLE_INCRS,
        values: wholeValues,
      });
    this.errorPlot = new U(
      {
        ...this.size(this.errorHost),
        legend: { show: false },
        cursor: { drag: { x: false, y: false }, points: { show: false } },
        scales: { x: xScale, y: { distr: 3 } },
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
        hooks: { draw: [this.cursorHook()] },
      },
      [d.x, d.error.map(floorLog)],
      this.errorHost,
    );
    this.attachClick(this.errorPlot);

    if (d.trialX.length === 0 && d.method && d.method.x.length > 0) {
      const m = d.method;
      this.trialTitle.innerHTML = m.title;
      this.trialHost.parentElement!.dataset.plot = 'method';
      const scales: uPlotType.Scales = { x: xScale };
      const axes: uPlotType.Axis[] = [xAxis()];
      m.series.forEach((s, k) => {
        const key = `s${k}`;
        scales[key] = s.log ? { distr: 3 } : { auto: true };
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
      this.trialPlot = new U(
        {
          ...this.size(this.trialHost),
          legend: { show: false },
          cursor: { drag: { x: false, y: false }, points: { show: false } },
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
          hooks: { draw: [this.cursorHook()] },
        },
        [m.x, ...m.series.map((s) => (s.log ? s.values.map((v) => (v === null ? null : floorLog(v))) : s.values))],
        this.trialHost,
      );
      this.attachClick(this.trialPlot);
    } else if (d.trialX.length === 0) {
      this.trialTitle.innerHTML = LM_TITLE;
      this.trialHost.parentElement!.dataset.plot = 'trials';
      const p = document.createElement('p');
      p.className = 'empty';
      p.textContent = d.emptyText ?? 'Only Levenberg–Marquardt has trials with a damping λ and a gain ratio ρ.';
      this.trialHost.appendChild(p);
    } else {
      this.trialTitle.innerHTML = LM_TITLE;
      this.trialHost.parentElement!.dataset.plot = 'trials';
      this.trialPlot = new U(
        {
          ...this.size(this.trialHost),
          legend: { show: false },
          cursor: { drag: { x: false, y: false }, points: { show: false } },
          // ρ's scale always spans 0 … 1, where the accept and λ-update thresholds lie, whatever the outliers.
          scales: { x: xScale, lambda: { distr: 3 }, rho: { auto: true, range: (_u, min, max) => rhoRange(min, max) } },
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
          hooks: { draw: [this.cursorHook()] },
        },
        [d.trialX, d.lambda.map((v) => (v === null ? null : floorLog(v))), d.rho],
        this.trialHost,
      );
      this.attachClick(this.trialPlot);
    }
  }

  setCursor(x: number): void {
    this.cursorX = x;
    this.errorPlot?.redraw(false, false);
    this.trialPlot?.redraw(false, false);
  }

  dispose(): void {
    this.ro.disconnect();
    this.errorPlot?.destroy();
    this.trialPlot?.destroy();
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
