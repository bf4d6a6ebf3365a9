/**
 * The convergence-basin view: two solvers side by side, each map coloured by the
 * iterations a start pose needed (viridis, few = dark) or by how it failed, computed
 * in the analysis worker with progress and cancel. This is where a student sees that
 * CCD and GN depend on the start and LM is robust.
 *
 *   const view = mountBasinView(container, { problem, solvers: ['gn', 'lm'], client, resolution: 100 });
 *   view.setSolver(0, 'ccd'); view.update(problem);   // recompute
 *   await view.ready();                               // both maps drawn
 *   view.cancel(); view.dispose();
 *
 * For tests: each side has data-method and data-state = computing | ready | cancelled | error,
 * and data-success (the converged share) when ready.
 *
 * Main-thread cost: each map is a canvas of one pixel per start pose (100 × 100), scaled
 * by CSS without smoothing, and the axes are HTML (plot-frame.ts). A canvas as large as
 * the map on screen cost 10–25 ms per map in every frame it changed, in Chromium's
 * software compositing (copying its pixels for the compositor), plus forced layouts to
 * size it; this way a result costs one putImageData of 10⁴ pixels, and a resize none.
 */
import type { Problem } from '../../solvers/problem';
import type { SolverKind } from '../../trace/trace';
import type { BasinMap } from '../../analysis/basin';
import { resolveGrid, type Grid } from '../../analysis/grid';
import { AnalysisCancelled, createAnalysisClient, type AnalysisClient } from '../../ui/analysis-client';
import { methodColors, methodLabels } from '../../explain/method-colors';
import { viridis, lutCss } from '../../ui/theta-space/colormap';
import { createPlotFrame, type PlotFrame } from '../../ui/theta-space/plot-frame';
import { FAIL, paintBasin } from './paint';
import { cellAt } from './cell-pose';
import './basin.css';
import { el } from '../../ui/el';
import { t } from '../../i18n';
import type { SolveStatus } from '../../trace/trace';

export interface BasinViewOptions {
  readonly problem: Problem;
  readonly solvers: readonly [SolverKind, SolverKind];
  readonly client?: AnalysisClient;
  /** Start poses per axis (default 100). */
  readonly resolution?: number;
  readonly dofs?: readonly [number, number];
  /** The pose every other DOF keeps (default θ = 0). */
  readonly theta?: ArrayLike<number>;
  /** Solver options per kind (e.g. maxIterations). */
  readonly options?: Partial<Record<SolverKind, Record<string, unknown>>>;
  onSolverChange?(side: 0 | 1, kind: SolverKind): void;
  /** A click on a cell of a drawn map: that cell's start pose (the full θ, radians/metres) and the map's solver. */
  onCellClick?(kind: SolverKind, theta: Float64Array): void;
}

export interface BasinView {
  readonly element: HTMLElement;
  setSolver(side: 0 | 1, kind: SolverKind): void;
  update(problem: Problem): void;
  cancel(): void;
  ready(): Promise<void>;
  dispose(): void;
}

const BASIN_KINDS: readonly SolverKind[] = ['ccd', 'gd', 'gn', 'lm'];
interface Side {
  kind: SolverKind;
  readonly box: HTMLElement;
  readonly select: HTMLSelectElement;
  readonly frame: PlotFrame;
  readonly canvas: HTMLCanvasElement;
  readonly progress: HTMLProgressElement;
  readonly status: HTMLElement;
  image: ImageData | null;
  map: BasinMap | null;
  abort: AbortController | null;
  done: Promise<void>;
}

