/**
 * #/race: the race view on a playground chain. Query (see ui/analysis-route-state.ts):
 *   chain, target, theta0, methods=ccd,gd,gn,lm (any subset available in this build, in
 *   that order), and the view's controls (race-link.ts): measure, layout, t, batch.
 * What the controls set and the dragged target are written back into the link, so that
 * a copied link reopens the view as it is. window.kinelab.race exposes the view for the
 * browser tests.
 */
import type { View, ViewContext } from '../view';
import type { Route } from '../../ui/route';
import { getSolver } from '../../solvers/registry';
import type { SolverKind } from '../../trace/trace';
import type { RaceContestant } from '../../analysis/race';
import { createAnalysisClient } from '../../ui/analysis-client';
import { linkErrorBox } from '../../ui/errors';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { mountRaceView, type RaceView, type RaceViewState } from './race-view';
import { fmtMetres, readAnalysisState } from '../../ui/analysis-route-state';
import { readRaceLink, writeRaceLink } from './race-link';
import { t } from '../../i18n';

/** The shortest time between two writes of the link while the cursor plays (ms). */
const WRITE_DELAY = 120;

const RACE_KINDS: readonly SolverKind[] = ['ccd', 'gd', 'gn', 'lm'];
/** The race compares the methods at their defaults, with room for GD's slow tail. */
const RACE_OPTIONS: Partial<Record<SolverKind, Record<string, unknown>>> = {
  gd: { maxIterations: 200 },
  ccd: { maxIterations: 100 },
};

function contestantsFrom(q: URLSearchParams): RaceContestant[] {
  const asked = (q.get('methods') ?? RACE_KINDS.join(',')).split(',').filter(Boolean) as SolverKind[];
  for (const k of asked)
    if (!RACE_KINDS.includes(k)) throw new Error(t().race.badMethod(q.get('methods') ?? '', k, RACE_KINDS.join(', ')));
  const kinds = RACE_KINDS.filter((k) => asked.includes(k));
  if (kinds.length === 0) throw new Error(t().race.noMethod);
  return kinds.map((kind) => {
    const e = getSolver(kind);
    return { kind, solver: e.solver, reset: e.reset, options: RACE_OPTIONS[kind] };
  });
}

export function mount(ctx: ViewContext): View {
  const build = (route: Route): RaceView => {
    const q = route.query;
    const state = readAnalysisState(q);
    const { measure, layout, position, batchCount } = readRaceLink(q);
    /** The link as last written: the route's query with the target and the view's state over it. */
    let link = new URLSearchParams(q);
    let pending: RaceViewState | null = null;
    let lastWrite = -Infinity;
    let playing = false;
    persistLink = () => {
      if (pending) flush();
    };
    const flush = () => {
      clearTimeout(timer);
      timer = 0;
      if (pending) link = writeRaceLink(link, pending);
      pending = null;
      lastWrite = performance.now();
      ctx.replaceQuery(link);
    };
    return mountRaceView(ctx.root, {
      problem: state.problem,
      theta0: state.theta0,
      contestants: contestantsFrom(q),
      client,
      measure,
      layout,
      position,
      batchCount,
      onTargetChange: (t) => {
        link.set('target', t.map(fmtMetres).join(','));
        flush();
      },
      // At most every WRITE_DELAY (a drag or playing moves the cursor every frame), and at once on pause.
      onStateChange: (s) => {
        const paused = playing && !s.playing;
        playing = s.playing;
        pending = s;
        if (paused) flush();
        else if (!timer) timer = window.setTimeout(flush, Math.max(0, lastWrite + WRITE_DELAY - performance.now()));
      },
    });
  };
  const client = createAnalysisClient();
  let timer = 0;
  /** Writes the view's state the link has not yet taken (the shared cursor while it plays). */
  let persistLink = (): void => {};
  let view: RaceView | null = null;
  let failed: View | null = null;
  const open = (route: Route) => {
    clearTimeout(timer);
    timer = 0;
    view?.dispose();
    failed?.unmount();
    view = null;
    failed = null;
    try {
      view = build(route);
    } catch (e) {
      const box = linkErrorBox(ctx.root, e);
      failed = { unmount: () => box.remove() };
    }
    exposeView('race', view);
  };
  open(ctx.route);
  return {
    update: (route) => open(route),
    persist: () => persistLink(),
    unmount() {
      clearTimeout(timer);
      view?.dispose();
      failed?.unmount();
      client.dispose();
      withdrawView('race', view);
    },
  };
}
