/**
 * #/race: the race view on a playground chain. Query (see ui/analysis-route-state.ts):
 *   chain, target, theta0, measure=iteration|jacobian|function, layout=overlay|split,
 *   methods=ccd,gd,gn,lm (any subset available in this build, in that order).
 * Dragging the target writes it back into the link. window.kinelab.race exposes the
 * view for the browser tests.
 */
import type { View, ViewContext } from '../view';
import type { Route } from '../../ui/route';
import { getSolver } from '../../solvers/registry';
import type { SolverKind } from '../../trace/trace';
import type { AlignMeasure, RaceContestant } from '../../analysis/race';
import { ALIGN_MEASURES } from '../../analysis/race';
import type { RaceLayout } from '../../scene/race/race-scene';
import { createAnalysisClient } from '../../ui/analysis-client';
import { linkErrorBox } from '../../ui/errors';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { mountRaceView, type RaceView } from './race-view';
import { fmtMetres, readAnalysisState } from '../../ui/analysis-route-state';

const RACE_KINDS: readonly SolverKind[] = ['ccd', 'gd', 'gn', 'lm'];
/** The race compares the methods at their defaults, with room for GD's slow tail. */
const RACE_OPTIONS: Partial<Record<SolverKind, Record<string, unknown>>> = {
  gd: { maxIterations: 200 },
  ccd: { maxIterations: 100 },
};

function contestantsFrom(q: URLSearchParams): RaceContestant[] {
  const asked = (q.get('methods') ?? RACE_KINDS.join(',')).split(',').filter(Boolean) as SolverKind[];
  for (const k of asked)
    if (!RACE_KINDS.includes(k))
      throw new Error(`link: methods=${q.get('methods')}: "${k}" is not one of ${RACE_KINDS.join(', ')}`);
  const kinds = RACE_KINDS.filter((k) => asked.includes(k));
  if (kinds.length === 0) throw new Error('link: methods= names no method; use some of ccd,gd,gn,lm');
  return kinds.map((kind) => {
    const e = getSolver(kind);
    return { kind, solver: e.solver, reset: e.reset, options: RACE_OPTIONS[kind] };
  });
}

export function mount(ctx: ViewContext): View {
  const build = (route: Route): RaceView => {
    const q = route.query;
    const state = readAnalysisState(q);
    const measure = (q.get('measure') ?? 'iteration') as AlignMeasure;
    if (!ALIGN_MEASURES.includes(measure))
      throw new Error(`link: measure=${measure} must be one of ${ALIGN_MEASURES.join(', ')}`);
    const layout = (q.get('layout') ?? 'overlay') as RaceLayout;
    if (layout !== 'overlay' && layout !== 'split') throw new Error(`link: layout=${layout} must be overlay or split`);
    return mountRaceView(ctx.root, {
      problem: state.problem,
      theta0: state.theta0,
      contestants: contestantsFrom(q),
      client,
      measure,
      layout,
      onTargetChange: (t) => {
        const next = new URLSearchParams(route.query);
        next.set('target', t.map(fmtMetres).join(','));
        ctx.replaceQuery(next);
      },
    });
  };
  const client = createAnalysisClient();
  let view: RaceView | null = null;
  let failed: View | null = null;
  const open = (route: Route) => {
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
    unmount() {
      view?.dispose();
      failed?.unmount();
      client.dispose();
      withdrawView('race', view);
    },
  };
}
