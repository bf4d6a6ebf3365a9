/**
 * The θ-space panel: the landscape F(θ) = ½‖f(θ) − x̃‖² over two DOFs as a heat map
 * with iso-lines (computed in the analysis worker), and the solver's iterates as a path
 * that follows the playback cursor. For LM each trial is drawn with its trust region
 * ‖DΔθ‖ ≤ μ (a circle for D = I, an ellipse for Marquardt's D), rejected trials as ×.
 * A click on the landscape proposes that point as the start pose.
 *
 *   const panel = mountThetaSpacePanel(container, {
 *     problem, trace, cursor: 0,
 *     dofs: [0, 1],                 // indices into θ; pickers appear for chains with more moving DOFs
 *     theta,                        // the pose the slice passes through (default: the trace's start)
 *     client,                       // a shared AnalysisClient (default: the panel makes its own)
 *     onStartPose: (theta) => …,    // a full pose vector, copy it if kept
 *   });
 *   panel.setCursor(i); panel.setTrace(trace, i); panel.setDofs(dofs); panel.setProblem(problem, theta);
 *   await panel.ready();            // the current landscape is drawn
 *   panel.dispose();
 *
 * For tests and tooling the overlay (.ts-overlay, an SVG over the plot area) carries
 * data-path-points (points drawn up to the cursor) and data-cursor-px ("x,y" of the
 * current iterate in CSS pixels of the plot area), and the root carries
 * data-state = computing | ready | error.
 *
 * Main-thread cost: the heat map is a canvas of one pixel per grid node (200 × 200)
 * scaled by CSS, the iso-lines and the path are SVG, and the axes are HTML
 * (plot-frame.ts). Two canvases the size of the panel cost 20–55 ms each per changed
 * frame in Chromium's software compositing (their pixels copied for the compositor),
 * and were reallocated on every redraw; now a landscape costs one putImageData of
 * 4·10⁴ pixels, a cursor move a few SVG nodes, and a resize only the overlay.
 *
 * The layers and the drawing of a landscape are in landscape-layers.ts, the legend's
 * markup in legend-markup.ts, the path overlay's in overlay-svg.ts.
 */
import type { Problem } from '../../solvers/problem';
import type { Trace } from '../../trace/trace';
import type { Landscape } from '../../analysis/landscape';
import { thetaPath, type ThetaPath } from '../../analysis/theta-path';
import { resolveGrid } from '../../analysis/grid';
import { AnalysisCancelled, createAnalysisClient, type AnalysisClient, type JobOutcome } from '../analysis-client';
import { methodColors } from '../../explain/method-colors';
import { viridis } from './colormap';
import { overlayMarkup } from './overlay-svg';
import { createLandscapeLayers, drawLandscape } from './landscape-layers';
import { legendMarkup } from './legend-markup';
import { Plane, degrees, periodOf } from './plane';
import { createPlotFrame } from './plot-frame';
import './theta-space.css';
import { el } from '../el';
import { t } from '../../i18n';

export interface ThetaSpaceOptions {
  readonly problem: Problem;
  readonly trace?: Trace | null;
  readonly cursor?: number;
  readonly dofs?: readonly [number, number];
  readonly theta?: ArrayLike<number>;
  /** Landscape nodes per axis (default 200). */
  readonly resolution?: number;
  readonly client?: AnalysisClient;
  onStartPose?(theta: Float64Array): void;
  /** Called when the user picks other DOFs. */
  onDofsChange?(dofs: [number, number]): void;
}

export interface ThetaSpacePanel {
  readonly element: HTMLElement;
  setCursor(index: number): void;
  setTrace(trace: Trace | null, cursor?: number): void;
  /**
   * A new problem (e.g. the target moved) or slice pose: recomputes the landscape.
   * Changes made in one task (setDofs and this, say) start one job in the worker, of
   * their sum (see recompute).
   */
  setProblem(problem: Problem, theta?: ArrayLike<number>): void;
  /** Other DOFs to show (kept only if both move in the problem setProblem gives next). */
  setDofs(dofs: readonly [number, number]): void;
  /** Resolves once the latest requested landscape is drawn (rejects if it failed). */
  ready(): Promise<void>;
  dispose(): void;
}

