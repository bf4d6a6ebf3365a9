/**
 * The race view: the same chain, start pose and target solved by several methods (CCD,
 * GD, GN, LM), shown together with one colour per method (method-colors.ts):
 *  - a 3D view with every method's pose, overlaid as ghosts or split side by side;
 *  - one shared scrubber aligned by iteration, Jacobian evaluations or function
 *    evaluations (src/analysis/race.ts), moving every method at once: a PlaybackCursor
 *    over that x axis (frameTimeline(extent + 1)), one step per 250 ms when playing;
 *  - the error curves overlaid on one log plot (uPlot), with the scrubber's position;
 *  - a table of iterations, evaluations, final error and status;
 *  - dragging the target re-solves all of them (on the main thread: a race is a few
 *    short solves, well under a frame);
 *  - a batch over many random reachable targets in the analysis worker, with progress
 *    and cancel: success rates and iteration histograms.
 *
 *   const view = mountRaceView(container, { problem, theta0, contestants, client });
 *   view.setMeasure('function'); view.setPosition(5);
 *   view.update({ target: [1, 0.5, 0] });   // or { problem, theta0, contestants }
 *   view.dispose();
 *
 * For tests: the root has data-position and data-measure; each table row has
 * data-method and data-event (the event index shown for that method).
 *
 * The control bar is built in race-controls.ts, the table in race-table.ts and the batch
 * section in race-batch.ts; this file wires them to the solves, the scene and the plot.
 */
import type { Problem } from '../../solvers/problem';
import { frameTimeline, PlaybackCursor } from '../../trace/player';
import type { SolverKind } from '../../trace/trace';
import {
  eventAt,
  raceExtent,
  raceSeries,
  runRace,
  type AlignMeasure,
  type Race,
  type RaceContestant,
} from '../../analysis/race';
import { RaceScene, type RaceLayout } from '../../scene/race/race-scene';
import { createAnalysisClient, type AnalysisClient } from '../../ui/analysis-client';
import { methodColors, methodShort } from '../../explain/method-colors';
import { raceMeasureNames } from '../../explain/race-measures';
import { RacePlot } from '../../ui/race/race-plot';
import './race.css';
import { el } from '../../ui/el';
import { buildRaceControls } from './race-controls';
import { buildRaceTable, fmtError, type RaceTableRow } from './race-table';
import { mountRaceBatch } from './race-batch';
import { t } from '../../i18n';

export interface RaceViewOptions {
  readonly problem: Problem;
  readonly theta0: ArrayLike<number>;
  readonly contestants: readonly RaceContestant[];
  readonly client?: AnalysisClient;
  readonly measure?: AlignMeasure;
  readonly layout?: RaceLayout;
  /** Number of random targets for the batch (default 200). */
  readonly batchCount?: number;
  /** The shared cursor at first (clamped to the race's extent); absent = the end. */
  readonly position?: number;
  /** After a drag ends, with the new target (e.g. to put it in the URL). */
  onTargetChange?(target: [number, number, number]): void;
  /** The layout, the measure, the cursor or the batch size changed (to put them in the URL). */
  onStateChange?(state: RaceViewState): void;
}

/** What the view's controls set. */
export interface RaceViewState {
  readonly layout: RaceLayout;
  readonly measure: AlignMeasure;
  /** The shared cursor on the measure's axis, and that axis's last position. */
  readonly position: number;
  readonly extent: number;
  readonly batchCount: number;
  /** Whether the cursor is moving on by itself (the link may then be written less often). */
  readonly playing: boolean;
}

export interface RaceUpdate {
  readonly problem?: Problem;
  readonly theta0?: ArrayLike<number>;
  readonly target?: readonly [number, number, number];
  readonly contestants?: readonly RaceContestant[];
}

export interface RaceView {
  readonly element: HTMLElement;
  readonly race: Race;
  readonly position: number;
  update(next: RaceUpdate): void;
  setMeasure(measure: AlignMeasure): void;
  setPosition(x: number): void;
  setLayout(layout: RaceLayout): void;
  /** The target's position on the page (client pixels), for tests and tours. */
  targetOnPage(): [number, number];
  dispose(): void;
}

/** A private copy of the problem whose targets the view moves. */
function ownProblem(p: Problem): Problem {
  return { ...p, effectors: p.effectors.map((e) => ({ ...e, target: [e.target[0], e.target[1], e.target[2]] })) };
}

