/**
 * The race's error plot: every method's error ‖r‖ against the shared measure on one
 * log-scale uPlot chart, a vertical line at the scrubber's position, and a click that
 * moves the scrubber. uPlot is loaded on first use so the race's first paint is fast.
 *
 * The curves can grow with the scrubber (`reveal`): each is drawn up to the scrubber's
 * position only, on axes fixed by the whole race so nothing jumps as they grow. The x axis
 * is linear, or logarithmic (an arcsinh scale: linear near 0, so the start at x = 0 has a
 * place, logarithmic beyond), and can be clipped at a position `max`, so the methods that
 * finish in a few iterations are not squeezed into the first few percent of the width.
 */
import type uPlotType from 'uplot';
import type { RaceSeries } from '../../analysis/race';
import { t } from '../../i18n';

type UPlot = typeof uPlotType;
let uplotPromise: Promise<UPlot> | null = null;
function loadUplot(): Promise<UPlot> {
  uplotPromise ??= Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]).then(([m]) => m.default);
  return uplotPromise;
}

/** 1, 2, 5 × 10ᵏ from 1 up: the x axis's tick steps. */
const WHOLE_INCRS = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000];

/** A log axis cannot show 0 (an exact hit): draw it at the floor. */
const FLOOR = 1e-16;

/** How the shared axis is drawn (a lesson step's view.raceAxis). */
export interface RaceAxis {
  readonly scale: 'linear' | 'log';
  /** Clip the axis at this position (the curves run on past it). */
  readonly max?: number;
  /** Draw each curve only up to the scrubber's position. */
  readonly reveal?: boolean;
}

/** 0, 1, 2, 5, 10, 20, 50, … up to `max`: the ticks of the logarithmic x axis. */
function logTicks(max: number): number[] {
  const out = [0];
  for (let d = 1; d <= max; d *= 10) for (const m of [1, 2, 5]) if (m * d <= max) out.push(m * d);
  return out;
}

/** The decades that hold every value (the y axis, fixed by the whole race). */
function decades(errors: readonly (readonly (number | null)[])[]): [number, number] {
  let lo = Infinity,
    hi = -Infinity;
  for (const ys of errors)
    for (const v of ys) {
      if (v === null) continue;
      const y = Math.max(v, FLOOR);
      if (y < lo) lo = y;
      if (y > hi) hi = y;
    }
  if (!(lo <= hi)) return [FLOOR, 1];
  const a = 10 ** Math.floor(Math.log10(lo));
  const b = 10 ** Math.ceil(Math.log10(hi));
  return [a, b > a ? b : a * 10];
}

export class RacePlot {
  private plot: uPlotType | null = null;
  private U: UPlot | null = null;
  private cursorX = 0;
  private pending: {
    series: RaceSeries;
    colours: string[];
    labels: string[];
    xLabel: string;
    axis: RaceAxis;
  } | null = null;
  private readonly ro: ResizeObserver;
  private disposed = false;

  constructor(
    private readonly host: HTMLElement,
    private readonly onSeek: (x: number) => void,
  ) {
    this.ro = new ResizeObserver(() => this.resize());
    this.ro.observe(host);
    void loadUplot().then((U) => {
      if (this.disposed) return;
      this.U = U;
      if (this.pending) this.build();
    });
  }

  setData(
    series: RaceSeries,
    colours: string[],
    labels: string[],
    xLabel: string,
    axis: RaceAxis = { scale: 'linear' },
  ): void {
    this.pending = { series, colours, labels, xLabel, axis };
    if (this.U) this.build();
  }

  setCursor(x: number): void {
    this.cursorX = x;
    if (this.plot && this.pending?.axis.reveal) this.plot.setData(this.data(), false);
    else this.plot?.redraw(false, false);
  }

  /** What the plot draws (for tests): per series, the last x it has a value at (−1: none). */
  get drawnTo(): number[] {
    const d = this.plot?.data;
    if (!d) return [];
    return d.slice(1).map((ys) => {
      for (let i = ys.length - 1; i >= 0; i--) if (ys[i] !== null && ys[i] !== undefined) return d[0][i];
      return -1;
    });
  }

  /** The x range the axis shows, [min, max] (for tests). */
  get xRange(): [number, number] | null {
    const s = this.plot?.scales.x;
    return s && s.min != null && s.max != null ? [s.min, s.max] : null;
  }

