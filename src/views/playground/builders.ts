/**
 * The sidebar's two builders under the parameter panel: the chain editor and the
 * extra effectors. Each edit opens a new link, which rebuilds the page from it.
 */
import { chainPreset, DEFAULT_CHAIN, type ChainPreset } from '../../explain/chains';
import { chainOfLink } from '../../explain/custom-chain';
import type { Route } from '../../ui/route';
import type { Problem } from '../../solvers/problem';
import type { ViewContext } from '../view';
import { ChainEditor, customChainLink } from './chain-editor';
import { EffectorEditor } from './effector-editor';
import { baseState, writeState, type PlaygroundState } from './url-state';
import { t } from '../../i18n';

export interface BuilderSources {
  readonly preset: ChainPreset;
  /** Why the link's chain (chain=, bones=) or its effectors (eff=) could not be read. */
  readonly chainError: string | null;
  readonly effError: string | null;
  readonly problem: Problem;
  state(): PlaygroundState;
}

export function mountBuilders(after: HTMLElement, ctx: ViewContext, s: BuilderSources): void {
  const openChain = (bones: string) => {
    const { solver, target } = s.state();
    ctx.navigate(customChainLink(bones, solver, target));
  };
  const openEffectors = (eff: string) => {
    const next: PlaygroundState = { ...s.state(), eff, cursor: -1 };
    ctx.navigate(`#/playground?${writeState(next, baseState(s.preset)).toString()}`);
  };
  const chain = new ChainEditor(s.preset, s.chainError, { open: openChain });
  const effectors = new EffectorEditor(s.preset, s.state(), s.problem, s.effError, openEffectors);
  after.after(chain.element, effectors.element);
}

/** The chain a link asks for, or the default chain and why (toasted too) when the link's chain cannot be read. */
export function presetOfLink(route: Route, ctx: ViewContext): { preset: ChainPreset; error: string | null } {
  try {
    return { preset: chainOfLink(route.query), error: null };
  } catch (e) {
    const error = e instanceof Error ? e.message : String(e);
    ctx.toast(t().playground.chainFallback(error, DEFAULT_CHAIN), 'error');
    return { preset: chainPreset(DEFAULT_CHAIN), error };
  }
}
