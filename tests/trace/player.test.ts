import { describe, expect, it } from 'vitest';
import { FakeClock } from '../fake-clock';
import '../test-utils';
import {
  frameTimeline,
  PlaybackCursor,
  PlayerError,
  stopsTimeline,
  traceTimeline,
  TracePlayer,
  type PlayerChange,
} from '../../src/trace/player';
import type { Trace, TraceEvent } from '../../src/trace/trace';
import { serialChain } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { record } from '../../src/solvers/run';
import { ccd } from '../../src/solvers/ccd';

/** A hand-made trace: start, iteration 1 with three events, iteration 2 with two, end. */
function handTrace(): Trace {
  // Partial events: the player reads only the base fields.
  const ev = (type: TraceEvent['type'], iteration: number, error: number, endsIteration: boolean): TraceEvent =>
    ({ type, iteration, theta: [error], effectors: [[error, 0, 0]], error, endsIteration }) as TraceEvent;
  return {
    version: 1,
    solver: 'ccd',
    options: {},
    dofNames: ['a'],
    effectorNames: ['e'],
    targets: [[0, 0, 0]],
    events: [
      ev('start', 0, 10, true),
      ev('ccd-joint', 1, 9, false),
      ev('ccd-joint', 1, 8, false),
      ev('ccd-joint', 1, 7, true),
      ev('ccd-joint', 2, 6, false),
      ev('ccd-joint', 2, 5, true),
      ev('end', 2, 5, true),
    ],
    status: 'converged',
    iterations: 2,
  };
}

