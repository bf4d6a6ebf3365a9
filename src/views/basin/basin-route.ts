/**
 * #/basin: two convergence-basin maps side by side. Query: chain (default arm2),
 * target, a and b (solvers, default gn and lm), res (start poses per axis, default 100),
 * maxIterations (default 100). A click on a cell opens its start pose in the playground
 * with the same solver and budget. window.kinelab.basin exposes the view for the tests.
 */
import type { View, ViewContext } from '../view';
import type { Route } from '../../ui/route';
import { isSolverKind } from '../../solvers/registry';
import type { SolverKind } from '../../trace/trace';
import { createAnalysisClient } from '../../ui/analysis-client';
import { linkErrorBox } from '../../ui/errors';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { fmtMetres, readAnalysisState, theta0Text } from '../../ui/analysis-route-state';
import { mountBasinView, type BasinView } from './basin-view';
import { t } from '../../i18n';

function kindOf(q: URLSearchParams, key: string, fallback: SolverKind): SolverKind {
  const v = q.get(key) ?? fallback;
  if (!isSolverKind(v) || v === 'two-joint') throw new Error(t().basin.badSolver(key, v));
  return v;
}

export function mount(ctx: ViewContext): View {
  const client = createAnalysisClient();
  let view: BasinView | null = null;
  let box: HTMLElement | null = null;
  const open = (route: Route) => {
    view?.dispose();
    box?.remove();
    view = null;
    box = null;
    const q = route.query;
    try {
      const state = readAnalysisState(q, 'arm2');
      const res = Number(q.get('res') ?? 100);
      if (!Number.isInteger(res) || res < 2 || res > 400) throw new Error(t().basin.badRes(q.get('res') ?? ''));
      const maxIterations = Number(q.get('maxIterations') ?? 100);
      if (!Number.isInteger(maxIterations) || maxIterations < 1)
        throw new Error(t().basin.badMaxIterations(q.get('maxIterations') ?? ''));
      const a = kindOf(q, 'a', 'gn'),
        b = kindOf(q, 'b', 'lm');
      const options = Object.fromEntries((['ccd', 'gd', 'gn', 'lm'] as const).map((k) => [k, { maxIterations }]));
      view = mountBasinView(ctx.root, {
        problem: state.problem,
        solvers: [a, b],
        client,
        resolution: res,
        theta: state.theta0,
        options,
        onSolverChange: (side, kind) => {
          const next = new URLSearchParams(route.query);
          next.set(side === 0 ? 'a' : 'b', kind);
          ctx.replaceQuery(next);
        },
        // The playground solves from that start as the map did: same chain, target, solver and iteration budget.
        onCellClick: (kind, theta) => {
          const q = new URLSearchParams();
          q.set('chain', state.preset.id);
          q.set('solver', kind);
          q.set('target', state.target.map(fmtMetres).join(','));
          q.set('theta0', theta0Text(state.preset, theta));
          q.set('o.maxIterations', String(maxIterations));
          ctx.navigate(`#/playground?${q.toString().replace(/%2C/gi, ',')}`);
        },
      });
    } catch (e) {
      box = linkErrorBox(ctx.root, e);
    }
    exposeView('basin', view);
  };
  open(ctx.route);
  return {
    update: (r) => open(r),
    unmount() {
      view?.dispose();
      box?.remove();
      client.dispose();
      withdrawView('basin', view);
    },
  };
}
