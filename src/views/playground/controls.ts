/**
 * The parameter panel (chain, solver and its options, limits, overlays, camera), with
 * the solver menu read from the registry: the solvers that can take this chain's
 * problem (two-joint needs a grandparent base, …), and the one the link asks for even
 * when it cannot, with a toast that says why.
 */
import { chainPresets, type ChainPreset } from '../../explain/chains';
import { methodLabels } from '../../explain/method-colors';
import type { Problem } from '../../solvers/problem';
import { ParamsPanel, type ParamsPanelEvents } from '../../ui/params-panel';
import type { ViewContext } from '../view';
import { solverChoices } from './solver-host';
import type { PlaygroundState } from './url-state';
import { t } from '../../i18n';

export interface ControlsSpec {
  readonly preset: ChainPreset;
  readonly problem: Problem;
  readonly state: PlaygroundState;
  /** The solver's options after its defaults. */
  readonly options: Record<string, unknown>;
  readonly keyStep: number;
}

export function createControls(
  host: HTMLElement,
  ctx: ViewContext,
  spec: ControlsSpec,
  events: ParamsPanelEvents,
): ParamsPanel {
  const { preset, state } = spec;
  const choices = solverChoices(spec.problem);
  const solvers = choices
    .filter((c) => c.unsupported === null || c.kind === state.solver)
    .map((c) => ({ kind: c.kind, title: c.title }));
  const cannot = choices.find((c) => c.kind === state.solver)?.unsupported;
  if (cannot) ctx.toast(t().playground.solverCannot(methodLabels[state.solver], cannot), 'error');
  return new ParamsPanel(
    host,
    {
      chains: [...chainPresets(), ...(preset.bones === undefined ? [] : [preset])].map((c) => ({
        id: c.id,
        title: c.title,
      })),
      chain: preset.id,
      solvers: solvers.length ? solvers : [{ kind: state.solver, title: methodLabels[state.solver] }],
      solver: state.solver,
      options: spec.options,
      limits: state.limits,
      overlays: state.overlays,
      keyStep: spec.keyStep,
      thetaSpace: preset.skeleton.dofCount >= 2 ? state.thetaSpace : undefined,
    },
    events,
  );
}
