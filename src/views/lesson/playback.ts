/**
 * Playback of a lesson step: one PlaybackCursor (src/trace/player.ts) over the step's
 * recorded trace, with the step's stops (positions.ts), and the model the playback
 * bar (src/ui/playback-bar.ts) reads. The cursor is the only position there is: the
 * view draws in `onMove` and reads `index`.
 *
 * A step's own cursor, a position from the link (`t`) and the position the cursor is
 * at when the granularity changes are always stops, so switching granularity or
 * opening a link never moves the cursor off the event it names.
 */
import type { LessonTrace } from '../../lessons';
import type { LessonRecord } from '../../lessons/trace';
import { PlaybackCursor, type Granularity, type PlayerClock } from '../../trace/player';
import type { PlaybackModel } from '../../ui/playback-bar';
import { prefersReducedMotion } from '../../ui/a11y/announcer';
import { describeStop, hasFinerEvents, stepTimeline } from './positions';
import { t } from '../../i18n';

/** Cursor positions per second while playing (one per second with reduced motion). */
const RATE = 3;
const REDUCED_RATE = 1;

export interface PlaybackHooks {
  /** The cursor moved to event `index` (by a key, the bar, a plot, or playing: then `playing`). */
  onMove(index: number, playing: boolean): void;
  /** Playing started or stopped. */
  onPlaying(playing: boolean): void;
  /** What a finer event is called for the step's method ("joint", "trial", …). */
  eventName(): string;
}

export class LessonPlayback {
  private cursor: PlaybackCursor<LessonRecord> | null = null;
  private trace: LessonTrace | null = null;
  private own = 0;
  private granularity_: Granularity = 'iteration';
  private speed_ = 1;
  private off: (() => void)[] = [];
  /** While play() starts: its move back to the start is part of playing. */
  private starting = false;

  /** `clock`: what playing counts time on (the system's by default; tests pass a fake one). */
  constructor(
    private readonly hooks: PlaybackHooks,
    private readonly clock?: PlayerClock,
  ) {}

  /**
   * A new recording (null: the step has none), standing at event `at`; `own` is the
   * step's own cursor. Nothing is reported: the view draws the new step itself.
   */
  load(trace: LessonTrace | null, granularity: Granularity, own: number, at: number): void {
    const resume = this.playing;
    this.drop();
    this.trace = trace;
    this.own = own;
    this.granularity_ = granularity;
    if (!trace || trace.events.length === 0) return;
    const cursor = new PlaybackCursor(stepTimeline(trace, [own, at]), {
      granularity,
      speed: this.speed_,
      rate: prefersReducedMotion() ? REDUCED_RATE : RATE,
      clock: this.clock,
    });
    cursor.seek(at);
    this.off = [
      cursor.on('change', ({ index }) => this.hooks.onMove(index, this.starting || cursor.playing)),
      cursor.on('play', () => this.hooks.onPlaying(true)),
      cursor.on('pause', () => this.hooks.onPlaying(false)),
    ];
    this.cursor = cursor;
    if (resume) this.play();
  }

  /** The event the cursor stands on (0 without a trace). */
  get index(): number {
    return this.cursor?.index ?? 0;
  }
  /** Which stop that is, and how many stops there are, at the current granularity. */
  get stop(): number {
    return this.cursor?.stop ?? 0;
  }
  get stopCount(): number {
    return this.cursor?.stops.length ?? 1;
  }
  get playing(): boolean {
    return this.cursor?.playing ?? false;
  }
  get granularity(): Granularity {
    return this.granularity_;
  }
  /** The stops (event indices) at the current granularity. */
  get stops(): ArrayLike<number> {
    return this.cursor?.stops ?? [0];
  }

  /** To stop k of the current granularity (clamped), pausing. */
  seekStop(k: number): void {
    this.pause();
    this.cursor?.seekStop(k);
  }

  /** One stop forward (+1) or back (−1), pausing. */
  step(d: 1 | -1): void {
    this.pause();
    if (d > 0) this.cursor?.next();
    else this.cursor?.prev();
  }

  first(): void {
    this.seekStop(0);
  }
  last(): void {
    this.seekStop(this.stopCount - 1);
  }

  setPlaying(on: boolean): void {
    if (on) this.play();
    else this.pause();
  }

  /** Plays from the cursor, or from the start when it is at the end; a trace with one stop does not play. */
  play(): void {
    const c = this.cursor;
    if (!c || c.playing || c.stops.length <= 1) return;
    // At the end, the cursor starts again from the first stop.
    this.starting = true;
    try {
      c.play();
    } finally {
      this.starting = false;
    }
  }

  pause(): void {
    this.cursor?.pause();
  }

  setSpeed(speed: number): void {
    this.speed_ = speed;
    this.cursor?.setSpeed(speed);
  }

  /** Steps by `g` from now on; the event the cursor is at becomes a stop of `g` if it is not one. */
  setGranularity(g: Granularity): void {
    const c = this.cursor;
    if (!c || !this.trace) {
      this.granularity_ = g;
      return;
    }
    const at = c.index;
    if (c.timeline.stops[g].includes(at)) {
      this.granularity_ = g;
      c.setGranularity(g);
      return;
    }
    this.load(this.trace, g, this.own, at);
  }

  /** The model the playback bar moves and shows; positions are stops. */
  model(): PlaybackModel {
    return {
      count: () => this.stopCount,
      position: () => this.stop,
      seek: (i) => this.seekStop(i),
      playing: () => this.playing,
      setPlaying: (on) => this.setPlaying(on),
      speed: () => this.speed_,
      setSpeed: (v) => this.setSpeed(v),
      granularity: () => this.granularity_,
      setGranularity: (g) => this.setGranularity(g),
      describe: () => (this.trace ? describeStop(this.trace, this.index) : t().lesson.positions.noTrace),
      hasFinerEvents: () => !!this.trace && hasFinerEvents(this.trace),
      eventName: () => this.hooks.eventName(),
    };
  }

  private drop(): void {
    for (const off of this.off) off();
    this.off = [];
    this.cursor?.dispose();
    this.cursor = null;
  }

  dispose(): void {
    this.drop();
    this.trace = null;
  }
}
