/**
 * The playground's playback: one TracePlayer (src/trace/player.ts) over each recorded
 * trace, and the playback bar's model read off it. Positions, stepping and playing
 * are the player's; this adds what the page asks of it:
 *  - granularity: the one the link asks for, honoured only when the method has events
 *    finer than iterations (else every event ends an iteration and the two agree);
 *  - a cursor read from a link (an event index) goes to the stop at or after it, and
 *    so does the cursor when the granularity changes;
 *  - speed and granularity carry over from one trace to the next.
 */
import { eventLabel, eventName } from '../../explain/describe';
import { TracePlayer, type Granularity } from '../../trace/player';
import type { Trace, TraceEvent } from '../../trace/trace';
import type { PlaybackModel } from '../../ui/playback-bar';
import { t } from '../../i18n';

/** Cursor stops per second at 1× speed. */
const BASE_RATE = 3;

export interface PlaybackEvents {
  /** The cursor moved (a step, a seek, playing): draw the event at the cursor. */
  onMove(): void;
  /** Playing started or stopped. */
  onPlaying(): void;
  /** The bar asked for another granularity (for the link). */
  onGranularity(g: Granularity): void;
}

export class PlaygroundPlayback {
  readonly model: PlaybackModel;
  private player: TracePlayer | null = null;
  private unsubscribe: (() => void)[] = [];
  private speed = 1;
  private asked: Granularity = 'iteration';

  constructor(private readonly events: PlaybackEvents) {
    this.model = {
      count: () => this.player?.stops.length ?? 1,
      position: () => this.player?.stop ?? 0,
      seek: (k) => {
        this.player?.seekStop(k);
      },
      playing: () => this.player?.playing ?? false,
      setPlaying: (on) => {
        if (on) this.player?.play();
        else this.player?.pause();
      },
      speed: () => this.speed,
      setSpeed: (s) => {
        this.speed = s;
        this.player?.setSpeed(s);
      },
      granularity: () => this.asked,
      setGranularity: (g) => this.setGranularity(g),
      describe: () => this.describe(),
      hasFinerEvents: () => this.hasFinerEvents(),
      eventName: () => (this.player ? eventName(this.player.trace.solver) : t().playground.event),
    };
  }

  /**
   * A new trace to play (null: none recorded), at event `cursor` or the stop after it
   * (−1: the end). Moves nobody is told of: the caller draws the new trace itself.
   */
  load(trace: Trace | null, granularity: Granularity, cursor: number): void {
    this.release();
    this.asked = granularity;
    if (!trace || trace.events.length === 0) return;
    const player = new TracePlayer(trace, { granularity: this.effective(trace), rate: BASE_RATE, speed: this.speed });
    this.player = player;
    if (cursor >= 0) this.seekStopAtOrAfter(cursor);
    else player.last();
    this.unsubscribe = [
      player.on('change', () => this.events.onMove()),
      player.on('play', () => this.events.onPlaying()),
      player.on('pause', () => this.events.onPlaying()),
    ];
  }

  get trace(): Trace | null {
    return this.player?.trace ?? null;
  }
  /** The event index at the cursor, or null without a trace. */
  get index(): number | null {
    return this.player?.index ?? null;
  }
  get event(): TraceEvent | null {
    return this.player?.event ?? null;
  }
  /** The event before the cursor's (what a step started from), or null at the first. */
  get previous(): TraceEvent | null {
    const p = this.player;
    return p && p.index > 0 ? p.trace.events[p.index - 1] : null;
  }
  get atEnd(): boolean {
    return this.player?.atEnd ?? true;
  }
  /** The stop the cursor is at, and how many there are (what the bar shows). */
  get stop(): number {
    return this.model.position();
  }
  get stopCount(): number {
    return this.player?.stops.length ?? 0;
  }
  get stops(): ArrayLike<number> {
    return this.player?.stops ?? [];
  }

  seekStop(k: number): void {
    this.player?.seekStop(k);
  }
  pause(): void {
    this.player?.pause();
  }

  dispose(): void {
    this.release();
  }

  private release(): void {
    for (const u of this.unsubscribe) u();
    this.unsubscribe = [];
    this.player?.dispose();
    this.player = null;
  }

  private hasFinerEvents(): boolean {
    const t = this.player?.trace;
    return !!t && t.events.some((e) => !e.endsIteration);
  }

  private effective(trace: Trace): Granularity {
    return trace.events.some((e) => !e.endsIteration) ? this.asked : 'iteration';
  }

  private setGranularity(g: Granularity): void {
    this.asked = g;
    const p = this.player;
    if (p) {
      p.setGranularity(this.effective(p.trace));
      this.seekStopAtOrAfter(p.index);
    }
    this.events.onGranularity(g);
  }

  private seekStopAtOrAfter(index: number): void {
    const p = this.player;
    if (!p) return;
    const k = p.stops.findIndex((i) => i >= index);
    p.seekStop(k < 0 ? p.stops.length - 1 : k);
  }

  private describe(): string {
    const p = this.player;
    if (!p) return t().playground.noTraceShort;
    const iteration = t().playground.iterationOf(String(p.event.iteration), String(p.trace.iterations));
    return `${eventLabel(p.event)} · ${iteration}`;
  }
}