export function mountBasinView(container: HTMLElement, options: BasinViewOptions): BasinView {
  let problem = options.problem;
  const resolution = options.resolution ?? 100;
  const ownClient = !options.client;
  const client = options.client ?? createAnalysisClient();
  const w = t().basin;
  const root = el('div', 'basin');
  const grid = el('div', 'basin-grid');
  const legend = el('div', 'basin-legend');
  const cancelAll = el('button', 'basin-cancel', w.cancel);
  root.append(grid, legend);
  container.appendChild(root);

  const sides: Side[] = options.solvers.map((kind, i) => {
    const box = el('section', 'basin-side');
    const head = el('div', 'basin-head');
    const select = el('select');
    select.setAttribute('aria-label', w.mapSolver(String(i + 1)));
    for (const k of BASIN_KINDS) {
      const o = el('option', undefined, methodLabels[k]);
      o.value = k;
      select.append(o);
    }
    select.value = kind;
    const progress = el('progress');
    progress.max = 1;
    const status = el('span', 'basin-status');
    head.append(select, progress, status);
    const stage = el('div', 'basin-stage');
    const frame = createPlotFrame();
    const canvas = el('canvas');
    canvas.setAttribute('role', 'img');
    canvas.title = w.clickCell;
    frame.plot.append(canvas);
    stage.append(frame.element);
    box.append(head, stage);
    grid.append(box);
    const side: Side = {
      kind,
      box,
      select,
      frame,
      canvas,
      progress,
      status,
      image: null,
      map: null,
      abort: null,
      done: Promise.resolve(),
    };
    canvas.addEventListener('click', (e) => {
      const theta = side.map && cellAt(side.map, canvas.getBoundingClientRect(), e.clientX, e.clientY);
      if (theta) options.onCellClick?.(side.kind, theta);
    });
    select.addEventListener('change', () => {
      side.kind = select.value as SolverKind;
      options.onSolverChange?.(i as 0 | 1, side.kind);
      compute(side);
    });
    return side;
  });
  legend.append(cancelAll);
  cancelAll.addEventListener('click', () => {
    for (const s of sides) s.abort?.abort();
  });
  /** Cancel can do something only while a map computes. */
  const updateCancel = () => {
    cancelAll.disabled = !sides.some((s) => s.box.dataset.state === 'computing');
  };

  /**
   * The axes before the worker answers: the grid the job will use, resolved here (cheap),
   * so the frame does not jump when the map arrives. Each cell is one start pose drawn
   * as a square, so the axis runs half a cell past the first and last node.
   */
  function showAxes(side: Side) {
    let g: Grid;
    try {
      g = resolveGrid(problem, { resolution, dofs: options.dofs, theta: options.theta });
    } catch {
      return;
    }
    const half = (k: 0 | 1, n: number) => (g.ranges[k][1] - g.ranges[k][0]) / (2 * (n - 1));
    const hx = half(0, g.nx),
      hy = half(1, g.ny);
    const rot = (k: number) => problem.skeleton.dofs[k].kind === 'rotation';
    side.frame.setAxes(
      { range: [g.ranges[0][0] - hx, g.ranges[0][1] + hx], angle: rot(g.dofs[0]), name: w.axis(g.names[0]) },
      { range: [g.ranges[1][0] - hy, g.ranges[1][1] + hy], angle: rot(g.dofs[1]), name: w.axis(g.names[1]) },
    );
  }

  // Progress bars are written at most once per frame: the worker reports every ~12 ms.
  let progressFrame = 0;
  const pendingProgress = new Map<Side, number>();
  const flushProgress = () => {
    progressFrame = 0;
    for (const [s, v] of pendingProgress) s.progress.value = v;
    pendingProgress.clear();
  };

  function compute(side: Side) {
    side.abort?.abort();
    const ctrl = new AbortController();
    side.abort = ctrl;
    side.map = null;
    side.box.dataset.method = side.kind;
    side.box.dataset.state = 'computing';
    delete side.box.dataset.success;
    side.box.style.setProperty('--method', methodColors[side.kind]);
    side.canvas.setAttribute('aria-label', w.mapLabel(methodLabels[side.kind]));
    side.progress.value = 0;
    side.status.textContent = w.computing;
    updateCancel();
    showAxes(side);
    paint(side);
    side.done = client
      .basin(
        problem,
        { resolution, dofs: options.dofs, theta: options.theta },
        { kind: side.kind, options: options.options?.[side.kind] },
        {
          signal: ctrl.signal,
          onProgress: (d, t) => {
            // A report of a job this side has already replaced must not move the new bar.
            if (ctrl.signal.aborted) return;
            pendingProgress.set(side, d / t);
            progressFrame ||= requestAnimationFrame(flushProgress);
          },
        },
      )
      .then(
        ({ result, ms }) => {
          if (ctrl.signal.aborted) return;
          pendingProgress.delete(side);
          side.map = result;
          side.box.dataset.state = 'ready';
          side.box.dataset.success = String(result.successRate);
          side.progress.value = 1;
          const statuses = t().analysis.statuses;
          const fails = (Object.entries(result.counts) as [SolveStatus, number][])
            .filter(([k, v]) => k !== 'converged' && v > 0)
            .map(([k, v]) => w.failCount(statuses[k], String(v)))
            .join(t().analysis.listSeparator);
          side.status.textContent = w.done((100 * result.successRate).toFixed(1), fails, (ms / 1000).toFixed(2));
          // The other map is repainted only when the shared colour scale changed.
          const top = sharedTop();
          if (top !== paintedTop) {
            paintedTop = top;
            sides.forEach(paint);
          } else paint(side);
          drawLegend();
          updateCancel();
        },
        (e: unknown) => {
          if (e instanceof AnalysisCancelled) {
            if (side.abort === ctrl) {
              side.box.dataset.state = 'cancelled';
              side.status.textContent = w.cancelled;
            }
            updateCancel();
            return;
          }
          side.box.dataset.state = 'error';
          side.status.textContent = e instanceof Error ? e.message : String(e);
          updateCancel();
        },
      );
  }

  /** The map into its canvas, one pixel per start pose; without a map the canvas is cleared (the plot's grey shows). */
  function paint(side: Side) {
    const ctx = side.canvas.getContext('2d');
    if (!ctx) return;
    const map = side.map;
    if (!map) {
      ctx.clearRect(0, 0, side.canvas.width, side.canvas.height);
      return;
    }
    const { nx, ny } = map;
    if (side.canvas.width !== nx) side.canvas.width = nx;
    if (side.canvas.height !== ny) side.canvas.height = ny;
    if (!side.image || side.image.width !== nx || side.image.height !== ny) side.image = ctx.createImageData(nx, ny);
    paintBasin(side.image, map, sharedTop());
    ctx.putImageData(side.image, 0, 0);
  }

  function drawLegend() {
    const top = Math.max(0, ...sides.map((s) => s.map?.maxIterations ?? 0));
    const stops = [0, 0.25, 0.5, 0.75, 1].map((t) => lutCss(viridis, t)).join(', ');
    const items = [
      `<span><span class="swatch wide" style="background:linear-gradient(90deg, ${stops})"></span>` +
        `${w.legendScale(String(top))}</span>`,
    ];
    const statuses = t().analysis.statuses;
    for (const [k, c] of Object.entries(FAIL) as [SolveStatus, readonly number[]][])
      if (k !== 'running')
        items.push(`<span><span class="swatch" style="background:rgb(${c.join(',')})"></span>${statuses[k]}</span>`);
    const text = el('div', 'basin-keys');
    text.innerHTML = items.join('');
    legend.replaceChildren(text, cancelAll);
  }

  /** The iteration count at the top of the shared colour scale. */
  function sharedTop(): number {
    return Math.max(1, ...sides.map((s) => s.map?.maxIterations ?? 0));
  }
  let paintedTop = sharedTop();

  drawLegend();
  sides.forEach(compute);

  return {
    element: root,
    setSolver(i: 0 | 1, kind: SolverKind) {
      sides[i].kind = kind;
      sides[i].select.value = kind;
      compute(sides[i]);
    },
    update(p: Problem) {
      problem = p;
      sides.forEach(compute);
    },
    cancel() {
      for (const s of sides) s.abort?.abort();
    },
    ready: () => Promise.all(sides.map((s) => s.done)).then(() => undefined),
    dispose() {
      for (const s of sides) s.abort?.abort();
      if (progressFrame) cancelAnimationFrame(progressFrame);
      if (ownClient) client.dispose();
      root.remove();
    },
  };
}
