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
 */
import type { Problem } from '../../solvers/problem';
import type { SolverKind } from '../../trace/trace';
import type { BasinMap } from '../../analysis/basin';
import { STATUS_CODES } from '../../analysis/status';
import { AnalysisCancelled, createAnalysisClient, type AnalysisClient } from '../analysis-client';
import { methodColors, methodLabels } from '../race/method-colors';
import { viridis, lutCss } from '../theta-space/colormap';
import { Plane, degrees, ticks } from '../theta-space/plane';
import './basin.css';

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
/** Failure colours, apart from the iteration scale: readable on a projector and in grey. */
const FAIL: Record<string, [number, number, number]> = {
  stalled: [150, 150, 150], diverged: [179, 38, 30], 'max-iterations': [30, 30, 30], unreachable: [230, 159, 0], running: [255, 255, 255],
};
const MARGIN = { left: 46, right: 8, top: 8, bottom: 34 };

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

interface Side {
  kind: SolverKind;
  readonly box: HTMLElement;
  readonly select: HTMLSelectElement;
  readonly canvas: HTMLCanvasElement;
  readonly progress: HTMLProgressElement;
  readonly status: HTMLElement;
  map: BasinMap | null;
  abort: AbortController | null;
  done: Promise<void>;
}

export function mountBasinView(container: HTMLElement, options: BasinViewOptions): BasinView {
  let problem = options.problem;
  const resolution = options.resolution ?? 100;
  const ownClient = !options.client;
  const client = options.client ?? createAnalysisClient();
  const root = el('div', 'basin');
  const grid = el('div', 'basin-grid');
  const legend = el('div', 'basin-legend');
  const cancelAll = el('button', 'basin-cancel', 'Cancel');
  root.append(grid, legend);
  container.appendChild(root);

  const sides: Side[] = options.solvers.map((kind, i) => {
    const box = el('section', 'basin-side');
    const head = el('div', 'basin-head');
    const select = el('select');
    select.setAttribute('aria-label', `Solver of map ${i + 1}`);
    for (const k of BASIN_KINDS) { const o = el('option', undefined, methodLabels[k]); o.value = k; select.append(o); }
    select.value = kind;
    const progress = el('progress');
    progress.max = 1;
    const status = el('span', 'basin-status');
    head.append(select, progress, status);
    const stage = el('div', 'basin-stage');
    const canvas = el('canvas');
    canvas.setAttribute('role', 'img');
    stage.append(canvas);
    box.append(head, stage);
    grid.append(box);
    const side: Side = { kind, box, select, canvas, progress, status, map: null, abort: null, done: Promise.resolve() };
    select.addEventListener('change', () => {
      side.kind = select.value as SolverKind;
      options.onSolverChange?.(i as 0 | 1, side.kind);
      compute(side);
    });
    return side;
  });
  legend.append(cancelAll);
  cancelAll.addEventListener('click', () => { for (const s of sides) s.abort?.abort(); });

  function compute(side: Side) {
    side.abort?.abort();
    const ctrl = new AbortController();
    side.abort = ctrl;
    side.map = null;
    side.box.dataset.method = side.kind;
    side.box.dataset.state = 'computing';
    delete side.box.dataset.success;
    side.box.style.setProperty('--method', methodColors[side.kind]);
    side.progress.value = 0;
    side.status.textContent = 'computing…';
    draw(side);
    side.done = client.basin(problem, { resolution, dofs: options.dofs, theta: options.theta }, { kind: side.kind, options: options.options?.[side.kind] }, {
      signal: ctrl.signal,
      onProgress: (d, t) => { side.progress.value = d / t; },
    }).then(({ result, ms }) => {
      if (ctrl.signal.aborted) return;
      side.map = result;
      side.box.dataset.state = 'ready';
      side.box.dataset.success = String(result.successRate);
      side.progress.value = 1;
      const fails = Object.entries(result.counts).filter(([k, v]) => k !== 'converged' && v > 0).map(([k, v]) => `${k} ${v}`).join(', ');
      side.status.textContent = `${(100 * result.successRate).toFixed(1)} % converge${fails ? ` · ${fails}` : ''} · ${(ms / 1000).toFixed(2)} s`;
      // The other map is redrawn only when the shared colour scale changed: each draw is
      // a main-thread task (software raster), and the page must stay responsive.
      const top = sharedTop();
      if (top !== drawnTop) { drawnTop = top; sides.forEach(draw); } else draw(side);
      drawLegend();
    }, (e: unknown) => {
      if (e instanceof AnalysisCancelled) {
        if (side.abort === ctrl) { side.box.dataset.state = 'cancelled'; side.status.textContent = 'cancelled'; }
        return;
      }
      side.box.dataset.state = 'error';
      side.status.textContent = e instanceof Error ? e.message : String(e);
    });
  }

  function draw(side: Side) {
    const stage = side.canvas.parentElement!;
    const w = Math.max(50, stage.clientWidth), h = Math.max(50, stage.clientHeight);
    const dpr = Math.min(window.devicePixelRatio || 1, 2);
    // Setting a canvas's size reallocates its backing store even when the size is the
    // same (a long task with software rendering): only resize when it really changed.
    const cw = Math.round(w * dpr), ch = Math.round(h * dpr);
    if (side.canvas.width !== cw) side.canvas.width = cw;
    if (side.canvas.height !== ch) side.canvas.height = ch;
    const ctx = side.canvas.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const size = Math.min(w - MARGIN.left - MARGIN.right, h - MARGIN.top - MARGIN.bottom);
    const rect = { x: MARGIN.left, y: MARGIN.top, w: size, h: size };
    const map = side.map;
    if (!map) { ctx.fillStyle = '#e3e6ec'; ctx.fillRect(rect.x, rect.y, rect.w, rect.h); return; }
    const { nx, ny } = map;
    const img = new ImageData(nx, ny);
    // One scale for both maps (so equal colours mean equal work), logarithmic so 3 vs 6 iterations differ as much as 30 vs 60.
    const logTop = Math.log1p(sharedTop());
    for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) {
      const k = j * nx + i;
      const st = STATUS_CODES[map.status[k]];
      let rgb: [number, number, number];
      if (st === 'converged') {
        // Few iterations dark, many bright: the basin's edge lights up where starts struggle.
        const c = 3 * Math.min(255, Math.round((255 * Math.log1p(map.iterations[k])) / logTop));
        rgb = [viridis[c], viridis[c + 1], viridis[c + 2]];
      } else rgb = FAIL[st] ?? FAIL.running;
      const o = 4 * ((ny - 1 - j) * nx + i);
      img.data[o] = rgb[0]; img.data[o + 1] = rgb[1]; img.data[o + 2] = rgb[2]; img.data[o + 3] = 255;
    }
    const tmp = document.createElement('canvas');
    tmp.width = nx; tmp.height = ny;
    tmp.getContext('2d')!.putImageData(img, 0, 0);
    // Each cell is one start pose: no smoothing, so a student sees the grid's resolution.
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(tmp, rect.x, rect.y, rect.w, rect.h);
    const plane = new Plane(rect, map.ranges);
    ctx.strokeStyle = methodColors[side.kind]; ctx.lineWidth = 3;
    ctx.strokeRect(rect.x - 1.5, rect.y - 1.5, rect.w + 3, rect.h + 3);
    ctx.fillStyle = '#1b2230'; ctx.font = '12px system-ui, sans-serif';
    const rot = (k: number) => problem.skeleton.dofs[k].kind === 'rotation';
    const fmt = (v: number, angle: boolean) => (angle ? degrees(v) : v.toFixed(2));
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    for (const t of ticks(map.ranges[0][0], map.ranges[0][1], rot(map.dofs[0]))) ctx.fillText(fmt(t, rot(map.dofs[0])), plane.px(t) , rect.y + rect.h + 4);
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (const t of ticks(map.ranges[1][0], map.ranges[1][1], rot(map.dofs[1]))) ctx.fillText(fmt(t, rot(map.dofs[1])), rect.x - 5, plane.py(t));
    ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    ctx.textBaseline = 'top';
    ctx.fillText(`start ${map.names[0]}`, rect.x + rect.w / 2, rect.y + rect.h + 18);
    ctx.save();
    ctx.translate(10, rect.y + rect.h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(`start ${map.names[1]}`, 0, 0);
    ctx.restore();
  }

  function drawLegend() {
    const top = Math.max(0, ...sides.map((s) => s.map?.maxIterations ?? 0));
    const stops = [0, 0.25, 0.5, 0.75, 1].map((t) => lutCss(viridis, t)).join(', ');
    const items = [`<span><span class="swatch wide" style="background:linear-gradient(90deg, ${stops})"></span>iterations to converge, log scale: 0 … ${top} (dark = fast)</span>`];
    for (const [k, c] of Object.entries(FAIL)) if (k !== 'running') items.push(`<span><span class="swatch" style="background:rgb(${c.join(',')})"></span>${k}</span>`);
    const text = el('div', 'basin-keys');
    text.innerHTML = items.join('');
    legend.replaceChildren(text, cancelAll);
  }

  /** The iteration count at the top of the shared colour scale. */
  function sharedTop(): number {
    return Math.max(1, ...sides.map((s) => s.map?.maxIterations ?? 0));
  }
  let drawnTop = sharedTop();

  const ro = new ResizeObserver(() => sides.forEach(draw));
  ro.observe(grid);
  drawLegend();
  sides.forEach(compute);

  return {
    element: root,
    setSolver(i: 0 | 1, kind: SolverKind) { sides[i].kind = kind; sides[i].select.value = kind; compute(sides[i]); },
    update(p: Problem) { problem = p; sides.forEach(compute); },
    cancel() { for (const s of sides) s.abort?.abort(); },
    ready: () => Promise.all(sides.map((s) => s.done)).then(() => undefined),
    dispose() {
      for (const s of sides) s.abort?.abort();
      ro.disconnect();
      if (ownClient) client.dispose();
      root.remove();
    },
  };
}
