import { describe, expect, it, vi } from 'vitest';
import { restPose } from '../../src/kinematics';
import { gd } from '../../src/solvers/gd';
import { record } from '../../src/solvers/run';
import { chainProblem } from './test-problems';

// A small cap, so that the test records a few hundred events rather than a million.
vi.mock('../../src/solvers/work-bounds', async (original) => ({
  ...(await original<typeof import('../../src/solvers/work-bounds')>()),
  MAX_RECORDED_EVENTS: 300,
}));

describe('record', () => {
  it('refuses to keep more than MAX_RECORDED_EVENTS events, naming the ceiling', () => {
    // A fixed tiny α keeps making progress, so neither the stall test nor convergence ends it soon.
    const p = chainProblem(2, [1, 1, 0]);
    const options = { lineSearch: 'none', alpha: 1e-4, maxIterations: 100_000, tolerance: 0 } as const;
    expect(() => record(gd, p, restPose(p.skeleton), options)).toThrow(
      new RangeError(
        'gd: a recorded trace may hold at most MAX_RECORDED_EVENTS = 300 events; ask for fewer iterations, or stream the events to a file',
      ),
    );
  });

  it('records a trace below the ceiling in full', () => {
    const p = chainProblem(2, [1, 1, 0]);
    const trace = record(gd, p, restPose(p.skeleton), { maxIterations: 50 });
    expect(trace.events.length).toBeLessThanOrEqual(300);
    expect(trace.events.at(-1)?.type).toBe('end');
  });
});
