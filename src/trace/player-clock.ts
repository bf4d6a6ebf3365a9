/**
 * The time source and timer a playback cursor plays on. Injectable so tests drive playback with a
 * fake clock; the default is the global setTimeout, which a page, a worker and Node all have.
 */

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
