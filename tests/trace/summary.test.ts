import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm, serialChain } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { record } from '../../src/solvers/run';
import { ccd } from '../../src/solvers/ccd';
import { twoJoint } from '../../src/solvers/two-joint';
import { roundTo, summarizeTrace } from './summarize';

describe('roundTo', () => {
  it('rounds to fixed decimals, turns −0 into 0 and keeps non-finite values printable', () => {
    expect(roundTo(1.23456789, 4)).toBe(1.2346);
    expect(Object.is(roundTo(-1e-12, 6), 0)).toBe(true);
    expect(roundTo(Number.NaN, 3)).toBe('NaN');
    expect(roundTo(-Infinity, 3)).toBe('-Infinity');
  });
});

describe('summarizeTrace', () => {
  it('summarises a two-joint trace (snapshot of rounded data)', () => {
    const sk = serialChain({ lengths: [1, 0.8], joint: 'ball' });
    const trace = record(
      twoJoint,
      createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0.5, 1, 0.3] }] }),
      new Float64Array(6),
      { pole: [0, 0, 1] },
    );
    expect(summarizeTrace(trace)).toMatchSnapshot();
  });

  it('summarises a CCD trace of a planar arm (snapshot of rounded data)', () => {
    const arm = planarArm([1, 0.8, 0.5]);
    const trace = record(
      ccd,
      createProblem({ skeleton: arm, effectors: [{ joint: 'end', target: [1, 1.2, 0] }] }),
      [0.2, 0.3, 0.1],
      { maxIterations: 4, tolerance: 1e-3 },
    );
    const summary = summarizeTrace(trace, { digits: 5 });
    expect(summary.eventTypes).toEqual({ 'ccd-joint': 3 * trace.iterations, end: 1, start: 1 });
    expect(summary.errorPerIteration.length).toBe(trace.iterations + 1);
    expect(summary).toMatchSnapshot();
  });

  it('lists big arrays by size and drops θ copies from the events', () => {
    const trace = {
      version: 1 as const,
      solver: 'lm' as const,
      options: { lambda0: 0.001 },
      dofNames: ['a', 'b'],
      effectorNames: ['e'],
      targets: [[1, 2, 3]] as [number, number, number][],
      events: [
        {
          type: 'lm-trial',
          iteration: 1,
          theta: [0.1, 0.2],
          effectors: [[1, 2, 3]] as [number, number, number][],
          error: 0.5,
          endsIteration: true,
          J: [
            [1, 2],
            [3, 4],
            [5, 6],
          ],
          r: [1, 2, 3, 4, 5, 6],
          rho: 0.123456789,
          accepted: true,
        },
      ],
      status: 'converged' as const,
      iterations: 1,
    };
    const s = summarizeTrace(trace, { digits: 3 });
    expect(s.events[0].fields).toEqual({ J: '[3×2]', accepted: true, r: '[6]', rho: 0.123 });
    expect(s.finalTheta).toEqual([0.1, 0.2]);
    expect(() => summarizeTrace(trace, { digits: 1.5 })).toThrow(/digits/);
  });
});
