/**
 * What a playback cursor moves over: positions 0 … length − 1, the stops of each
 * granularity, and (where there are iterations) the iteration of each position.
 * One builder per kind of recording, so every view's cursor is the same cursor.
 */
import type { Trace } from './trace';

export type Granularity = 'event' | 'iteration';

export interface Timeline<E = number> {
  /** Number of positions (events, frames, race steps); at least 1. */
  readonly length: number;
  /** What is recorded at position i (a trace event; a frame's own index). */
  at(index: number): E;
  /** The positions each granularity stops at: ascending, from 0 to length − 1. */
  readonly stops: Readonly<Record<Granularity, Int32Array>>;
  /** The iteration position i belongs to (0: the start), where the recording has iterations. */
  iterationOf?(index: number): number;
  /** The number of iterations (the last position's iteration), where the recording has them. */
  readonly iterations?: number;
}

const every = (length: number) => Int32Array.from({ length }, (_, i) => i);

/** Stops that always hold both ends, ascending and without repeats. */
function withEnds(stops: ArrayLike<number>, length: number): Int32Array {
  const set = new Set<number>([0, length - 1]);
  for (let i = 0; i < stops.length; i++) {
    const k = stops[i];
    if (Number.isInteger(k) && k >= 0 && k < length) set.add(k);
  }
  return Int32Array.from([...set].sort((a, b) => a - b));
}

/** A solver trace: every event, or the events that end an iteration. */
export function traceTimeline(trace: Pick<Trace, 'events' | 'iterations'>): Timeline<Trace['events'][number]> {
  const { events } = trace;
  const ends: number[] = [];
  events.forEach((e, i) => {
    if (e.endsIteration) ends.push(i);
  });
  return {
    length: events.length,
    at: (i) => events[i],
    stops: { event: every(events.length), iteration: withEnds(ends, events.length) },
    iterationOf: (i) => events[i].iteration,
    iterations: trace.iterations,
  };
}

/** A clip of `frameCount` frames (or a race's x axis of that many steps): every frame at both granularities. */
export function frameTimeline(frameCount: number): Timeline<number> {
  const all = every(frameCount);
  return { length: frameCount, at: (i) => i, stops: { event: all, iteration: all } };
}

/**
 * Positions over `events` with stops a view has already chosen (a lesson step's,
 * which must include the step's own cursor): one list for both granularities, or one
 * per granularity. Ends are always stops.
 */
export function stopsTimeline<E>(
  events: readonly E[],
  stops: ArrayLike<number> | Readonly<Record<Granularity, ArrayLike<number>>>,
): Timeline<E> {
  const n = events.length;
  if ('length' in stops) {
    const both = withEnds(stops, n);
    return { length: n, at: (i) => events[i], stops: { event: both, iteration: both } };
  }
  const event = withEnds(stops.event, n),
    iteration = withEnds(stops.iteration, n);
  return { length: n, at: (i) => events[i], stops: { event, iteration } };
}
