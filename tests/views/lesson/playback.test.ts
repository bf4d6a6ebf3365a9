import { describe, expect, it } from 'vitest';
import { FakeClock } from '../../fake-clock';
import type { LessonTrace } from '../../../src/lessons';
import { LessonPlayback } from '../../../src/views/lesson/playback';

/** CCD-like: start, iteration 1 of three joints, iteration 2 of two, end (events 0 … 6). */
const trace: LessonTrace = {
  kind: 'solve',
  summary: { solver: 'ccd', status: 'converged', iterations: 2 },
  events: [
    { type: 'start', iteration: 0, endsIteration: true },
    { type: 'ccd-joint', iteration: 1, endsIteration: false },
    { type: 'ccd-joint', iteration: 1, endsIteration: false },
    { type: 'ccd-joint', iteration: 1, endsIteration: true },
    { type: 'ccd-joint', iteration: 2, endsIteration: false },
    { type: 'ccd-joint', iteration: 2, endsIteration: true },
    { type: 'end', iteration: 2, endsIteration: true },
  ],
};

function setup() {
  const clock = new FakeClock();
  const log: string[] = [];
  const p = new LessonPlayback(
    {
      onMove: (i, playing) => log.push(`move ${i}${playing ? ' playing' : ''}`),
      onPlaying: (on) => log.push(on ? 'play' : 'pause'),
      eventName: () => 'joint',
    },
    clock,
  );
  return { p, clock, log };
}

describe('LessonPlayback', () => {
  it('stands on the event it is loaded at, which is a stop at both granularities, and reports nothing', () => {
    const { p, log } = setup();
    p.load(trace, 'iteration', 6, 4);
    expect(p.index).toBe(4);
    expect(Array.from(p.stops)).toEqual([0, 3, 4, 5, 6]);
    p.setGranularity('event');
    expect(Array.from(p.stops)).toEqual([0, 1, 2, 3, 4, 5, 6]);
    expect(p.index).toBe(4);
    expect(log).toEqual([]);
  });

  it('steps from stop to stop and reports each move as not playing', () => {
    const { p, log } = setup();
    p.load(trace, 'iteration', 6, 0);
    p.step(1);
    p.step(1);
    p.step(-1);
    expect(p.index).toBe(3);
    expect(log).toEqual(['move 3', 'move 5', 'move 3']);
  });

  it('makes the event it is at a stop when the granularity changes to one without it', () => {
    const { p } = setup();
    p.load(trace, 'event', 6, 0);
    p.seekStop(2);
    p.setGranularity('iteration');
    expect(p.granularity).toBe('iteration');
    expect(p.index).toBe(2);
    expect(Array.from(p.stops)).toEqual([0, 2, 3, 5, 6]);
    expect(p.stop).toBe(1);
  });

  it('plays three stops a second, reports the moves as playing, and pauses at the last stop', () => {
    const { p, clock, log } = setup();
    p.load(trace, 'iteration', 6, 0);
    p.play();
    clock.advance(1000 / 3 + 1);
    expect(p.index).toBe(3);
    clock.advance(2000);
    expect(p.index).toBe(6);
    expect(p.playing).toBe(false);
    expect(log).toEqual(['play', 'move 3 playing', 'move 5 playing', 'move 6 playing', 'pause']);
  });

  it('plays again from the start when it is at the end, the move back counted as playing', () => {
    const { p, log } = setup();
    p.load(trace, 'iteration', 6, 6);
    p.play();
    expect(log).toEqual(['move 0 playing', 'play']);
    p.pause();
  });

  it('does not play a trace with one stop, nor without a trace', () => {
    const { p, log } = setup();
    const one: LessonTrace = {
      kind: 'solve',
      summary: { solver: 'ccd', status: 'converged', iterations: 0 },
      events: [{ type: 'start', iteration: 0, endsIteration: true }],
    };
    p.load(one, 'iteration', 0, 0);
    p.play();
    p.load(null, 'iteration', 0, 0);
    p.play();
    expect(p.playing).toBe(false);
    expect(log).toEqual([]);
  });

  it('gives the playback bar stops as positions and names the stop the cursor is at', () => {
    const { p, log } = setup();
    p.load(trace, 'iteration', 6, 3);
    const m = p.model();
    expect([m.count(), m.position()]).toEqual([4, 1]);
    m.seek(2);
    expect(p.index).toBe(5);
    expect(m.hasFinerEvents()).toBe(true);
    expect(m.eventName()).toBe('joint');
    expect(log).toEqual(['move 5']);
  });
});
