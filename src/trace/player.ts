/**
 * TracePlayer: a cursor over a recorded Trace. Playback never re-solves: stepping,
 * seeking, playing and scrubbing only move an index into trace.events, so they are
 * exact (every position shows exactly what the solver recorded) and instant.
 *
 * Granularity chooses the stops that next/prev/play visit:
 *  - 'event': every event (a CCD joint, an LM trial, a line-search evaluation, a
 *    two-joint phase);
 *  - 'iteration': the events that end an iteration (event.endsIteration), which
 *    includes the 'start' and 'end' events.
 * seek(index) goes to any event whatever the granularity (a scrubber).
 *
 * play() advances one stop every 1 / (rate · speed) seconds on an injectable clock,
 * so tests drive it with a fake clock; it catches up from the clock's time rather
 * than counting ticks, so a late timer never slows playback down. No DOM here: the
 * default clock is the global setTimeout, which a page, a worker and Node all have.
 */
import type { Trace, TraceEvent } from './trace';

export type Granularity = 'event' | 'iteration';

/** The time source and timer play() uses; times in milliseconds. */
export interface PlayerClock {
  now(): number;
  setTimeout(callback: () => void, ms: number): unknown;
  clearTimeout(handle: unknown): void;
}

export const systemClock: PlayerClock = {
  now: () => performance.now(),
  setTimeout: (callback, ms) => globalThis.setTimeout(callback, ms),
  clearTimeout: (handle) => globalThis.clearTimeout(handle as ReturnType<typeof globalThis.setTimeout>),
};

export interface PlayerOptions {
  readonly granularity?: Granularity;
  /** Stops per second at speed 1 (default 4). */
  readonly rate?: number;
  /** Speed multiplier (default 1). */
  readonly speed?: number;
  /** Whether play() at the last stop starts again from the first (default true). */
  readonly restartAtEnd?: boolean;
  readonly clock?: PlayerClock;
}

export interface PlayerChange {
  readonly index: number;
  readonly previous: number;
  readonly event: TraceEvent;
}

export interface PlayerEvents {
  /** The cursor moved. */
  change: PlayerChange;
  play: { readonly index: number };
  pause: { readonly index: number };
  /** Playing reached the last stop (then pause follows). */
  end: { readonly index: number };
  granularity: { readonly granularity: Granularity };
  speed: { readonly speed: number };
}

type Listener<K extends keyof PlayerEvents> = (payload: PlayerEvents[K]) => void;

export class PlayerError extends Error {
  override name = 'PlayerError';
}

export class TracePlayer {
  readonly trace: Trace;
  private _index = 0;
  private _granularity: Granularity;
  private _speed: number;
  private readonly rate: number;
  private readonly restartAtEnd: boolean;
  private readonly clock: PlayerClock;
  /** Event indices of the stops at each granularity, ascending. */
  private readonly stopsFor: Record<Granularity, Int32Array>;
  private _playing = false;
  private timer: unknown = null;
  /** While playing: the clock time and stop number that elapsed time is counted from. */
  private playStartTime = 0;
  private playStartStop = 0;
  private readonly listeners: { [K in keyof PlayerEvents]: Set<Listener<K>> } = {
    change: new Set(), play: new Set(), pause: new Set(), end: new Set(), granularity: new Set(), speed: new Set(),
  };

  constructor(trace: Trace, options: PlayerOptions = {}) {
    if (!trace || !Array.isArray(trace.events) || trace.events.length === 0) throw new PlayerError('a trace to play needs at least one event');
    this.trace = trace;
    this._granularity = options.granularity ?? 'event';
    checkGranularity(this._granularity);
    this.rate = options.rate ?? 4;
    if (!(this.rate > 0) || !Number.isFinite(this.rate)) throw new PlayerError(`rate must be a positive number of stops per second, got ${options.rate}`);
    this._speed = checkSpeed(options.speed ?? 1);
    this.restartAtEnd = options.restartAtEnd ?? true;
    this.clock = options.clock ?? systemClock;
    const all = Int32Array.from(trace.events, (_, i) => i);
    const ends: number[] = [];
    trace.events.forEach((e, i) => { if (e.endsIteration || i === 0 || i === trace.events.length - 1) ends.push(i); });
    this.stopsFor = { event: all, iteration: Int32Array.from(ends) };
  }

  // ---- State ---------------------------------------------------------------------

  /** Index of the current event in trace.events. */
  get index(): number { return this._index; }
  get event(): TraceEvent { return this.trace.events[this._index]; }
  get length(): number { return this.trace.events.length; }
  get granularity(): Granularity { return this._granularity; }
  get speed(): number { return this._speed; }
  get playing(): boolean { return this._playing; }
  /** The stops (event indices) at the current granularity. */
  get stops(): Int32Array { return this.stopsFor[this._granularity]; }
  /** Which stop the cursor is at, or the last stop before it (the cursor may sit between stops after a seek). */
  get stop(): number { return this.stopAtOrBefore(this._index); }
  get atStart(): boolean { return this._index === 0; }
  get atEnd(): boolean { return this._index === this.length - 1; }

  // ---- Moving the cursor -----------------------------------------------------------

  /** To the next stop; false (and no change) at the last one. */
  next(): boolean {
    const stops = this.stops;
    const k = this.stopAtOrBefore(this._index) + 1;
    if (k >= stops.length) return false;
    return this.go(stops[k]);
  }

