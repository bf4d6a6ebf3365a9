/**
 * The playground's link: the state read from a route (a bad field is toasted and left
 * at its default) and written back a moment after the last change, so that dragging or
 * playing does not rewrite the address on every frame.
 */
import type { Route } from '../../ui/route';
import type { ViewContext } from '../view';
import { readState, writeState, type PlaygroundState } from './url-state';

/** How long the link waits for the state to settle before it is written (ms). */
const WRITE_DELAY = 120;

export class LinkSync {
  private timer = 0;
  private disposed = false;

  /** `base`: the chain's own defaults, which the link leaves out. */
  constructor(
    private readonly ctx: ViewContext,
    private readonly base: PlaygroundState,
    private readonly dofCount: number,
  ) {}

  read(route: Route): PlaygroundState {
    const { state, problems } = readState(route.query, this.base, this.dofCount);
    for (const p of problems) this.ctx.toast(`Link: ${p}`, 'error');
    return state;
  }

  /** Whether two states make the same link (and so show the same thing). */
  same(a: PlaygroundState, b: PlaygroundState): boolean {
    return writeState(a, this.base).toString() === writeState(b, this.base).toString();
  }

  /** Writes `state()` into the address once changes have stopped for a moment. */
  save(state: () => PlaygroundState): void {
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => {
      if (!this.disposed) this.ctx.replaceQuery(writeState(state(), this.base));
    }, WRITE_DELAY);
  }

  dispose(): void {
    this.disposed = true;
    clearTimeout(this.timer);
  }
}