describe('TracePlayer', () => {
  it('steps event by event, and stops at both ends', () => {
    const p = new TracePlayer(handTrace(), { clock: new FakeClock() });
    expect(p.index).toBe(0);
    expect(p.prev()).toBe(false);
    const seen: number[] = [];
    while (p.next()) seen.push(p.index);
    expect(seen).toEqual([1, 2, 3, 4, 5, 6]);
    expect(p.atEnd).toBe(true);
    expect(p.next()).toBe(false);
    expect(p.prev()).toBe(true);
    expect(p.index).toBe(5);
    expect(p.event.error).toBe(5);
  });

  it('steps iteration by iteration over the events that end one', () => {
    const p = new TracePlayer(handTrace(), { granularity: 'iteration', clock: new FakeClock() });
    expect(Array.from(p.stops)).toEqual([0, 3, 5, 6]);
    p.next();
    expect(p.index).toBe(3);
    expect(p.event.iteration).toBe(1);
    p.next();
    expect(p.index).toBe(5);
    // From between two stops (after an exact seek), prev goes to the stop before and next to the one after.
    p.seek(4);
    expect(p.index).toBe(4);
    expect(p.stop).toBe(1);
    p.prev();
    expect(p.index).toBe(3);
    p.seek(4);
    p.next();
    expect(p.index).toBe(5);
    p.setGranularity('event');
    p.prev();
    expect(p.index).toBe(4);
  });

  it('seeks exactly and clamps, to events, stops and iterations', () => {
    const p = new TracePlayer(handTrace(), { clock: new FakeClock() });
    p.seek(2);
    expect(p.index).toBe(2);
    p.seek(99);
    expect(p.index).toBe(6);
    p.seek(-5);
    expect(p.index).toBe(0);
    p.setGranularity('iteration');
    p.seekStop(2);
    expect(p.index).toBe(5);
    p.seekIteration(1);
    expect(p.index).toBe(3);
    p.seekIteration(0);
    expect(p.index).toBe(0);
    p.last();
    expect(p.index).toBe(6);
    p.first();
    expect(p.index).toBe(0);
    expect(() => p.seek(Number.NaN)).toThrow(PlayerError);
  });

  it('tells listeners about each move, once, with the event', () => {
    const p = new TracePlayer(handTrace(), { clock: new FakeClock() });
    const changes: PlayerChange[] = [];
    const off = p.on('change', (c) => changes.push(c));
    p.next();
    p.seek(1); // no move, no event
    p.seek(4);
    expect(changes.map((c) => [c.previous, c.index, c.event.error])).toEqual([
      [0, 1, 9],
      [1, 4, 6],
    ]);
    off();
    p.next();
    expect(changes.length).toBe(2);
  });

  it('plays one stop per 1/(rate·speed) s on the injected clock, then pauses at the end', () => {
    const clock = new FakeClock();
    const p = new TracePlayer(handTrace(), { clock, rate: 4 });
    const log: string[] = [];
    p.on('change', (c) => log.push(`change ${c.index} @${clock.time}`));
    p.on('end', () => log.push(`end @${clock.time}`));
    p.on('pause', () => log.push(`pause @${clock.time}`));
    p.play();
    expect(p.playing).toBe(true);
    clock.advance(249);
    expect(p.index).toBe(0);
    clock.advance(1);
    expect(p.index).toBe(1);
    clock.advance(500);
    expect(p.index).toBe(3);
    p.setSpeed(2); // 125 ms per stop from now on
    clock.advance(125);
    expect(p.index).toBe(4);
    clock.advance(1000);
    expect(p.index).toBe(6);
    expect(p.playing).toBe(false);
    expect(clock.pending).toBe(0);
    expect(log).toEqual([
      'change 1 @250',
      'change 2 @500',
      'change 3 @750',
      'change 4 @875',
      'change 5 @1000',
      'change 6 @1125',
      'end @1125',
      'pause @1125',
    ]);
  });

  it('plays iterations, pauses and resumes, and restarts from the start at the end', () => {
    const clock = new FakeClock();
    const p = new TracePlayer(handTrace(), { clock, rate: 1, granularity: 'iteration' });
    p.play();
    clock.advance(1000);
    expect(p.index).toBe(3);
    p.pause();
    clock.advance(5000);
    expect(p.index).toBe(3);
    expect(clock.pending).toBe(0);
    p.toggle();
    clock.advance(1000);
    expect(p.index).toBe(5);
    clock.advance(1000);
    expect(p.index).toBe(6);
    expect(p.playing).toBe(false);
    p.play(); // at the end: from the start again
    expect(p.index).toBe(0);
    clock.advance(1000);
    expect(p.index).toBe(3);
    p.dispose();
    expect(p.playing).toBe(false);
  });

  it('catches up after a late timer instead of slowing down', () => {
    const clock = new FakeClock();
    const p = new TracePlayer(handTrace(), { clock, rate: 10 });
    p.play();
    // The timer fires only once, 350 ms late: three and a half stops are due.
    clock.time = 350;
    clock.advance(0);
    expect(p.index).toBe(3);
  });

  it('keeps playing from where the user moved the cursor', () => {
    const clock = new FakeClock();
    const p = new TracePlayer(handTrace(), { clock, rate: 1 });
    p.play();
    clock.advance(2000);
    expect(p.index).toBe(2);
    p.seek(0);
    clock.advance(999);
    expect(p.index).toBe(0);
    clock.advance(1);
    expect(p.index).toBe(1);
  });

  it('plays a recorded CCD trace exactly: every stop is the recorded event itself', () => {
    const sk = serialChain({ lengths: [1, 1, 1], joint: 'ball' });
    const trace = record(
      ccd,
      createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [1, 1.5, 0.5] }] }),
      new Float64Array(9),
    );
    const p = new TracePlayer(trace, { granularity: 'iteration', clock: new FakeClock() });
    const iterations: number[] = [];
    do iterations.push(p.event.iteration);
    while (p.next());
    expect(iterations).toEqual([...Array(trace.iterations + 1).keys(), trace.iterations]);
    p.seek(5);
    expect(p.event).toBe(trace.events[5]);
  });

  it('refuses an empty trace and bad settings', () => {
    expect(() => new TracePlayer({ ...handTrace(), events: [] })).toThrow(/at least one event/);
    expect(() => new TracePlayer(handTrace(), { speed: 0 })).toThrow(/speed/);
    expect(() => new TracePlayer(handTrace(), { rate: -1 })).toThrow(/rate/);
    // @ts-expect-error: not a granularity
    expect(() => new TracePlayer(handTrace(), { granularity: 'joint' })).toThrow(/granularity/);
  });
});

