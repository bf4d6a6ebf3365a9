/**
 * What a playback cursor tells its listeners, and the typed emitter that holds them. Listeners run
 * over a copy of their set, so one may unsubscribe (or subscribe another) while it is called.
 */
import type { TraceEvent } from './trace';
import type { Granularity } from './timeline';

export interface PlayerChange<E = TraceEvent> {
  readonly index: number;
  readonly previous: number;
  /** What is recorded at the new position. */
  readonly event: E;
}

export interface PlayerEvents<E = TraceEvent> {
  /** The cursor moved. */
  change: PlayerChange<E>;
  play: { readonly index: number };
  pause: { readonly index: number };
  /** Playing reached the last stop (then pause follows). */
  end: { readonly index: number };
  granularity: { readonly granularity: Granularity };
  speed: { readonly speed: number };
}

export type PlayerListener<E, K extends keyof PlayerEvents<E>> = (payload: PlayerEvents<E>[K]) => void;

/** One set of listeners per event type of PlayerEvents<E>. */
export class PlayerEmitter<E> {
  private readonly listeners: { [K in keyof PlayerEvents<E>]: Set<PlayerListener<E, K>> } = {
    change: new Set(),
    play: new Set(),
    pause: new Set(),
    end: new Set(),
    granularity: new Set(),
    speed: new Set(),
  };

  /** Adds a listener; returns the function that removes it. */
  on<K extends keyof PlayerEvents<E>>(type: K, listener: PlayerListener<E, K>): () => void {
    const set = this.listeners[type] as Set<PlayerListener<E, K>>;
    set.add(listener);
    return () => set.delete(listener);
  }

  emit<K extends keyof PlayerEvents<E>>(type: K, payload: PlayerEvents<E>[K]): void {
    for (const l of [...(this.listeners[type] as Set<PlayerListener<E, K>>)]) l(payload);
  }

  /** Drops every listener of every type. */
  clear(): void {
    for (const set of Object.values(this.listeners)) set.clear();
  }
}
