/**
 * Where the playback cursor can stand in a step's trace, and what each position is
 * called. "iteration" stops at the start and at the last event of every iteration
 * (every joint for FK); "event" at every event (each CCD joint, LM trial, line-search
 * evaluation, two-joint phase). The step's own cursor is always a stop, so a step
 * that stands on a single CCD joint can be reached in either granularity.
 */
import type { LessonTrace } from '../../lessons';
import type { Granularity } from '../../trace/player';
import { eventLabel } from '../../explain/describe';

export function stopsOf(trace: LessonTrace, g: Granularity, must: number): number[] {
  const ev = trace.events;
  const out: number[] = [];
  for (let i = 0; i < ev.length; i++) {
    if (g === 'event' || trace.kind !== 'solve' || i === 0 || i === must || ev[i].endsIteration === true || i === ev.length - 1) out.push(i);
  }
  return out;
}

export function hasFinerEvents(trace: LessonTrace): boolean {
  return trace.kind === 'solve' && trace.events.some((e, i) => i > 0 && e.endsIteration !== true && e.type !== 'end');
}

/** The stop at or after event `index` (the last if none). */
export function stopAt(stops: readonly number[], index: number): number {
  const p = stops.findIndex((i) => i >= index);
  return p < 0 ? stops.length - 1 : p;
}

/** "iteration 2 of 12 · trial rejected", "2/4: joint 1, elbow". */
export function describeStop(trace: LessonTrace, index: number): string {
  const e = trace.events[index];
  if (!e) return 'no trace';
  const n = trace.events.length - 1;
  // Frames count from 0, as in the file and `kinelab solve --frame`: "frame 0 of 0–65", never "of 65" for 66 frames.
  if (trace.kind === 'clip') {
    const frames = typeof trace.summary.frameCount === 'number' ? trace.summary.frameCount : n + 1;
    return `frame ${String(e.frame)} of 0–${frames - 1} (${frames} frames)`;
  }
  if (trace.kind === 'race') return `${String(e.x)} of ${n} ${String(trace.summary.align)}s`;
  if (trace.kind === 'batch') return index === 0 ? 'start' : `target ${index} of ${n}`;
  // The joint's own index (from 0, as in the narration and the formula panel), after the position in the pass.
  if (trace.kind !== 'solve') return e.type === 'start' ? `start · ${n} joints to go` : `${index}/${n}: joint ${String(e.joint)}, ${String(e.name)}`;
  const iterations = Number(trace.summary.iterations);
  const ev = trace.solve?.events[index];
  if (!ev) return 'no trace';
  const it = `iteration ${ev.iteration} of ${iterations}`;
  // "gd iteration · iteration 3" says it twice.
  return ev.type.endsWith('-iteration') ? it : `${eventLabel(ev)} · ${it}`;
}
