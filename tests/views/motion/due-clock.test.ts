/**
 * The motion page's frame position between two frames: a PlaybackCursor over a
 * clip's frames on a DueClock, read as k + φ while it plays.
 */
import { describe, expect, it } from 'vitest';
import { FakeClock } from '../../fake-clock';
import { frameTimeline, PlaybackCursor } from '../../../src/trace/player';
import { DueClock } from '../../../src/views/motion/due-clock';

/** A 30 fps clip of `frames` frames at `speed`, playing on a DueClock over a fake clock. */
function playing(frames: number, speed = 1, loop = false) {
  const fake = new FakeClock();
  const clock = new DueClock(fake);
  const cursor = new PlaybackCursor(frameTimeline(frames), { rate: 30, speed, loop, clock });
  cursor.play();
  const interval = 1000 / (30 * speed);
  const position = () => cursor.index + (cursor.playing ? clock.phase(interval) : 0);
  return { fake, clock, cursor, position };
}

describe('DueClock.phase', () => {
  it('goes from 0 to 1 between two frames, so the frame position grows with the time played', () => {
    const { fake, position } = playing(10);
    expect(position()).toBeCloseTo(0, 9);
    fake.advance(1000 / 60);
    expect(position()).toBeCloseTo(0.5, 9);
    fake.advance(1000 / 30);
    expect(position()).toBeCloseTo(1.5, 9);
    fake.advance((4 * 1000) / 30);
    expect(position()).toBeCloseTo(5.5, 9);
  });

  it('follows the speed: at 2× a frame takes half the time', () => {
    const { fake, position } = playing(10, 2);
    fake.advance(1000 / 60 + 1000 / 120);
    expect(position()).toBeCloseTo(1.5, 9);
  });

  it('rests on the last whole frame when a clip that does not loop ends', () => {
    const { fake, cursor, position } = playing(4);
    fake.advance(10_000);
    expect(cursor.playing).toBe(false);
    expect(position()).toBe(3);
  });

  it('when looping, runs from the last frame towards the first, then on from frame 0', () => {
    const { fake, cursor, position } = playing(4, 1, true);
    fake.advance((3 * 1000) / 30 + 1000 / 120);
    expect(cursor.index).toBe(3);
    expect(position()).toBeCloseTo(3.25, 9);
    fake.advance(1000 / 30);
    expect(cursor.index).toBe(0);
    expect(position()).toBeCloseTo(0.25, 9);
  });

  it('runs past 1 while a timer is late, and holds at 0 for a timer set further off than one interval', () => {
    const fake = new FakeClock();
    const clock = new DueClock(fake);
    clock.setTimeout(() => {}, 10);
    fake.time = 25;
    expect(clock.phase(10)).toBeCloseTo(2.5, 9);
    clock.setTimeout(() => {}, 30);
    expect(clock.phase(10)).toBe(0);
    fake.time = 50;
    expect(clock.phase(10)).toBeCloseTo(0.5, 9);
  });
});
