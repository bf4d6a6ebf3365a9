/**
 * #/theta-space: the θ-space panel on its own page, with a solver, a scrubber over the
 * recorded trace and the conditioning at the cursor (σ_min, cond(J), the manipulability
 * ellipse's radii). Query (see ui/analysis-route-state.ts): chain (default arm2), target,
 * theta0, solver=lm|gn|gd|ccd, scaling=identity|marquardt and form=damped|trust-region
 * (LM), dofs=i,j (indices into θ), cursor (event index: a TracePlayer's). The solver and
 * LM's form are picked in the page too (theta-controls.ts). A click on the landscape
 * starts the solver there and writes theta0 into the link. window.kinelab.thetaSpace
 * exposes { panel, cursor, trace, setCursor } for the browser tests.
 */
import type { View, ViewContext } from '../view';
import type { Route } from '../../ui/route';
import { getSolver, isSolverKind } from '../../solvers/registry';
import { record } from '../../solvers/run';
import type { Trace } from '../../trace/trace';
import { TracePlayer } from '../../trace/player';
import { conditioningAt } from '../../analysis/conditioning';
import { createAnalysisClient } from '../../ui/analysis-client';
import { methodColors, methodLabels } from '../../explain/method-colors';
import { fmtDegrees, readAnalysisState } from '../../ui/analysis-route-state';
import { mountThetaSpacePanel, type ThetaSpacePanel } from '../../ui/theta-space/panel';
import '../../ui/theta-space/theta-space.css';
import { el } from '../../ui/el';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { thetaControls, THETA_SOLVERS } from './theta-controls';
import { t } from '../../i18n';
import { eventLabel } from '../../explain/describe';

const fmt = (v: number) =>
  !Number.isFinite(v)
    ? '∞'
    : v === 0
      ? '0'
      : Math.abs(v) >= 1e-3 && Math.abs(v) < 1e4
        ? v.toPrecision(4)
        : v.toExponential(2);

