/**
 * The log-log plot of the FD error max |J_FD − J_geom| against the step h (uPlot, loaded on
 * first use), central and forward differences both, with the current h marked: the
 * truncation slope on the right (2 central, 1 forward) and the round-off rise on the left.
 */
import type uPlotType from 'uplot';
import type { FdSweep } from '../../analysis/jacobian-compare';
import type { FdMode } from '../../solvers/jacobian-fd';
import { palette } from '../../explain/palette';
import { logTickLabels } from '../../ui/plots';
import { t } from '../../i18n';

type UPlot = typeof uPlotType;
let uplotPromise: Promise<UPlot> | null = null;
const loadUplot = (): Promise<UPlot> =>
  (uplotPromise ??= Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]).then(([m]) => m.default));

/** An exact zero (a step that happens to be exact) sits at the floor of the log axis. */
const FLOOR = 1e-17;
const floorLog = (v: number) => (v > FLOOR ? v : FLOOR);

export interface FdPlotData {
  readonly central: FdSweep;
  readonly forward: FdSweep;
  readonly h: number;
  readonly mode: FdMode;
  /** The error at h in the current mode. */
  readonly error: number;
}

export class FdErrorPlot {
  readonly element = document.createElement('div');
  private plot: uPlotType | null = null;
  private pending: FdPlotData | null = null;
  private disposed = false;

  constructor() {
    this.element.className = 'jac-plot';
    this.element.setAttribute('role', 'img');
  }

  show(d: FdPlotData): void {
    this.pending = d;
    this.element.setAttribute(
      'aria-label',
      t().playground.jacobians.plotLabel(
        d.central.best.h.toExponential(0),
        d.forward.best.h.toExponential(0),
        d.h.toExponential(1),
      ),
    );
    void loadUplot().then((U) => {
      if (this.disposed || this.pending !== d) return;
      this.draw(U, d);
    });
  }

  private draw(U: UPlot, d: FdPlotData): void {
    const w = t().playground.jacobians;
    const xs = d.central.points.map((p) => p.h);
    const data: uPlotType.AlignedData = [
      xs,
      d.central.points.map((p) => floorLog(p.error)),
      d.forward.points.map((p) => floorLog(p.error)),
      xs.map(() => null),
    ];
    // The current step as one marker, at the sample nearest to it in log h.
    let k = 0;
    for (let i = 1; i < xs.length; i++) if (Math.abs(Math.log(xs[i] / d.h)) < Math.abs(Math.log(xs[k] / d.h))) k = i;
    (data[0] as number[])[k] = d.h;
    (data[3] as (number | null)[])[k] = floorLog(d.error);
    if (this.plot) {
      this.plot.setData(data);
      return;
    }
    const width = Math.max(240, this.element.clientWidth || 320);
    const ticks = (_u: uPlotType, vals: number[]) => logTickLabels(vals);
    // h spans 11 decades: 1e-12, 1e-9, 1e-6, 1e-3.
    const everyThird = (_u: uPlotType, vals: number[]) =>
      vals.map((v) => {
        const e = Math.round(Math.log10(v));
        return e % 3 === 0 ? `1e${e}` : '';
      });
    // Grid lines at the powers of ten only (uPlot's log axis would also draw 2 … 9 × 10ᵏ).
    const decades = (_u: uPlotType, _axis: number, min: number, max: number) => {
      const out: number[] = [];
      for (let e = Math.ceil(Math.log10(min) - 1e-9); e <= Math.floor(Math.log10(max) + 1e-9); e++) out.push(10 ** e);
      return out;
    };
    this.plot = new U(
      {
        width,
        height: 170,
        legend: { show: true, live: false },
        padding: [8, 10, 0, 0],
        cursor: { show: false },
        scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
        axes: [
          {
            label: w.plotStep,
            splits: decades,
            values: everyThird,
            size: 40,
            labelSize: 14,
            font: '11px sans-serif',
            labelFont: '11px sans-serif',
          },
          {
            label: 'max |J_FD − J|',
            splits: decades,
            values: ticks,
            size: 44,
            labelSize: 16,
            font: '11px sans-serif',
            labelFont: '11px sans-serif',
          },
        ],
        series: [
          {},
          { label: w.plotCentral, stroke: palette.jacobian, width: 2 },
          { label: w.plotForward, stroke: palette.step, width: 2, dash: [5, 4] },
          {
            label: w.plotThis,
            stroke: palette.residual,
            width: 0,
            points: { show: true, size: 9, fill: palette.residual },
          },
        ],
      },
      data,
      this.element,
    );
  }

  dispose(): void {
    this.disposed = true;
    this.plot?.destroy();
    this.plot = null;
  }
}