const ISO_LEVELS = 12;

export function mountThetaSpacePanel(container: HTMLElement, options: ThetaSpaceOptions): ThetaSpacePanel {
  let problem = options.problem;
  let trace = options.trace ?? null;
  let cursor = options.cursor ?? 0;
  let dofs: [number, number] = options.dofs ? [options.dofs[0], options.dofs[1]] : [problem.dofs[0], problem.dofs[1]];
  let slice: Float64Array = sliceFrom(options.theta);
  const resolution = options.resolution ?? 200;
  const ownClient = !options.client;
  const client = options.client ?? createAnalysisClient();

  const root = el('div', 'theta-space');
  root.dataset.state = 'computing';
  const bar = el('div', 'ts-bar');
  const pickA = el('select'),
    pickB = el('select');
  const w = t().thetaSpace;
  pickA.setAttribute('aria-label', w.horizontal);
  pickB.setAttribute('aria-label', w.vertical);
  const labelA = el('label', undefined, 'x:'),
    labelB = el('label', undefined, 'y:');
  labelA.append(pickA);
  labelB.append(pickB);
  const status = el('span', 'ts-status', '');
  bar.append(labelA, labelB, status);
  const stage = el('div', 'ts-stage');
  const frame = createPlotFrame();
  const plotArea = frame.plot;
  plotArea.setAttribute('role', 'img');
  plotArea.setAttribute('aria-label', w.landscape);
  const layers = createLandscapeLayers();
  const { base, iso, overlay } = layers;
  const readout = el('div', 'ts-readout');
  plotArea.append(base, iso, overlay, readout);
  stage.append(frame.element);
  const legend = el('div', 'ts-legend');
  const errorBox = el('div', 'ts-error');
  root.append(bar, stage, legend, errorBox);
  container.appendChild(root);

  let landscape: Landscape | null = null;
  let path: ThetaPath | null = null;
  let plane: Plane | null = null;
  let abort: AbortController | null = null;
  let readyPromise: Promise<void> = Promise.resolve();
  let disposed = false;
  /** The plot area's size in CSS pixels, from the ResizeObserver (reading it would force a layout). */
  let plotW = 0,
    plotH = 0;

  function sliceFrom(theta?: ArrayLike<number>): Float64Array {
    const out = new Float64Array(problem.skeleton.dofCount);
    const src = theta ?? trace?.events[0]?.theta;
    if (src && src.length === out.length)
      for (let k = 0; k < out.length; k++) out[k] = Number.isFinite(src[k]) ? src[k] : 0;
    return out;
  }

  function fillPickers() {
    const moving = Array.from(problem.dofs);
    for (const [sel, value] of [
      [pickA, dofs[0]],
      [pickB, dofs[1]],
    ] as const) {
      sel.replaceChildren(
        ...moving.map((k) => {
          const o = el('option', undefined, problem.skeleton.dofs[k].name);
          o.value = String(k);
          return o;
        }),
      );
      sel.value = String(value);
    }
    // A 2-DOF chain has nothing to pick; the pickers still name the axes.
    pickA.disabled = pickB.disabled = moving.length <= 2;
  }

  const onPick = () => {
    const a = Number(pickA.value),
      b = Number(pickB.value);
    if (a === b) {
      pickB.value = String(dofs[1] === a ? dofs[0] : dofs[1]);
    }
    const next: [number, number] = [a, Number(pickB.value)];
    if (next[0] === dofs[0] && next[1] === dofs[1]) return;
    dofs = next;
    options.onDofsChange?.(next);
    recompute();
  };
  pickA.addEventListener('change', onPick);
  pickB.addEventListener('change', onPick);

  /** Whether a landscape job is due at the end of this task (see recompute). */
  let due = false;

  /**
   * Asks for the landscape of the current problem, DOFs and slice. The job goes to the
   * worker at the end of the task (a microtask), so changes made together (a host that
   * sets the DOFs and the problem, a pick whose handler moves the host too) start one
   * job, of what they add up to, instead of one each that the next one cancels.
   */
  function recompute() {
    // The landscape being computed is stale now: stop it at once.
    abort?.abort();
    abort = null;
    root.dataset.state = 'computing';
    status.textContent = w.computing;
    errorBox.textContent = '';
    if (due) return;
    due = true;
    readyPromise = Promise.resolve().then(() => {
      due = false;
      return disposed ? undefined : startJob();
    });
    // ready() callers see failures; the panel itself has already shown them.
    readyPromise.catch(() => {});
  }

  function startJob(): Promise<void> {
    const ctrl = new AbortController();
    abort = ctrl;
    // The worker traces the iso-lines and colours the grid too: on the main thread, in code
    // that has not warmed up, the contours took 50–75 ms and the colours and path data 25–55 ms.
    let job: Promise<JobOutcome<Landscape>>;
    try {
      job = client.landscape(
        problem,
        { dofs, resolution, theta: slice, isoLevels: ISO_LEVELS, colourTable: viridis },
        {
          signal: ctrl.signal,
          onProgress: (d, t) => {
            if (!ctrl.signal.aborted) status.textContent = w.computingPercent(String(Math.round((100 * d) / t)));
          },
        },
      );
    } catch (e) {
      // A worker that cannot even be created: shown like one that fails to load.
      job = Promise.reject(e);
    }
    return job.then(
      ({ result, ms }) => {
        if (ctrl.signal.aborted || disposed) return;
        landscape = result;
        status.textContent = w.computed(
          String(result.nx),
          String(result.ny),
          ms.toFixed(0),
          result.min.toExponential(2),
        );
        root.dataset.state = 'ready';
        rebuildPath();
        drawBase();
        drawOverlay();
        drawLegend();
      },
      (e: unknown) => {
        if (e instanceof AnalysisCancelled || ctrl.signal.aborted || disposed) return;
        root.dataset.state = 'error';
        status.textContent = '';
        errorBox.textContent = e instanceof Error ? e.message : String(e);
        throw e;
      },
    );
  }

  function rebuildPath() {
    path = trace ? thetaPath(trace, dofs, problem.dofs) : null;
  }

  /** The θ plane the landscape (or, before it arrives, the grid it will have) spans, mapped onto the plot area. */
  function layout() {
    let ranges: readonly [readonly [number, number], readonly [number, number]] = [
      [-Math.PI, Math.PI],
      [-Math.PI, Math.PI],
    ];
    // A landscape of other DOFs (a new pair is being computed) does not give this plane's ranges.
    if (landscape && landscape.dofs[0] === dofs[0] && landscape.dofs[1] === dofs[1]) ranges = landscape.ranges;
    else {
      try {
        ranges = resolveGrid(problem, { dofs, resolution: 2, theta: slice }).ranges;
      } catch {
        /* shown by recompute's error */
      }
    }
    const rot = (k: number) => problem.skeleton.dofs[k].kind === 'rotation';
    // Two DOFs of one kind share a unit: draw them to the same scale, so a trust region
    // ‖Δθ‖ ≤ μ with D = I is a circle on screen, as the legend says, not an ellipse.
    const same = rot(dofs[0]) === rot(dofs[1]);
    const spanA = ranges[0][1] - ranges[0][0],
      spanB = ranges[1][1] - ranges[1][0];
    stage.classList.toggle('equal', same && spanA > 0 && spanB > 0);
    if (same && spanA > 0 && spanB > 0) stage.style.setProperty('--ts-aspect', String(spanA / spanB));
    frame.setAxes(
      { range: ranges[0], angle: rot(dofs[0]), name: problem.skeleton.dofs[dofs[0]].name },
      { range: ranges[1], angle: rot(dofs[1]), name: problem.skeleton.dofs[dofs[1]].name },
    );
    plane = new Plane({ x: 0, y: 0, w: Math.max(1, plotW), h: Math.max(1, plotH) }, ranges, [
      periodOf(ranges[0], rot(dofs[0])),
      periodOf(ranges[1], rot(dofs[1])),
    ]);
  }

  /** The θ plane's layout, then the heat map and the iso-lines. */
  function drawBase() {
    layout();
    drawLandscape(layers, landscape);
  }

  function drawOverlay() {
    if (!plane) return;
    const colour = trace ? methodColors[trace.solver] : '#ffffff';
    const t = trace;
    const m = overlayMarkup(path, plane, cursor, colour, (k) => !t || !!t.events[k]?.endsIteration);
    overlay.innerHTML = m.svg;
    overlay.dataset.pathPoints = String(m.points);
    if (m.cursor) overlay.dataset.cursorPx = `${m.cursor[0].toFixed(1)},${m.cursor[1].toFixed(1)}`;
    else delete overlay.dataset.cursorPx;
  }

  function drawLegend() {
    legend.innerHTML = legendMarkup(landscape, trace, path);
  }

  // Hover: θ and F under the pointer; click: the start pose.
  const thetaAt = (e: MouseEvent): [number, number] | null => {
    if (!plane) return null;
    const r = plotArea.getBoundingClientRect();
    return plane.theta(e.clientX - r.left, e.clientY - r.top);
  };
  const onMove = (e: MouseEvent) => {
    const th = thetaAt(e);
    if (!th || !landscape) {
      readout.style.display = 'none';
      return;
    }
    const { nx, ny, ranges, values } = landscape;
    const i = Math.round(((th[0] - ranges[0][0]) / (ranges[0][1] - ranges[0][0])) * (nx - 1));
    const j = Math.round(((th[1] - ranges[1][0]) / (ranges[1][1] - ranges[1][0])) * (ny - 1));
    const F = values[Math.max(0, Math.min(ny - 1, j)) * nx + Math.max(0, Math.min(nx - 1, i))];
    const r = plotArea.getBoundingClientRect();
    const fa = problem.skeleton.dofs[dofs[0]].kind === 'rotation' ? degrees(th[0]) : th[0].toFixed(3);
    const fb = problem.skeleton.dofs[dofs[1]].kind === 'rotation' ? degrees(th[1]) : th[1].toFixed(3);
    readout.textContent = `(${fa}, ${fb})  F ≈ ${F.toExponential(2)}`;
    readout.style.display = 'block';
    readout.style.left = `${Math.max(0, Math.min(e.clientX - r.left + 12, r.width - 170))}px`;
    readout.style.top = `${Math.max(0, e.clientY - r.top - 26)}px`;
  };
  const onLeave = () => {
    readout.style.display = 'none';
  };
  const onClick = (e: MouseEvent) => {
    const th = thetaAt(e);
    if (!th || !options.onStartPose) return;
    const theta = Float64Array.from(slice);
    theta[dofs[0]] = th[0];
    theta[dofs[1]] = th[1];
    options.onStartPose(theta);
  };
  plotArea.addEventListener('mousemove', onMove);
  plotArea.addEventListener('mouseleave', onLeave);
  plotArea.addEventListener('click', onClick);

  // Only the overlay is in pixels: a resize redraws it from the observer's size (no forced layout).
  const ro = new ResizeObserver((entries) => {
    const r = entries[entries.length - 1].contentRect;
    if (r.width === plotW && r.height === plotH) return;
    plotW = r.width;
    plotH = r.height;
    layout();
    drawOverlay();
  });
  ro.observe(plotArea);

  fillPickers();
  drawBase();
  recompute();

  return {
    element: root,
    setCursor(index: number) {
      cursor = index;
      drawOverlay();
    },
    setTrace(t: Trace | null, c?: number) {
      trace = t;
      if (c !== undefined) cursor = c;
      rebuildPath();
      drawOverlay();
      drawLegend();
    },
    setProblem(p: Problem, theta?: ArrayLike<number>) {
      problem = p;
      if (!problem.dofs.includes(dofs[0]) || !problem.dofs.includes(dofs[1])) dofs = [problem.dofs[0], problem.dofs[1]];
      slice = sliceFrom(theta);
      fillPickers();
      recompute();
    },
    setDofs(d: readonly [number, number]) {
      dofs = [d[0], d[1]];
      fillPickers();
      rebuildPath();
      recompute();
    },
    ready: () => readyPromise,
    dispose() {
      disposed = true;
      abort?.abort();
      ro.disconnect();
      if (ownClient) client.dispose();
      root.remove();
    },
  };
}
