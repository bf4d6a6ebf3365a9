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
 *   panel.setCursor(i); panel.setTrace(trace, i); panel.setProblem(problem, theta);
 *   await panel.ready();            // the current landscape is drawn
 *   panel.dispose();
 *
 * For tests and tooling the overlay canvas carries data-path-points (points drawn up to
 * the cursor) and data-cursor-px ("x,y" of the current iterate in CSS pixels), and the
 * root carries data-state = computing | ready | error.
 */
import type { Problem } from '../../solvers/problem';
import type { Trace } from '../../trace/trace';
import type { Landscape } from '../../analysis/landscape';
import { isoLevels, isoSegments } from '../../analysis/contours';
import { thetaPath, type ThetaPath } from '../../analysis/theta-path';
import { AnalysisCancelled, createAnalysisClient, type AnalysisClient } from '../analysis-client';
import { methodColors, methodShort } from '../race/method-colors';
import { viridis, lutCss } from './colormap';
import { Plane, degrees, periodOf, ticks } from './plane';
import './theta-space.css';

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
  /** A new problem (e.g. the target moved) or slice pose: recomputes the landscape. */
  setProblem(problem: Problem, theta?: ArrayLike<number>): void;
  setDofs(dofs: readonly [number, number]): void;
  /** Resolves once the latest requested landscape is drawn (rejects if it failed). */
  ready(): Promise<void>;
  dispose(): void;
}

