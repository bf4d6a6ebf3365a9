/**
 * A PlayerClock that remembers when the cursor's next stop is due, so a view can draw
 * between two stops. A PlaybackCursor sets a timer only for its next stop (or, when
 * looping, for the wrap from the last to the first), so the latest timer set is due
 * at t_due = t_set + ms, and playback has come
 *
 *   φ = 1 − (t_due − t_now) / Δ
 *
 * of the way from the current stop to the next, Δ apart (1 / (rate · speed) s).
 * A timer that fires late (a busy page) lets φ run past 1 until it does: what is
 * drawn keeps the clock's time while the cursor's own stop catches up.
 */
import { systemClock, type PlayerClock } from '../../trace/player';

export class DueClock implements PlayerClock {
  private due = 0;

  constructor(private readonly base: PlayerClock = systemClock) {}

  now(): number {
    return this.base.now();
  }

  setTimeout(callback: () => void, ms: number): unknown {
    this.due = this.base.now() + ms;
    return this.base.setTimeout(callback, ms);
  }

  clearTimeout(handle: unknown): void {
    this.base.clearTimeout(handle);
  }

  /** φ for stops `intervalMs` apart, at least 0 (a timer set further off than one interval holds it at 0). */
  phase(intervalMs: number): number {
    const phi = 1 - (this.due - this.base.now()) / intervalMs;
    return phi > 0 ? phi : 0;
  }
}
