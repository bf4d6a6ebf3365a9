import type { PlayerClock } from '../src/trace/player';

/** A clock whose time moves only when the test says so; due timers run in time order. */
export class FakeClock implements PlayerClock {
  time = 0;
  private timers: { at: number; id: number; cb: () => void }[] = [];
  private nextId = 1;
  now() {
    return this.time;
  }
  setTimeout(cb: () => void, ms: number) {
    const id = this.nextId++;
    this.timers.push({ at: this.time + ms, id, cb });
    return id;
  }
  clearTimeout(h: unknown) {
    this.timers = this.timers.filter((t) => t.id !== h);
  }
  get pending() {
    return this.timers.length;
  }
  advance(ms: number) {
    const end = this.time + ms;
    for (;;) {
      this.timers.sort((a, b) => a.at - b.at || a.id - b.id);
      const t = this.timers[0];
      if (!t || t.at > end) break;
      this.timers.shift();
      this.time = t.at;
      t.cb();
    }
    this.time = end;
  }
}