  /** Where position x falls across the plot's width, from 0 (left edge) to 1 (right edge), for tests. */
  xFraction(x: number): number {
    const u = this.plot;
    if (!u) return NaN;
    return u.valToPos(x, 'x') / (u.bbox.width / devicePixelRatio);
  }

  /** The series up to the scrubber (all of them without `reveal`), floored for the log axis. */
  private data(): uPlotType.AlignedData {
    const { series, axis } = this.pending!;
    const upTo = axis.reveal ? this.cursorX : Infinity;
    return [
      series.x,
      ...series.errors.map((ys) => ys.map((v, i) => (v === null || series.x[i] > upTo ? null : Math.max(v, FLOOR)))),
    ];
  }

  dispose(): void {
    this.disposed = true;
    this.ro.disconnect();
    this.plot?.destroy();
    this.plot = null;
  }

  private size(): { width: number; height: number } {
    // The host's height is fixed by CSS; only its width follows the layout (no resize loop).
    return { width: Math.max(200, this.host.clientWidth), height: Math.max(160, this.host.clientHeight - 34) };
  }

  private resize(): void {
    this.plot?.setSize(this.size());
  }

  private build(): void {
    const U = this.U!;
    const { series, colours, labels, xLabel, axis } = this.pending!;
    this.plot?.destroy();
    const data = this.data();
    const extent = series.x.length ? series.x[series.x.length - 1] : 1;
    const xMax = Math.max(1, Math.min(extent, axis.max ?? extent));
    const log = axis.scale === 'log';
    const yRange = decades(series.errors);
    const opts: uPlotType.Options = {
      ...this.size(),
      // Both ranges from the whole race, so the axes stay put while the curves grow.
      scales: {
        x: { time: false, range: [0, xMax], ...(log ? { distr: 4, asinh: 1 } : {}) },
        y: { distr: 3, log: 10, range: () => yRange },
      },
      axes: [
        // Iterations and evaluations are counts: whole-number ticks only (uPlot would also try 0.5 steps).
        {
          label: t().race.xAxis(xLabel, log, xMax < extent ? String(xMax) : null),
          stroke: '#1b2230',
          grid: { stroke: '#d5d9e1' },
          incrs: WHOLE_INCRS,
          ...(log ? { splits: () => logTicks(xMax) } : {}),
          values: (_u, vals) => vals.map((v) => (v == null ? '' : String(Math.round(Number(v))))),
        },
        {
          label: t().race.yAxis,
          stroke: '#1b2230',
          grid: { stroke: '#d5d9e1' },
          size: 60,
          // One tick per decade (uPlot's log axis would put nine in each).
          splits: (_u, _i, min, max) => {
            const out: number[] = [];
            const step = Math.max(1, Math.ceil((Math.log10(max) - Math.log10(min)) / 8));
            for (let e = Math.ceil(Math.log10(min)); e <= Math.floor(Math.log10(max)); e += step) out.push(10 ** e);
            return out;
          },
          values: (_u, vals) => vals.map((v) => (v == null ? '' : `1e${Math.round(Math.log10(Number(v)))}`)),
        },
      ],
      series: [
        { label: xLabel },
        ...labels.map((label, k) => ({
          label,
          stroke: colours[k],
          width: 2.5,
          points: { show: series.x.length < 60 },
        })),
      ],
      // Names and colours only: a live legend reads "CCD: --" for every method until the pointer is on the plot.
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      hooks: {
        draw: [
          (u: uPlotType) => {
            // The scrubber's position as a vertical line.
            const x = Math.round(u.valToPos(this.cursorX, 'x', true));
            const { ctx } = u;
            ctx.save();
            ctx.strokeStyle = '#1b2230';
            ctx.lineWidth = 1.5 * devicePixelRatio;
            ctx.setLineDash([6, 4]);
            ctx.beginPath();
            ctx.moveTo(x, u.bbox.top);
            ctx.lineTo(x, u.bbox.top + u.bbox.height);
            ctx.stroke();
            ctx.restore();
          },
        ],
      },
    };
    this.plot = new U(opts, data, this.host);
    this.plot.over.addEventListener('click', (e) => {
      const r = this.plot!.over.getBoundingClientRect();
      this.onSeek(this.plot!.posToVal(e.clientX - r.left, 'x'));
    });
  }
}