describe('traceTimeline', () => {
  it('stops at every event, or at the events that end an iteration, with both ends always', () => {
    const t = traceTimeline(handTrace());
    expect(t.length).toBe(7);
    expect(Array.from(t.stops.event)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(Array.from(t.stops.iteration)).toEqual([0, 3, 5, 6]);
    expect(t.iterationOf!(4)).toBe(2);
    expect(t.iterations).toBe(2);
    expect(t.at(3)).toMatchObject({ type: 'ccd-joint', iteration: 1, endsIteration: true });
  });
});

describe('stopsTimeline', () => {
  it('keeps the stops a view chose, sorted, without repeats or strays, and adds both ends', () => {
    const t = stopsTimeline(['a', 'b', 'c', 'd', 'e'], [3, 1, 3, 9, -1, 1.5]);
    expect(Array.from(t.stops.event)).toEqual([0, 1, 3, 4]);
    expect(Array.from(t.stops.iteration)).toEqual([0, 1, 3, 4]);
    expect(t.at(3)).toBe('d');
    expect(t.iterationOf).toBeUndefined();
  });

  it('takes one list of stops per granularity', () => {
    const t = stopsTimeline(['a', 'b', 'c', 'd', 'e'], { event: [0, 1, 2, 3, 4], iteration: [2] });
    expect(Array.from(t.stops.event)).toEqual([0, 1, 2, 3, 4]);
    expect(Array.from(t.stops.iteration)).toEqual([0, 2, 4]);
  });
});

describe('PlaybackCursor', () => {
  it('moves over a clip frame by frame, and says where it is without iterations', () => {
    const c = new PlaybackCursor(frameTimeline(66), { clock: new FakeClock() });
    expect(c.positionText()).toBe('0 of 65');
    expect(c.iteration).toBeNull();
    expect(c.iterations).toBeNull();
    c.next();
    c.next();
    expect(c.event).toBe(2);
    c.setGranularity('iteration');
    c.next();
    expect(c.index).toBe(3);
    c.last();
    expect(c.positionText()).toBe('65 of 65');
    expect(c.next()).toBe(false);
    c.seekIteration(10);
    expect(c.index).toBe(10);
  });

  it('says "iteration k of N" over a trace, and "start" at the start', () => {
    const p = new TracePlayer(handTrace(), { clock: new FakeClock() });
    expect(p.iteration).toBe(0);
    expect(p.iterations).toBe(2);
    expect(p.positionText()).toBe('start (2 iterations)');
    p.seek(4);
    expect(p.positionText()).toBe('iteration 2 of 2');
  });

  it('with loop, plays on from the first stop after the last instead of pausing', () => {
    const clock = new FakeClock();
    const c = new PlaybackCursor(frameTimeline(3), { clock, rate: 10, loop: true });
    const seen: number[] = [];
    c.on('change', (e: PlayerChange<number>) => seen.push(e.event));
    let ends = 0;
    c.on('end', () => ends++);
    c.play();
    clock.advance(500);
    expect(seen).toEqual([1, 2, 0, 1, 2]);
    expect(ends).toBe(2);
    expect(c.playing).toBe(true);
    c.setLoop(false);
    clock.advance(1000);
    expect(c.playing).toBe(false);
    expect(c.index).toBe(2);
    expect(clock.pending).toBe(0);
  });

  it('refuses an empty timeline', () => {
    expect(() => new PlaybackCursor(frameTimeline(0))).toThrow(/at least one position/);
  });
});
