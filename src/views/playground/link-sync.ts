/**
 * The playground's link: the state read from a route (a bad field is toasted and left
 * at its default) and written back at most once per WRITE_DELAY, so that playing or
 * holding a key does not rewrite the address on every frame, yet the address follows
 * the playback while it plays; a pause writes it at once (flush), so that a link copied
 * the next moment is the moment on screen.
 */
import type { Route } from '../../ui/route';
import type { ViewContext } from '../view';
import { readState, writeState, type PlaygroundState } from './url-state';
import { t } from '../../i18n';

/** The shortest time between two writes of the link while the state keeps changing (ms). */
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
    for (const p of problems) this.ctx.toast(t().playground.links.problem(p), 'error');
    return state;
  }

  /** Whether two states make the same link (and so show the same thing). */
  same(a: PlaygroundState, b: PlaygroundState): boolean {
    return writeState(a, this.base).toString() === writeState(b, this.base).toString();
  }

  private pending: (() => PlaygroundState) | null = null;
  private lastWrite = -Infinity;

  /**
   * Writes `state()` into the address: at once when the last write is WRITE_DELAY old,
   * else when it will be, with the state as it is then.
   */
  save(state: () => PlaygroundState): void {
    this.pending = state;
    if (this.timer) return;
    const wait = this.lastWrite + WRITE_DELAY - performance.now();
    if (wait <= 0) this.flush();
    else this.timer = window.setTimeout(() => this.flush(), wait);
  }

  /** Writes a pending state now (the playback paused: the link must hold this moment). */
  flush(): void {
    clearTimeout(this.timer);
    this.timer = 0;
    const state = this.pending;
    this.pending = null;
    if (!state || this.disposed) return;
    this.lastWrite = performance.now();
    this.ctx.replaceQuery(writeState(state(), this.base));
  }

  dispose(): void {
    this.disposed = true;
    clearTimeout(this.timer);
  }
}
