/**
 * One playback cursor for every view: a position over a timeline of stops that
 * stepping, seeking, playing and scrubbing move. Playback never re-solves: a
 * position is an index into what was recorded (a trace's events, a clip's frames,
 * a race's shared x axis), so every position shows exactly what was recorded.
 *
 * Granularity chooses the stops that next/prev/play visit:
 *  - 'event': every position (a CCD joint, an LM trial, a line-search evaluation, a
 *    two-joint phase, a frame);
 *  - 'iteration': the positions that end an iteration (for a trace, the events with
 *    endsIteration, which include 'start' and 'end'); a timeline without iterations
 *    stops everywhere at both granularities.
 * seek(index) goes to any position whatever the granularity (a scrubber).
 *
 * play() advances one stop every 1 / (rate · speed) seconds on an injectable clock,
 * so tests drive it with a fake clock; it catches up from the clock's time rather
 * than counting ticks, so a late timer never slows playback down. At the last stop
 * it pauses, or with `loop` carries on from the first. No DOM here: the default
 * clock is the global setTimeout, which a page, a worker and Node all have.
 *
 * How a view uses it: build one cursor per recording (`new TracePlayer(trace)` for a
 * solver trace, `new PlaybackCursor(timeline)` for anything else, e.g.
 * `frameTimeline(frameCount)` for a clip, `stopsTimeline(events, stops)` for a lesson
 * step's own stops), subscribe with `on('change', …)` and draw the position there
 * (never in the button handlers), wire the playback bar's buttons and keys to
 * next/prev/first/last/toggle and its scrubber to seek, show `positionText()` beside
 * it, and call dispose() when the view unmounts. The view keeps no index of its own.
 */
import type { Trace, TraceEvent } from './trace';

// Timelines and their stops live in timeline.ts; re-exported so a view imports one module.
import { traceTimeline, type Granularity, type Timeline } from './timeline';
export * from './timeline';
// The clock and the listener types live beside this module; re-exported for the same reason.
import { systemClock, type PlayerClock } from './player-clock';
import { PlayerEmitter, type PlayerEvents, type PlayerListener } from './player-events';
export * from './player-clock';
export type { PlayerChange, PlayerEvents } from './player-events';

export interface PlayerOptions {
  readonly granularity?: Granularity;
  /** Stops per second at speed 1 (default 4). */
  readonly rate?: number;
  /** Speed multiplier (default 1). */
  readonly speed?: number;
  /** Whether play() at the last stop starts again from the first (default true). */
  readonly restartAtEnd?: boolean;
  /** Whether playing carries on from the first stop after the last instead of pausing (default false). */
  readonly loop?: boolean;
  readonly clock?: PlayerClock;
}

export class PlayerError extends Error {
  override name = 'PlayerError';
}

export class PlaybackCursor<E = number> {
  readonly timeline: Timeline<E>;
  private _index = 0;
  private _granularity: Granularity;
  private _speed: number;
  private readonly rate: number;
  private readonly restartAtEnd: boolean;
  private _loop: boolean;
  private readonly clock: PlayerClock;
  /** Positions of the stops at each granularity, ascending. */
  private readonly stopsFor: Readonly<Record<Granularity, Int32Array>>;
  private _playing = false;
  private timer: unknown = null;
  /** While playing: the clock time and stop number that elapsed time is counted from. */
  private playStartTime = 0;
  private playStartStop = 0;
  private readonly emitter = new PlayerEmitter<E>();

  constructor(timeline: Timeline<E>, options: PlayerOptions = {}) {
    if (!(timeline.length >= 1)) throw new PlayerError('a timeline to play needs at least one position');
    this.timeline = timeline;
    this._granularity = options.granularity ?? 'event';
    checkGranularity(this._granularity);
    this.rate = options.rate ?? 4;
    if (!(this.rate > 0) || !Number.isFinite(this.rate))
      throw new PlayerError(`rate must be a positive number of stops per second, got ${options.rate}`);
    this._speed = checkSpeed(options.speed ?? 1);
    this.restartAtEnd = options.restartAtEnd ?? true;
    this._loop = options.loop ?? false;
    this.clock = options.clock ?? systemClock;
    this.stopsFor = timeline.stops;
  }

  // ---- State ---------------------------------------------------------------------

  /** The current position (for a trace, the index into trace.events). */
  get index(): number {
    return this._index;
  }
  /** What is recorded at the current position. */
  get event(): E {
    return this.timeline.at(this._index);
  }
  get length(): number {
    return this.timeline.length;
  }
  get granularity(): Granularity {
    return this._granularity;
  }
  get speed(): number {
    return this._speed;
  }
  get playing(): boolean {
    return this._playing;
  }
  /** The stops (event indices) at the current granularity. */
  get stops(): Int32Array {
    return this.stopsFor[this._granularity];
  }
  /** Which stop the cursor is at, or the last stop before it (the cursor may sit between stops after a seek). */
  get stop(): number {
    return this.stopAtOrBefore(this._index);
  }
  get atStart(): boolean {
    return this._index === 0;
  }
  get atEnd(): boolean {
    return this._index === this.length - 1;
  }
  get loop(): boolean {
    return this._loop;
  }
  /** The iteration of the current position, or null for a timeline without iterations. */
  get iteration(): number | null {
    return this.timeline.iterationOf ? this.timeline.iterationOf(this._index) : null;
  }
  /** The number of iterations, or null for a timeline without iterations. */
  get iterations(): number | null {
    return this.timeline.iterationOf ? (this.timeline.iterations ?? null) : null;
  }

