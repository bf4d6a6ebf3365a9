import { describe, expect, it } from 'vitest';
import { chainPreset } from '../../../src/explain/chains';
import { PlaygroundPlayback } from '../../../src/views/playground/playback';
import { PlaygroundSession } from '../../../src/views/playground/session';
import type { Granularity } from '../../../src/trace/player';

/** LM from a stretched start to a far target: it rejects trials, so there are events finer than iterations. */
function lmTrace() {
  return new PlaygroundSession(chainPreset('arm2'), 'lm', {}, true, [-1.2, -0.6, 0]).recordFrom([0.5, 0.5]);
}

function playback() {
  const moves: (number | null)[] = [];
  const asked: Granularity[] = [];
  const p = new PlaygroundPlayback({
    onMove: () => moves.push(p.index),
    onPlaying: () => {},
    onGranularity: (g) => asked.push(g),
  });
  return { p, moves, asked };
}

describe('PlaygroundPlayback', () => {
  it('opens a trace at its end, or at the stop at or after a link’s event index, without a move', () => {
    const t = lmTrace();
    const { p, moves } = playback();
    p.load(t, 'iteration', -1);
    expect(p.index).toBe(t.events.length - 1);
    expect(p.atEnd).toBe(true);
    const inner = t.events.findIndex((e) => !e.endsIteration);
    expect(inner).toBeGreaterThan(0);
    p.load(t, 'iteration', inner);
    const after = t.events.findIndex((e, i) => i >= inner && e.endsIteration);
    expect(p.index).toBe(after);
    p.load(t, 'event', inner);
    expect(p.index).toBe(inner);
    expect(moves).toEqual([]);
  });

  it('gives the bar one position per iteration stop, or per event when asked, and seeks stops', () => {
    const t = lmTrace();
    const { p, moves } = playback();
    p.load(t, 'iteration', -1);
    const ends = t.events.filter((e) => e.endsIteration).length;
    expect(p.model.count()).toBe(ends);
    expect(p.model.position()).toBe(ends - 1);
    p.model.seek(1);
    expect(p.model.position()).toBe(1);
    expect(t.events[p.index!].endsIteration).toBe(true);
    expect(moves).toEqual([p.index]);
    p.load(t, 'event', -1);
    expect(p.model.count()).toBe(t.events.length);
  });

  it('keeps the cursor on a stop when the granularity changes, and tells the link', () => {
    const t = lmTrace();
    const { p, asked } = playback();
    p.load(t, 'event', 0);
    const inner = t.events.findIndex((e) => !e.endsIteration);
    p.seekStop(inner);
    p.model.setGranularity('iteration');
    expect(asked).toEqual(['iteration']);
    expect(p.index).toBe(t.events.findIndex((e, i) => i >= inner && e.endsIteration));
    expect(p.model.granularity()).toBe('iteration');
  });

  it('steps by iteration whatever is asked when the method has no finer events', () => {
    const t = new PlaygroundSession(chainPreset('arm2'), 'gn', {}, true, [0.4, 1.3, 0]).recordFrom([20, 40]);
    const { p } = playback();
    p.load(t, 'event', -1);
    expect(p.model.hasFinerEvents()).toBe(false);
    expect(p.model.count()).toBe(t.events.filter((e) => e.endsIteration).length);
  });

  it('has one position and nothing to show without a trace', () => {
    const { p } = playback();
    p.load(null, 'iteration', 3);
    expect(p.model.count()).toBe(1);
    expect(p.model.position()).toBe(0);
    expect(p.model.describe()).toBe('no trace');
    expect([p.index, p.event, p.trace, p.stopCount]).toEqual([null, null, null, 0]);
  });
});