export function mountRaceView(container: HTMLElement, options: RaceViewOptions): RaceView {
  let problem = ownProblem(options.problem);
  let theta0 = Float64Array.from(options.theta0);
  let contestants = [...options.contestants];
  let measure: AlignMeasure = options.measure ?? 'iteration';
  let layout: RaceLayout = options.layout ?? 'overlay';
  const ownClient = !options.client;
  /** Set once the first solve is shown: from then on every change is told (onStateChange). */
  let built = false;
  let client: AnalysisClient | null = options.client ?? null;

  const root = el('div', 'race');
  const { bar, layoutSel, measureSel, back, play, fwd, scrub, posLabel } = buildRaceControls();

  const main = el('div', 'race-main');
  const sceneHost = el('div', 'race-scene');
  const side = el('div', 'race-side');
  const plotHost = el('div', 'race-plot');
  const table = el('table', 'race-table');
  side.append(plotHost, table);
  main.append(sceneHost, side);

  const batch = mountRaceBatch({
    root,
    count: options.batchCount ?? 200,
    problem: () => problem,
    theta0: () => theta0,
    contestants: () => contestants,
    client: () => (client ??= createAnalysisClient()),
    onCount: () => changed(),
  });
  root.append(bar, main, batch.element);
  container.appendChild(root);

  let scene = new RaceScene(
    sceneHost,
    problem.skeleton,
    problem.effectors[0].joint,
    contestants.map((c) => methodColors[c.kind]),
    {
      layout,
      onTargetDrag: (t, phase) => onDrag(t, phase),
    },
  );
  const plot = new RacePlot(plotHost, (x) => setPosition(x));

  let race: Race = { entries: [] };
  /** Steps of the measure a second while playing. */
  const PLAY_RATE = 4;
  let cursor = newCursor(0);

  /** The shared position over the x axis of the measure, 0 … extent; drawn on each move. */
  function newCursor(at: number): PlaybackCursor {
    const c = new PlaybackCursor(frameTimeline(raceExtent(race, measure) + 1), { rate: PLAY_RATE });
    c.seek(at);
    c.on('change', () => show());
    const playing = () => {
      play.textContent = c.playing ? '❚❚' : '▶';
      changed();
    };
    c.on('play', playing);
    c.on('pause', playing);
    return c;
  }

  function solveAll() {
    race = runRace(problem, theta0, contestants);
    buildTable();
    refreshScale();
  }

  function refreshScale() {
    const extent = raceExtent(race, measure);
    scrub.max = String(extent);
    if (cursor.length !== extent + 1) {
      // A new x axis (a re-solve, another measure): a cursor over it, at the same place and still playing if it was.
      const wasPlaying = cursor.playing;
      const at = Math.min(cursor.index, extent);
      cursor.dispose();
      cursor = newCursor(at);
      if (wasPlaying) cursor.play();
    }
    const s = raceSeries(race, measure);
    const colours = race.entries.map((e) => methodColors[e.kind]);
    plot.setData(
      s,
      colours,
      race.entries.map((e) => methodShort[e.kind]),
      raceMeasureNames[measure],
    );
    show();
  }

  let rows = new Map<SolverKind, RaceTableRow>();
  function buildTable() {
    rows = buildRaceTable(table, race);
  }

  function show() {
    const position = cursor.index;
    scrub.value = String(position);
    const extent = raceExtent(race, measure);
    posLabel.textContent = t().race.position(String(position), String(extent), raceMeasureNames[measure]);
    root.dataset.position = String(position);
    root.dataset.measure = measure;
    const thetas: number[][] = [];
    race.entries.forEach((e) => {
      const k = eventAt(e, measure, position);
      const ev = e.trace.events[k];
      thetas.push(ev.theta);
      const r = rows.get(e.kind);
      if (r) {
        r.row.dataset.event = String(k);
        r.now.textContent = fmtError(ev.error);
        r.row.classList.toggle('finished', k === e.trace.events.length - 1);
      }
    });
    scene.setPoses(thetas);
    scene.setTarget(problem.effectors[0].target);
    plot.setCursor(position);
    changed();
  }

  /** Tells the page what the controls now show; quiet until the view is built. */
  function changed() {
    if (!built || !options.onStateChange) return;
    const extent = raceExtent(race, measure);
    const { index: position, playing } = cursor;
    options.onStateChange({ layout, measure, position, extent, batchCount: batch.count, playing });
  }

  /** To position x of the measure (rounded, clamped); drawn even when the cursor is there already. */
  function setPosition(x: number) {
    if (!cursor.seek(Number.isFinite(x) ? Math.round(x) : 0)) show();
  }

  // Dragging the target: re-solve all methods once per frame, show where each ends.
  let pendingTarget: [number, number, number] | null = null;
  let dragRaf = 0;
  function onDrag(t: [number, number, number], phase: 'move' | 'end') {
    pendingTarget = t;
    if (phase === 'end') {
      cancelAnimationFrame(dragRaf);
      dragRaf = 0;
      applyTarget();
      options.onTargetChange?.(t);
      return;
    }
    if (!dragRaf)
      dragRaf = requestAnimationFrame(() => {
        dragRaf = 0;
        applyTarget();
      });
  }
  function applyTarget() {
    if (!pendingTarget) return;
    const t = pendingTarget;
    pendingTarget = null;
    const e = problem.effectors[0];
    e.target[0] = t[0];
    e.target[1] = t[1];
    e.target[2] = t[2];
    solveAll();
    setPosition(raceExtent(race, measure));
  }

  // Playing from the end starts again from 0; playing stops at the end.
  const togglePlay = () => cursor.toggle();

  layoutSel.value = layout;
  measureSel.value = measure;
  layoutSel.addEventListener('change', () => {
    layout = layoutSel.value as RaceLayout;
    scene.setLayout(layout);
    changed();
  });
  measureSel.addEventListener('change', () => setMeasure(measureSel.value as AlignMeasure));
  scrub.addEventListener('input', () => setPosition(Number(scrub.value)));
  back.addEventListener('click', () => cursor.prev());
  fwd.addEventListener('click', () => cursor.next());
  play.addEventListener('click', togglePlay);
  const onKey = (e: KeyboardEvent) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== 'range') return;
    if (e.target instanceof HTMLSelectElement) return;
    if (e.key === 'ArrowLeft') {
      cursor.prev();
      e.preventDefault();
    } else if (e.key === 'ArrowRight') {
      cursor.next();
      e.preventDefault();
    } else if (e.key === 'Home') {
      cursor.first();
      e.preventDefault();
    } else if (e.key === 'End') {
      cursor.last();
      e.preventDefault();
    } else if (e.key === ' ' && !(e.target instanceof HTMLButtonElement)) {
      togglePlay();
      e.preventDefault();
    }
  };
  root.addEventListener('keydown', onKey);
  root.tabIndex = -1;

  function setMeasure(m: AlignMeasure) {
    // Keep the moment: move to the first position of the new measure at which the first method reaches the same event.
    const first = race.entries[0];
    const k = first ? eventAt(first, measure, cursor.index) : 0;
    measure = m;
    measureSel.value = m;
    refreshScale();
    if (first) {
      const next =
        m === 'iteration'
          ? first.counts.iteration[k]
          : m === 'jacobian'
            ? first.counts.jacobianEvaluations[k]
            : first.counts.functionEvaluations[k];
      setPosition(next);
    }
  }

  solveAll();
  setPosition(options.position ?? raceExtent(race, measure));
  built = true;

  return {
    element: root,
    get race() {
      return race;
    },
    get position() {
      return cursor.index;
    },
    update(next: RaceUpdate) {
      const kindsBefore = contestants.map((c) => c.kind).join();
      if (next.problem) problem = ownProblem(next.problem);
      if (next.theta0) theta0 = Float64Array.from(next.theta0);
      if (next.contestants) contestants = [...next.contestants];
      if (next.target) {
        const e = problem.effectors[0];
        e.target[0] = next.target[0];
        e.target[1] = next.target[1];
        e.target[2] = next.target[2];
      }
      if (next.problem || contestants.map((c) => c.kind).join() !== kindsBefore) {
        scene.dispose();
        scene = new RaceScene(
          sceneHost,
          problem.skeleton,
          problem.effectors[0].joint,
          contestants.map((c) => methodColors[c.kind]),
          {
            layout,
            onTargetDrag: (t, phase) => onDrag(t, phase),
          },
        );
      }
      solveAll();
      setPosition(raceExtent(race, measure));
    },
    setMeasure,
    setPosition,
    setLayout(l: RaceLayout) {
      layout = l;
      layoutSel.value = l;
      scene.setLayout(l);
      changed();
    },
    targetOnPage() {
      const [x, y] = scene.targetScreen();
      const r = scene.canvas.getBoundingClientRect();
      return [r.left + x, r.top + y];
    },
    dispose() {
      cursor.dispose();
      cancelAnimationFrame(dragRaf);
      batch.abort();
      if (ownClient) client?.dispose();
      scene.dispose();
      plot.dispose();
      root.remove();
    },
  };
}