  /** To the previous stop; false at the first. A cursor between two stops goes to the one before it. */
  prev(): boolean {
    const stops = this.stops;
    let k = this.stopAtOrBefore(this._index);
    if (stops[k] === this._index) k--;
    if (k < 0) return false;
    return this.go(stops[k]);
  }

  /** To event `index` exactly, clamped into the trace. */
  seek(index: number): boolean {
    if (!Number.isFinite(index)) throw new PlayerError(`seek needs an event index, got ${index}`);
    return this.go(Math.max(0, Math.min(this.length - 1, Math.trunc(index))));
  }

  /** To stop k of the current granularity, clamped. */
  seekStop(k: number): boolean {
    if (!Number.isFinite(k)) throw new PlayerError(`seekStop needs a stop number, got ${k}`);
    const stops = this.stops;
    return this.go(stops[Math.max(0, Math.min(stops.length - 1, Math.trunc(k)))]);
  }

  /** To the event that ends iteration `iteration` (0: the start), or the last event before it. */
  seekIteration(iteration: number): boolean {
    const ends = this.stopsFor.iteration;
    let best = ends[0];
    for (let i = 0; i < ends.length; i++) if (this.trace.events[ends[i]].iteration <= iteration) best = ends[i];
    return this.go(best);
  }

  first(): boolean { return this.go(0); }
  last(): boolean { return this.go(this.length - 1); }

  setGranularity(granularity: Granularity): void {
    checkGranularity(granularity);
    if (granularity === this._granularity) return;
    this._granularity = granularity;
    if (this._playing) { this.restartClock(); this.schedule(); }
    this.emit('granularity', { granularity });
  }

  setSpeed(speed: number): void {
    this._speed = checkSpeed(speed);
    if (this._playing) { this.restartClock(); this.schedule(); }
    this.emit('speed', { speed: this._speed });
  }

  // ---- Playing ---------------------------------------------------------------------

  play(): void {
    if (this._playing) return;
    if (this.atEnd) {
      if (!this.restartAtEnd) return;
      this.moveTo(0);
    }
    this._playing = true;
    this.restartClock();
    this.emit('play', { index: this._index });
    this.schedule();
  }

  pause(): void {
    if (!this._playing) return;
    this._playing = false;
    if (this.timer !== null) { this.clock.clearTimeout(this.timer); this.timer = null; }
    this.emit('pause', { index: this._index });
  }

  toggle(): void {
    if (this._playing) this.pause(); else this.play();
  }

  /** Stops playing and drops every listener. */
  dispose(): void {
    this.pause();
    for (const set of Object.values(this.listeners)) set.clear();
  }

  // ---- Listeners -------------------------------------------------------------------

  /** Adds a listener; returns the function that removes it. */
  on<K extends keyof PlayerEvents>(type: K, listener: Listener<K>): () => void {
    const set = this.listeners[type] as Set<Listener<K>>;
    set.add(listener);
    return () => set.delete(listener);
  }

  // ---- Internals -------------------------------------------------------------------

  private emit<K extends keyof PlayerEvents>(type: K, payload: PlayerEvents[K]): void {
    for (const l of [...(this.listeners[type] as Set<Listener<K>>)]) l(payload);
  }

  /** A move asked for by the user: while playing, playback carries on from there. */
  private go(index: number): boolean {
    const moved = this.moveTo(index);
    if (moved && this._playing) { this.restartClock(); this.schedule(); }
    return moved;
  }

  private moveTo(index: number): boolean {
    if (index === this._index) return false;
    const previous = this._index;
    this._index = index;
    this.emit('change', { index, previous, event: this.trace.events[index] });
    return true;
  }

  /** The largest k with stops[k] ≤ index (binary search; stops[0] = 0 always). */
  private stopAtOrBefore(index: number): number {
    const stops = this.stops;
    let lo = 0, hi = stops.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (stops[mid] <= index) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  private get interval(): number {
    return 1000 / (this.rate * this._speed);
  }

  private restartClock(): void {
    this.playStartTime = this.clock.now();
    this.playStartStop = this.stopAtOrBefore(this._index);
  }

  private schedule(): void {
    if (this.timer !== null) this.clock.clearTimeout(this.timer);
    const due = this.playStartTime + (this.stopAtOrBefore(this._index) - this.playStartStop + 1) * this.interval;
    this.timer = this.clock.setTimeout(() => this.tick(), Math.max(0, due - this.clock.now()));
  }

  private tick(): void {
    this.timer = null;
    if (!this._playing) return;
    // The stop due now: start stop + ⌊elapsed / interval⌋ (catching up after a late timer).
    const stops = this.stops;
    const elapsed = this.clock.now() - this.playStartTime;
    const k = Math.min(stops.length - 1, this.playStartStop + Math.floor(elapsed / this.interval + 1e-9));
    if (stops[k] > this._index) this.moveTo(stops[k]);
    if (k >= stops.length - 1) {
      this.emit('end', { index: this._index });
      this.pause();
      return;
    }
    this.schedule();
  }
}

function checkGranularity(g: string): asserts g is Granularity {
  if (g !== 'event' && g !== 'iteration') throw new PlayerError(`granularity must be 'event' or 'iteration', got "${g}"`);
}

function checkSpeed(speed: number): number {
  if (!(speed > 0) || !Number.isFinite(speed)) throw new PlayerError(`speed must be a positive number, got ${speed}`);
  return speed;
}