export function mount(ctx: ViewContext): View {
  const client = createAnalysisClient();
  let teardown: (() => void) | null = null;

  const open = (route: Route) => {
    teardown?.();
    const q = route.query;
    const page = el('div', 'theta-page');
    ctx.root.append(page);
    try {
      const w = t().thetaSpace;
      const state = readAnalysisState(q, 'arm2');
      const kind = q.get('solver') ?? 'lm';
      if (!isSolverKind(kind) || !THETA_SOLVERS.includes(kind))
        throw new Error(w.badSolver(kind, THETA_SOLVERS.join(', ')));
      const options: Record<string, unknown> = {};
      const scaling = q.get('scaling');
      if (scaling !== null) {
        if (scaling !== 'identity' && scaling !== 'marquardt') throw new Error(w.badScaling(scaling));
        options.scaling = scaling;
      }
      const form = q.get('form');
      if (form !== null) {
        if (form !== 'damped' && form !== 'trust-region') throw new Error(w.badForm(form));
        options.form = form;
      }
      const problem = state.problem;
      if (problem.n < 2) throw new Error(w.tooFewDofs(state.preset.id, String(problem.n)));
      let dofs: [number, number] = [problem.dofs[0], problem.dofs[1]];
      const dq = q.get('dofs');
      if (dq) {
        const d = dq.split(',').map(Number);
        if (d.length !== 2 || !d.every((k) => problem.dofs.includes(k)) || d[0] === d[1])
          throw new Error(w.badDofs(dq, Array.from(problem.dofs).join(', ')));
        dofs = [d[0], d[1]];
      }
      const solver = getSolver(kind).solver;
      let theta0 = state.theta0;
      let trace: Trace = record(solver, problem, theta0, options);
      const asked = Number(q.get('cursor') ?? trace.events.length - 1) || 0;
      /** The position in the trace: a cursor over its events, drawn on each move. */
      const playerAt = (t: Trace, at: number) => {
        const p = new TracePlayer(t);
        p.seek(at);
        p.on('change', () => show());
        return p;
      };
      let player = playerAt(trace, asked);

      const head = el('div', 'theta-head');
      const title = el('h2', undefined, w.title(state.preset.title, methodLabels[kind]));
      title.style.color = methodColors[kind];
      const scrub = el('input', 'theta-scrubber');
      scrub.type = 'range';
      scrub.min = '0';
      scrub.step = '1';
      scrub.setAttribute('aria-label', w.tracePosition);
      const where = el('span', 'theta-where');
      const controls = thetaControls(kind, form ?? 'damped', (key, value) => {
        const next = new URLSearchParams(route.query);
        next.set(key, value);
        // Another method's trace from the same start: the cursor goes to its end.
        next.delete('cursor');
        if (key === 'solver' && value !== 'lm') next.delete('form');
        ctx.replaceQuery(next);
        open({ path: route.path, query: next });
      });
      head.append(title, controls, scrub, where);
      const body = el('div', 'theta-body');
      const panelHost = el('div', 'theta-panel');
      const info = el('div', 'theta-info');
      body.append(panelHost, info);
      page.append(head, body);

      const writeLink = () => {
        const next = new URLSearchParams(route.query);
        next.set(
          'theta0',
          Array.from(theta0, (v, k) =>
            problem.skeleton.dofs[k].kind === 'rotation' ? fmtDegrees((v * 180) / Math.PI) : fmtDegrees(v),
          ).join(','),
        );
        next.set('cursor', String(player.index));
        ctx.replaceQuery(next);
      };

      const panel: ThetaSpacePanel = mountThetaSpacePanel(panelHost, {
        problem,
        trace,
        cursor: player.index,
        dofs,
        theta: theta0,
        client,
        onStartPose: (theta) => {
          theta0 = theta;
          trace = record(solver, problem, theta0, options);
          player.dispose();
          player = playerAt(trace, trace.events.length - 1);
          panel.setTrace(trace, player.index);
          show();
          writeLink();
        },
        onDofsChange: (d) => {
          dofs = d;
        },
      });

      /** What window.kinelab.thetaSpace holds now (a new record at every cursor move). */
      let hook: unknown = null;
      const show = () => {
        const cursor = player.index;
        scrub.max = String(trace.events.length - 1);
        scrub.value = String(cursor);
        const e = trace.events[cursor];
        where.textContent = w.where(
          String(cursor),
          String(trace.events.length - 1),
          String(e.iteration),
          eventLabel(e),
          fmt(e.error),
          t().analysis.statuses[trace.status],
        );
        panel.setCursor(cursor);
        // Conditioning at the cursor's pose: why GN jumps near the stretched arm and LM's λ helps.
        const c = conditioningAt(problem, e.theta);
        const ell = c.ellipsoids[0];
        const rows: [string, string][] = [
          ['σ_min(J)', fmt(c.sigmaMin)],
          ['σ_max(J)', fmt(c.sigmaMax)],
          ['cond(J) = σ_max/σ_min', fmt(c.cond)],
          [w.ellipseRadii, `${fmt(ell.radii[0])}, ${fmt(ell.radii[1])}`],
        ];
        if (e.type === 'lm-trial') {
          rows.push(
            ['λ', fmt(e.lambda)],
            ['ρ', fmt(e.rho)],
            ['μ = ‖DΔθ‖', fmt(e.mu)],
            [w.trial, e.accepted ? w.accepted : w.rejected],
          );
        }
        info.replaceChildren(
          ...rows.map(([k, v]) => {
            const r = el('div', 'theta-row');
            r.append(el('span', 'k', k), el('span', 'v', v));
            return r;
          }),
        );
        info.dataset.sigmaMin = String(c.sigmaMin);
        info.dataset.cond = String(c.cond);
        expose();
      };
      /** To event i (clamped); drawn even when the cursor is there already. */
      const setCursor = (i: number) => {
        if (!player.seek(Number.isFinite(i) ? i : 0)) show();
      };
      scrub.addEventListener('input', () => setCursor(Number(scrub.value)));
      const onKey = (ev: KeyboardEvent) => {
        if (ev.key === 'ArrowRight') player.next();
        else if (ev.key === 'ArrowLeft') player.prev();
      };
      page.addEventListener('keydown', onKey);
      const expose = () => {
        hook = { panel, cursor: player.index, trace, setCursor };
        exposeView('thetaSpace', hook);
      };
      show();
      teardown = () => {
        player.dispose();
        panel.dispose();
        page.remove();
        withdrawView('thetaSpace', hook);
      };
    } catch (e) {
      const box = el('div', 'ts-error', e instanceof Error ? e.message : String(e));
      box.setAttribute('role', 'alert');
      page.append(box);
      teardown = () => page.remove();
    }
  };
  open(ctx.route);
  return {
    update: (r) => open(r),
    unmount() {
      teardown?.();
      client.dispose();
    },
  };
}
