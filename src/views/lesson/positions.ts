/**
 * Where the playback cursor can stand in a step's trace, and what each position is
 * called. "iteration" stops at the start and at the last event of every iteration
 * (every joint for FK); "event" at every event (each CCD joint, LM trial, line-search
 * evaluation, two-joint phase). The step's own cursor is always a stop, so a step
 * that stands on a single CCD joint can be reached in either granularity.
 */
import type { LessonTrace } from '../../lessons';
import type { LessonRecord } from '../../lessons/trace';
import { stopsTimeline, type Granularity, type Timeline } from '../../trace/timeline';
import { eventLabel } from '../../explain/describe';
import { t } from '../../i18n';
import { jointName } from '../../explain/words';

/** The stops of granularity `g`, ascending; every event in `must` is one of them. */
export function stopsOf(trace: LessonTrace, g: Granularity, must: readonly number[]): number[] {
  const ev = trace.events;
  const out: number[] = [];
  for (let i = 0; i < ev.length; i++) {
    const end = i === 0 || ev[i].endsIteration === true || i === ev.length - 1;
    if (g === 'event' || trace.kind !== 'solve' || end || must.includes(i)) out.push(i);
  }
  return out;
}

/** The positions of a step's trace with the stops of both granularities (stopsOf), for a PlaybackCursor. */
export function stepTimeline(trace: LessonTrace, must: readonly number[]): Timeline<LessonRecord> {
  const events: readonly LessonRecord[] = trace.events;
  return stopsTimeline(events, { event: stopsOf(trace, 'event', must), iteration: stopsOf(trace, 'iteration', must) });
}

export function hasFinerEvents(trace: LessonTrace): boolean {
  return trace.kind === 'solve' && trace.events.some((e, i) => i > 0 && e.endsIteration !== true && e.type !== 'end');
}

/** "iteration 2 · trial rejected", "2/4: joint 1, elbow". */
export function describeStop(trace: LessonTrace, index: number): string {
  const w = t().lesson.positions;
  const n = trace.events.length - 1;
  if (!trace.events[index]) return w.noTrace;
  // Frames count from 0, as in the file and `kinelab solve --frame`: "frame 0 of 0–65", never "of 65" for 66 frames.
  if (trace.kind === 'clip') {
    const frames = trace.summary.frameCount;
    return w.frame(String(trace.events[index].frame), String(frames - 1), String(frames));
  }
  if (trace.kind === 'race') {
    const align = String(trace.summary.align);
    return w.race(String(trace.events[index].x), String(n), w.measures[align] ?? align);
  }
  if (trace.kind === 'batch') return index === 0 ? w.start : w.target(String(index), String(n));
  if (trace.kind === 'null-space') return index === 0 ? w.start : w.step(String(index), String(n));
  // The joint's own index (from 0, as in the narration and the formula panel), after the position in the pass.
  if (trace.kind !== 'solve') {
    const e = trace.events[index];
    return e.type === 'start'
      ? w.fkStart(String(n))
      : w.fkJoint(String(index), String(n), String(e.joint), jointName(e.name));
  }
  const ev = trace.solve?.events[index];
  if (!ev) return w.noTrace;
  // The cursor's own iteration, not how many the solve takes: "of 194" would tell how it ends.
  const it = w.iteration(String(ev.iteration));
  // "gd iteration · iteration 3" says it twice.
  return ev.type.endsWith('-iteration') ? it : `${eventLabel(ev)} · ${it}`;
}
