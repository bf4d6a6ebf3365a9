import { describe, expect, it } from 'vitest';
import '../test-utils';
import type { Trace, TraceEvent } from '../../src/trace/trace';
import {
  countEvaluations,
  eventAt,
  raceCursor,
  raceEntry,
  raceExtent,
  raceSeries,
  type Race,
} from '../../src/analysis';

function ev(
  type: TraceEvent['type'],
  iteration: number,
  error: number,
  extra: Record<string, unknown> = {},
): TraceEvent {
  // A partial event: only the fields these tests read.
  return {
    type,
    iteration,
    theta: [iteration, 0],
    effectors: [[0, 0, 0]],
    error,
    endsIteration: false,
    ...extra,
  } as TraceEvent;
}

function trace(solver: Trace['solver'], events: TraceEvent[]): Trace {
  return {
    version: 1,
    solver,
    options: {},
    dofNames: ['a', 'b'],
    effectorNames: ['end'],
    targets: [[0, 0, 0]],
    events,
    status: 'converged',
    iterations: events[events.length - 1].iteration,
  };
}

// LM: trial 1 accepted, trial 2 rejected (reuses J), trial 3 accepted, trial 4 accepted.
const lm = trace('lm', [
  ev('start', 0, 1),
  ev('lm-trial', 1, 0.5, { accepted: true }),
  ev('lm-trial', 2, 0.5, { accepted: false }),
  ev('lm-trial', 2, 0.1, { accepted: true }),
  ev('lm-trial', 3, 0.001, { accepted: true }),
  ev('end', 3, 0.001),
]);
// GD with a line search in iteration 1 (three α tried) and a plain step in iteration 2.
const gd = trace('gd', [
  ev('start', 0, 1),
  ev('line-search', 1, 2),
  ev('line-search', 1, 1.5),
  ev('line-search', 1, 0.8),
  ev('gd-iteration', 1, 0.8),
  ev('gd-iteration', 2, 0.6),
  ev('end', 2, 0.6),
]);
// CCD on 2 joints, two sweeps.
const ccd = trace('ccd', [
  ev('start', 0, 1),
  ev('ccd-joint', 1, 0.7),
  ev('ccd-joint', 1, 0.4),
  ev('ccd-joint', 2, 0.3),
  ev('ccd-joint', 2, 0.2),
  ev('end', 2, 0.2),
]);

describe('countEvaluations', () => {
  it('counts one J per new LM linearisation point and none after a rejected trial', () => {
    const c = countEvaluations(lm);
    expect(Array.from(c.functionEvaluations)).toEqual([1, 2, 3, 4, 5, 5]);
    expect(Array.from(c.jacobianEvaluations)).toEqual([0, 1, 2, 2, 3, 3]);
    expect(c.fromEvents).toBe(false);
  });
  it("counts line-search evaluations as GD's function evaluations, one J per iteration", () => {
    const c = countEvaluations(gd);
    expect(Array.from(c.functionEvaluations)).toEqual([1, 2, 3, 4, 4, 5, 5]);
    expect(Array.from(c.jacobianEvaluations)).toEqual([0, 0, 0, 0, 1, 2, 2]);
  });
  it('counts one f per CCD joint step and no Jacobian', () => {
    const c = countEvaluations(ccd);
    expect(Array.from(c.functionEvaluations)).toEqual([1, 2, 3, 4, 5, 5]);
    expect(Array.from(c.jacobianEvaluations)).toEqual([0, 0, 0, 0, 0, 0]);
    expect(Array.from(c.iteration)).toEqual([0, 1, 1, 2, 2, 2]);
  });
  it("uses the events' own cumulative counts when every event has them", () => {
    const own = trace('gn', [
      ev('start', 0, 1, { functionEvaluations: 1, jacobianEvaluations: 0 }),
      ev('gn-iteration', 1, 0.1, { functionEvaluations: 3, jacobianEvaluations: 1 }),
      ev('end', 1, 0.1, { functionEvaluations: 3, jacobianEvaluations: 1 }),
    ]);
    const c = countEvaluations(own);
    expect(c.fromEvents).toBe(true);
    expect(Array.from(c.functionEvaluations)).toEqual([1, 3, 3]);
  });
});

describe('raceCursor', () => {
  const race: Race = { entries: [raceEntry(lm), raceEntry(gd), raceEntry(ccd)] };
  it('moves every entry to its last event at or before the shared position', () => {
    // By iteration: x = 1 is the end of iteration 1 for each method.
    expect(Array.from(raceCursor(race, 'iteration', 1))).toEqual([1, 4, 2]);
    // By function evaluations: x = 3 is LM's rejected trial, GD's second α, CCD's second joint.
    expect(Array.from(raceCursor(race, 'function', 3))).toEqual([2, 2, 2]);
    // By Jacobian evaluations: CCD never forms J, so it stays at its last event with 0 (its end).
    expect(Array.from(raceCursor(race, 'jacobian', 0))).toEqual([0, 3, 5]);
    expect(Array.from(raceCursor(race, 'jacobian', 2))).toEqual([3, 6, 5]);
  });
  it('is monotone: a larger x never moves an entry back', () => {
    for (const m of ['iteration', 'jacobian', 'function'] as const) {
      let prev = raceCursor(race, m, 0);
      for (let x = 1; x <= raceExtent(race, m) + 2; x++) {
        const at = raceCursor(race, m, x);
        for (let k = 0; k < at.length; k++) expect(at[k]).toBeGreaterThanOrEqual(prev[k]);
        prev = at;
      }
      // Past the extent every entry sits on its final event.
      expect(Array.from(prev)).toEqual(race.entries.map((e) => e.trace.events.length - 1));
    }
  });
  it('shows the start before any evaluation', () => {
    expect(eventAt(race.entries[0], 'function', 0)).toBe(0);
    expect(eventAt(race.entries[0], 'function', -5)).toBe(0);
  });
});

describe('raceExtent', () => {
  it('is the largest final measure over the entries', () => {
    const race: Race = { entries: [raceEntry(lm), raceEntry(gd), raceEntry(ccd)] };
    expect(raceExtent(race, 'iteration')).toBe(3);
    expect(raceExtent(race, 'function')).toBe(5);
    expect(raceExtent(race, 'jacobian')).toBe(3);
  });
});

describe('raceSeries', () => {
  it('gives each entry its error at every shared x and null once it has finished', () => {
    const race: Race = { entries: [raceEntry(lm), raceEntry(gd)] };
    const s = raceSeries(race, 'iteration');
    expect(s.x).toEqual([0, 1, 2, 3]);
    expect(s.errors[0]).toEqual([1, 0.5, 0.1, 0.001]);
    expect(s.errors[1]).toEqual([1, 0.8, 0.6, null]);
  });
});

describe('raceEntry', () => {
  it('summarises iterations, evaluations, final error and status', () => {
    const e = raceEntry(lm);
    expect(e.summary).toEqual({
      iterations: 3,
      functionEvaluations: 5,
      jacobianEvaluations: 3,
      finalError: 0.001,
      status: 'converged',
    });
  });
  it('refuses an empty trace with a message naming the solver', () => {
    expect(() => raceEntry({ ...lm, events: [] })).toThrow(/lm trace has no events/);
  });
});
