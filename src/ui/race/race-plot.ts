/**
 * The race's error plot: every method's error ‖r‖ against the shared measure on one
 * log-scale uPlot chart, a vertical line at the scrubber's position, and a click that
 * moves the scrubber. uPlot is loaded on first use so the race's first paint is fast.
 */
import type uPlotType from 'uplot';
import type { RaceSeries } from '../../analysis/race';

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

export class RacePlot {
  private plot: uPlotType | null = null;
  private U: UPlot | null = null;
  private cursorX = 0;
  private pending: { series: RaceSeries; colours: string[]; labels: string[]; xLabel: string } | null = null;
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

  setData(series: RaceSeries, colours: string[], labels: string[], xLabel: string): void {
    this.pending = { series, colours, labels, xLabel };
    if (this.U) this.build();
  }

  setCursor(x: number): void {
    this.cursorX = x;
    this.plot?.redraw(false, false);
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
    const { series, colours, labels, xLabel } = this.pending!;
    this.plot?.destroy();
    const data: uPlotType.AlignedData = [
      series.x,
      ...series.errors.map((ys) => ys.map((v) => (v === null ? null : Math.max(v, FLOOR)))),
    ];
    const opts: uPlotType.Options = {
      ...this.size(),
      scales: { x: { time: false }, y: { distr: 3, log: 10 } },
      axes: [
        // Iterations and evaluations are counts: whole-number ticks only (uPlot would also try 0.5 steps).
        {
          label: xLabel,
          stroke: '#1b2230',
          grid: { stroke: '#d5d9e1' },
          incrs: WHOLE_INCRS,
          values: (_u, vals) => vals.map((v) => (v == null ? '' : String(Math.round(Number(v))))),
        },
        {
          label: 'error ‖r‖ (log)',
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