  /** Where the cursor is, for the bar: "iteration 2 of 9", or "12 of 65" for a timeline without iterations. */
  positionText(): string {
    const it = this.iteration,
      of = this.iterations;
    if (it === null || of === null) return `${this._index} of ${this.length - 1}`;
    return it === 0 ? `start (${of} iteration${of === 1 ? '' : 's'})` : `iteration ${it} of ${of}`;
  }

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

  /**
   * To the event that ends iteration `iteration` (0: the start), or the last before it;
   * on a timeline without iterations, to position `iteration`.
   */
  seekIteration(iteration: number): boolean {
    const ends = this.stopsFor.iteration;
    let best = ends[0];
    const of = this.timeline.iterationOf;
    if (!of) return this.seek(iteration);
    for (let i = 0; i < ends.length; i++) if (of(ends[i]) <= iteration) best = ends[i];
    return this.go(best);
  }

  first(): boolean {
    return this.go(0);
  }
  last(): boolean {
    return this.go(this.length - 1);
  }

  setGranularity(granularity: Granularity): void {
    checkGranularity(granularity);
    if (granularity === this._granularity) return;
    this._granularity = granularity;
    if (this._playing) {
      this.restartClock();
      this.schedule();
    }
    this.emit('granularity', { granularity });
  }

  setLoop(loop: boolean): void {
    this._loop = loop;
  }

  setSpeed(speed: number): void {
    this._speed = checkSpeed(speed);
    if (this._playing) {
      this.restartClock();
      this.schedule();
    }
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
    if (this.timer !== null) {
      this.clock.clearTimeout(this.timer);
      this.timer = null;
    }
    this.emit('pause', { index: this._index });
  }

  toggle(): void {
    if (this._playing) this.pause();
    else this.play();
  }

  /** Stops playing and drops every listener. */
  dispose(): void {
    this.pause();
    this.emitter.clear();
  }

  // ---- Listeners -------------------------------------------------------------------

  /** Adds a listener; returns the function that removes it. */
  on<K extends keyof PlayerEvents<E>>(type: K, listener: PlayerListener<E, K>): () => void {
    return this.emitter.on(type, listener);
  }

  // ---- Internals -------------------------------------------------------------------

  private emit<K extends keyof PlayerEvents<E>>(type: K, payload: PlayerEvents<E>[K]): void {
    this.emitter.emit(type, payload);
  }

  /** A move asked for by the user: while playing, playback carries on from there. */
  private go(index: number): boolean {
    const moved = this.moveTo(index);
    if (moved && this._playing) {
      this.restartClock();
      this.schedule();
    }
    return moved;
  }

  private moveTo(index: number): boolean {
    if (index === this._index) return false;
    const previous = this._index;
    this._index = index;
    this.emit('change', { index, previous, event: this.timeline.at(index) });
    return true;
  }

  /** The largest k with stops[k] ≤ index (binary search; stops[0] = 0 always). */
  private stopAtOrBefore(index: number): number {
    const stops = this.stops;
    let lo = 0,
      hi = stops.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (stops[mid] <= index) lo = mid;
      else hi = mid - 1;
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

  /** Looping: from the last stop back to the first, and on from there. */
  private wrap(): void {
    this.timer = null;
    if (!this._playing) return;
    this.moveTo(this.stops[0]);
    this.restartClock();
    this.schedule();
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
      if (this._loop && stops.length > 1) {
        // The last stop is shown for one interval, then the first, and the clock counts from there.
        this.timer = this.clock.setTimeout(() => this.wrap(), this.interval);
        return;
      }
      this.pause();
      return;
    }
    this.schedule();
  }
}

/** The cursor over a solver trace: positions are trace.events, `event` is the TraceEvent there. */
export class TracePlayer extends PlaybackCursor<TraceEvent> {
  readonly trace: Trace;

  constructor(trace: Trace, options: PlayerOptions = {}) {
    if (!trace || !Array.isArray(trace.events) || trace.events.length === 0) {
      throw new PlayerError('a trace to play needs at least one event');
    }
    super(traceTimeline(trace), options);
    this.trace = trace;
  }
}

function checkGranularity(g: string): asserts g is Granularity {
  if (g !== 'event' && g !== 'iteration')
    throw new PlayerError(`granularity must be 'event' or 'iteration', got "${g}"`);
}

function checkSpeed(speed: number): number {
  if (!(speed > 0) || !Number.isFinite(speed)) throw new PlayerError(`speed must be a positive number, got ${speed}`);
  return speed;
}