const ISO_LEVELS = 12;
const REJECTED = '#b3261e';
const MARGIN = { left: 52, right: 12, top: 10, bottom: 38 };

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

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
  const pickA = el('select'), pickB = el('select');
  pickA.setAttribute('aria-label', 'DOF along the horizontal axis');
  pickB.setAttribute('aria-label', 'DOF along the vertical axis');
  const labelA = el('label', undefined, 'x:'), labelB = el('label', undefined, 'y:');
  labelA.append(pickA); labelB.append(pickB);
  const status = el('span', 'ts-status', '');
  bar.append(labelA, labelB, status);
  const stage = el('div', 'ts-stage');
  const base = el('canvas', 'ts-base');
  const overlay = el('canvas', 'ts-overlay');
  overlay.setAttribute('role', 'img');
  overlay.setAttribute('aria-label', 'θ-space landscape; click to start the solver from that pose');
  const readout = el('div', 'ts-readout');
  stage.append(base, overlay, readout);
  const legend = el('div', 'ts-legend');
  const errorBox = el('div', 'ts-error');
  root.append(bar, stage, legend, errorBox);
  container.appendChild(root);

  let landscape: Landscape | null = null;
  let segments: number[][] = [];
  let path: ThetaPath | null = null;
  let plane: Plane | null = null;
  let abort: AbortController | null = null;
  let readyPromise: Promise<void> = Promise.resolve();
  let disposed = false;
  let cssW = 0, cssH = 0, dpr = 1;

  function sliceFrom(theta?: ArrayLike<number>): Float64Array {
    const out = new Float64Array(problem.skeleton.dofCount);
    const src = theta ?? trace?.events[0]?.theta;
    if (src && src.length === out.length) for (let k = 0; k < out.length; k++) out[k] = Number.isFinite(src[k]) ? src[k] : 0;
    return out;
  }

  function fillPickers() {
    const moving = Array.from(problem.dofs);
    for (const [sel, value] of [[pickA, dofs[0]], [pickB, dofs[1]]] as const) {
      sel.replaceChildren(...moving.map((k) => {
        const o = el('option', undefined, problem.skeleton.dofs[k].name);
        o.value = String(k);
        return o;
      }));
      sel.value = String(value);
    }
    // A 2-DOF chain has nothing to pick; the pickers still name the axes.
    pickA.disabled = pickB.disabled = moving.length <= 2;
  }

  const onPick = () => {
    const a = Number(pickA.value), b = Number(pickB.value);
    if (a === b) { pickB.value = String(dofs[1] === a ? dofs[0] : dofs[1]); }
    const next: [number, number] = [a, Number(pickB.value)];
    if (next[0] === dofs[0] && next[1] === dofs[1]) return;
    dofs = next;
    options.onDofsChange?.(next);
    recompute();
  };
  pickA.addEventListener('change', onPick);
  pickB.addEventListener('change', onPick);

  function recompute() {
    abort?.abort();
    const ctrl = new AbortController();
    abort = ctrl;
    root.dataset.state = 'computing';
    status.textContent = 'computing the landscape…';
    errorBox.textContent = '';
    readyPromise = client.landscape(problem, { dofs, resolution, theta: slice }, {
      signal: ctrl.signal,
      onProgress: (d, t) => { if (!ctrl.signal.aborted) status.textContent = `computing the landscape… ${Math.round((100 * d) / t)} %`; },
    }).then(({ result, ms }) => {
      if (ctrl.signal.aborted || disposed) return;
      landscape = result;
      const levels = isoLevels(result.min, result.max, ISO_LEVELS);
      segments = levels.map((l) => isoSegments(result.values, result.nx, result.ny, l));
      status.textContent = `${result.nx} × ${result.ny} in ${ms.toFixed(0)} ms · min F = ${result.min.toExponential(2)}`;
      root.dataset.state = 'ready';
      rebuildPath();
      drawBase();
      drawOverlay();
      drawLegend();
    }, (e: unknown) => {
      if (e instanceof AnalysisCancelled || ctrl.signal.aborted || disposed) return;
      root.dataset.state = 'error';
      status.textContent = '';
      errorBox.textContent = e instanceof Error ? e.message : String(e);
      throw e;
    });
    // ready() callers see failures; the panel itself has already shown them.
    readyPromise.catch(() => {});
  }

  function rebuildPath() {
    path = trace ? thetaPath(trace, dofs, problem.dofs) : null;
  }

  function layout() {
    const r = stage.getBoundingClientRect();
    cssW = Math.max(1, Math.floor(r.width));
    cssH = Math.max(1, Math.floor(r.height));
    dpr = Math.min(window.devicePixelRatio || 1, 2);
    for (const c of [base, overlay]) {
      c.width = Math.round(cssW * dpr);
      c.height = Math.round(cssH * dpr);
    }
    const rect = { x: MARGIN.left, y: MARGIN.top, w: Math.max(10, cssW - MARGIN.left - MARGIN.right), h: Math.max(10, cssH - MARGIN.top - MARGIN.bottom) };
    const ranges = landscape ? landscape.ranges : [[-Math.PI, Math.PI], [-Math.PI, Math.PI]] as const;
    const rot = (k: number) => problem.skeleton.dofs[k].kind === 'rotation';
    plane = new Plane(rect, ranges, [periodOf(ranges[0], rot(dofs[0])), periodOf(ranges[1], rot(dofs[1]))]);
  }

  function drawBase() {
    layout();
    const ctx = base.getContext('2d');
    if (!ctx || !plane) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cssW, cssH);
    const { rect } = plane;
    if (landscape) {
      const { nx, ny, values, min, max } = landscape;
      // Colour by log F between a floor and the maximum (see contours.isoLevels for why log).
      const floor = Math.max(max * 1e-6, Number.MIN_VALUE);
      const l0 = Math.log(Math.max(min, floor)), l1 = Math.log(Math.max(max, floor * 1.0001));
      const img = new ImageData(nx, ny);
      for (let j = 0; j < ny; j++) {
        for (let i = 0; i < nx; i++) {
          const v = Math.log(Math.max(values[j * nx + i], floor));
          const t = l1 > l0 ? (v - l0) / (l1 - l0) : 0;
          const c = 3 * Math.max(0, Math.min(255, Math.round(t * 255)));
          // Image rows run top to bottom; θ_b grows upwards.
          const o = 4 * ((ny - 1 - j) * nx + i);
          img.data[o] = viridis[c]; img.data[o + 1] = viridis[c + 1]; img.data[o + 2] = viridis[c + 2]; img.data[o + 3] = 255;
        }
      }
      const tmp = document.createElement('canvas');
      tmp.width = nx; tmp.height = ny;
      tmp.getContext('2d')!.putImageData(img, 0, 0);
      ctx.imageSmoothingEnabled = true;
      ctx.drawImage(tmp, rect.x, rect.y, rect.w, rect.h);
      // Iso-lines: grid coordinates (i, j) → pixels.
      const sx = rect.w / (nx - 1), sy = rect.h / (ny - 1);
      ctx.lineWidth = 1;
      segments.forEach((seg, k) => {
        ctx.strokeStyle = k % 3 === 2 ? 'rgba(255,255,255,0.75)' : 'rgba(255,255,255,0.35)';
        ctx.beginPath();
        for (let s = 0; s < seg.length; s += 4) {
          ctx.moveTo(rect.x + seg[s] * sx, rect.y + rect.h - seg[s + 1] * sy);
          ctx.lineTo(rect.x + seg[s + 2] * sx, rect.y + rect.h - seg[s + 3] * sy);
        }
        ctx.stroke();
      });
    } else {
      ctx.fillStyle = '#e3e6ec';
      ctx.fillRect(rect.x, rect.y, rect.w, rect.h);
    }
    drawAxes(ctx);
  }

  function drawAxes(ctx: CanvasRenderingContext2D) {
    if (!plane) return;
    const { rect, ranges } = plane;
    ctx.strokeStyle = '#5b6478';
    ctx.lineWidth = 1;
    ctx.strokeRect(rect.x + 0.5, rect.y + 0.5, rect.w - 1, rect.h - 1);
    ctx.fillStyle = '#1b2230';
    ctx.font = '12px system-ui, sans-serif';
    const angleA = problem.skeleton.dofs[dofs[0]].kind === 'rotation', angleB = problem.skeleton.dofs[dofs[1]].kind === 'rotation';
    const fmt = (v: number, angle: boolean) => (angle ? degrees(v) : v.toFixed(2));
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    for (const t of ticks(ranges[0][0], ranges[0][1], angleA)) {
      const x = rect.x + ((t - ranges[0][0]) / (ranges[0][1] - ranges[0][0])) * rect.w;
      ctx.fillRect(x, rect.y + rect.h, 1, 4);
      ctx.fillText(fmt(t, angleA), x, rect.y + rect.h + 5);
    }
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (const t of ticks(ranges[1][0], ranges[1][1], angleB)) {
      const y = rect.y + rect.h - ((t - ranges[1][0]) / (ranges[1][1] - ranges[1][0])) * rect.h;
      ctx.fillRect(rect.x - 4, y, 4, 1);
      ctx.fillText(fmt(t, angleB), rect.x - 6, y);
    }
    ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    ctx.fillText(problem.skeleton.dofs[dofs[0]].name, rect.x + rect.w / 2, cssH - 1);
    ctx.save();
    ctx.translate(12, rect.y + rect.h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(problem.skeleton.dofs[dofs[1]].name, 0, 0);
    ctx.restore();
  }

  function drawOverlay() {
    const ctx = overlay.getContext('2d');
    if (!ctx || !plane) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cssW, cssH);
    overlay.dataset.pathPoints = '0';
    delete overlay.dataset.cursorPx;
    if (!path || path.points.length === 0) return;
    const pl = plane;
    const { rect } = pl;
    const colour = trace ? methodColors[trace.solver] : '#ffffff';
    const last = Math.max(0, Math.min(cursor, path.points.length - 1));
    ctx.save();
    ctx.beginPath();
    ctx.rect(rect.x, rect.y, rect.w, rect.h);
    ctx.clip();

    // LM trials up to the cursor: the trust region around the trial's start, the step, and × if rejected.
    const [kx, ky] = pl.scale();
    const trials = path.trials.filter((t) => t.event <= last);
    trials.forEach((t, k) => {
      const current = k === trials.length - 1;
      const cx = pl.px(t.centre[0]), cy = pl.py(t.centre[1]);
      const rx = t.radii[0] * kx, ry = t.radii[1] * ky;
      if (Number.isFinite(rx) && Number.isFinite(ry) && rx < 4 * rect.w && ry < 4 * rect.h) {
        ctx.beginPath();
        ctx.ellipse(cx, cy, Math.max(rx, 0.5), Math.max(ry, 0.5), 0, 0, 2 * Math.PI);
        ctx.lineWidth = current ? 2.5 : 1;
        ctx.setLineDash(t.accepted ? [] : [4, 3]);
        ctx.strokeStyle = t.accepted ? (current ? '#ffffff' : 'rgba(255,255,255,0.45)') : (current ? REJECTED : 'rgba(179,38,30,0.55)');
        ctx.stroke();
        ctx.setLineDash([]);
      }
      if (!t.accepted) {
        const tx = pl.px(t.trial[0]), ty = pl.py(t.trial[1]);
        if (!pl.jumps(t.centre[0], t.centre[1], t.trial[0], t.trial[1])) {
          ctx.beginPath();
          ctx.moveTo(cx, cy); ctx.lineTo(tx, ty);
          ctx.setLineDash([3, 3]);
          ctx.strokeStyle = REJECTED; ctx.lineWidth = 1.5;
          ctx.stroke();
          ctx.setLineDash([]);
        }
        const s = current ? 6 : 4;
        ctx.beginPath();
        ctx.moveTo(tx - s, ty - s); ctx.lineTo(tx + s, ty + s);
        ctx.moveTo(tx - s, ty + s); ctx.lineTo(tx + s, ty - s);
        ctx.strokeStyle = REJECTED; ctx.lineWidth = 2.5;
        ctx.stroke();
      }
    });

    // The path of iterates up to the cursor: a white casing under the method's colour reads on any part of the map.
    const pts = path.points;
    for (const [width, style] of [[5, 'rgba(255,255,255,0.9)'], [2.5, colour]] as const) {
      ctx.beginPath();
      for (let k = 0; k <= last; k++) {
        const p = pts[k];
        const x = pl.px(p.a), y = pl.py(p.b);
        if (k === 0 || pl.jumps(pts[k - 1].a, pts[k - 1].b, p.a, p.b)) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      }
      ctx.lineWidth = width; ctx.lineJoin = 'round'; ctx.strokeStyle = style;
      ctx.stroke();
    }
    // Iterates as dots at iteration ends; the start as a ring; the cursor as a large dot.
    ctx.fillStyle = colour;
    for (let k = 1; k < last; k++) {
      const p = pts[k];
      if (trace && !trace.events[k].endsIteration) continue;
      ctx.beginPath(); ctx.arc(pl.px(p.a), pl.py(p.b), 3, 0, 2 * Math.PI); ctx.fill();
    }
    const s0 = pts[0];
    ctx.beginPath(); ctx.arc(pl.px(s0.a), pl.py(s0.b), 6, 0, 2 * Math.PI);
    ctx.lineWidth = 2.5; ctx.strokeStyle = '#ffffff'; ctx.stroke();
    const cur = pts[last];
    const cx = pl.px(cur.a), cy = pl.py(cur.b);
    ctx.beginPath(); ctx.arc(cx, cy, 6.5, 0, 2 * Math.PI);
    ctx.fillStyle = colour; ctx.fill();
    ctx.lineWidth = 2; ctx.strokeStyle = '#ffffff'; ctx.stroke();
    ctx.restore();
    overlay.dataset.pathPoints = String(last + 1);
    overlay.dataset.cursorPx = `${cx.toFixed(1)},${cy.toFixed(1)}`;
  }

  function drawLegend() {
    const parts: string[] = [];
    if (landscape) {
      const stops = [0, 0.25, 0.5, 0.75, 1].map((t) => lutCss(viridis, t)).join(', ');
      parts.push(`<span><span class="swatch" style="background:linear-gradient(90deg, ${stops})"></span>F(θ) = ½‖f(θ) − x̃‖², log scale, ${fmtSci(Math.max(landscape.min, landscape.max * 1e-6))} … ${fmtSci(landscape.max)}; white lines: iso-levels</span>`);
    }
    if (trace) {
      parts.push(`<span><span class="swatch" style="background:${methodColors[trace.solver]}"></span>${methodShort[trace.solver]} iterates (ring: start)</span>`);
      if (path && path.trials.length) {
        const shape = path.trials.some((t) => !t.circle) ? 'ellipse ‖DΔθ‖ ≤ μ (Marquardt D)' : 'circle ‖Δθ‖ ≤ μ (D = I)';
        parts.push(`<span><span class="swatch" style="border:2px solid #fff;background:#444"></span>trust region, ${shape}</span>`);
        parts.push(`<span style="color:${REJECTED}">× rejected trial (ρ too small)</span>`);
      }
    }
    parts.push('<span>click: start from that pose</span>');
    legend.innerHTML = parts.join('');
  }

  const fmtSci = (v: number) => (v === 0 ? '0' : v.toExponential(1));

  // Hover: θ and F under the pointer; click: the start pose.
  const thetaAt = (e: MouseEvent): [number, number] | null => {
    if (!plane) return null;
    const r = overlay.getBoundingClientRect();
    return plane.theta(e.clientX - r.left, e.clientY - r.top);
  };
  const onMove = (e: MouseEvent) => {
    const th = thetaAt(e);
    if (!th || !landscape) { readout.style.display = 'none'; return; }
    const { nx, ny, ranges, values } = landscape;
    const i = Math.round(((th[0] - ranges[0][0]) / (ranges[0][1] - ranges[0][0])) * (nx - 1));
    const j = Math.round(((th[1] - ranges[1][0]) / (ranges[1][1] - ranges[1][0])) * (ny - 1));
    const F = values[Math.max(0, Math.min(ny - 1, j)) * nx + Math.max(0, Math.min(nx - 1, i))];
    const r = overlay.getBoundingClientRect();
    const fa = problem.skeleton.dofs[dofs[0]].kind === 'rotation' ? degrees(th[0]) : th[0].toFixed(3);
    const fb = problem.skeleton.dofs[dofs[1]].kind === 'rotation' ? degrees(th[1]) : th[1].toFixed(3);
    readout.textContent = `(${fa}, ${fb})  F ≈ ${F.toExponential(2)}`;
    readout.style.display = 'block';
    readout.style.left = `${Math.min(e.clientX - r.left + 12, cssW - 170)}px`;
    readout.style.top = `${Math.max(0, e.clientY - r.top - 26)}px`;
  };
  const onLeave = () => { readout.style.display = 'none'; };
  const onClick = (e: MouseEvent) => {
    const th = thetaAt(e);
    if (!th || !options.onStartPose) return;
    const theta = Float64Array.from(slice);
    theta[dofs[0]] = th[0];
    theta[dofs[1]] = th[1];
    options.onStartPose(theta);
  };
  overlay.addEventListener('mousemove', onMove);
  overlay.addEventListener('mouseleave', onLeave);
  overlay.addEventListener('click', onClick);

  const ro = new ResizeObserver(() => { drawBase(); drawOverlay(); });
  ro.observe(stage);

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
