import { describe, expect, it } from 'vitest';
import '../test-utils';
import type { TraceEvent } from '../../src/trace/trace';
import { thetaPath } from '../../src/analysis';

// A partial event: only the fields thetaPath reads.
const ev = (
  type: TraceEvent['type'],
  iteration: number,
  theta: number[],
  extra: Record<string, unknown> = {},
): TraceEvent =>
  ({ type, iteration, theta, effectors: [[0, 0, 0]], error: 1, endsIteration: true, ...extra }) as TraceEvent;

describe('thetaPath', () => {
  // θ has 3 entries; the moving columns are DOFs 0 and 2; the plane is (2, 0).
  const events = [
    ev('start', 0, [0, 9, 0]),
    ev('lm-trial', 1, [0.1, 9, 0.2], { dTheta: [0.1, 0.2], mu: 0.5, accepted: true, rho: 0.9, lambda: 0.01 }),
    ev('lm-trial', 2, [0.1, 9, 0.2], { dTheta: [1, -1], D: [2, 4], accepted: false, rho: -0.3 }),
    ev('end', 2, [0.1, 9, 0.2]),
  ];
  const path = thetaPath({ events }, [2, 0], [0, 2]);

  it("projects every event's θ onto the two DOFs", () => {
    expect(path.points.map((p) => [p.a, p.b])).toEqual([
      [0, 0],
      [0.2, 0.1],
      [0.2, 0.1],
      [0.2, 0.1],
    ]);
  });
  it('centres each trial on the θ before it and puts the trial point at centre + Δθ', () => {
    expect(path.trials).toHaveLength(2);
    expect(path.trials[0].centre).toEqual([0, 0]);
    expect(path.trials[0].trial).toBeCloseToArray([0.2, 0.1], 1e-15);
    expect(path.trials[1].centre).toEqual([0.2, 0.1]);
    expect(path.trials[1].trial).toBeCloseToArray([0.2 - 1, 0.1 + 1], 1e-15);
    expect(path.trials[1].accepted).toBe(false);
  });
  it("gives a circle of radius μ for D = I and semi-axes μ/D_k for Marquardt's D", () => {
    expect(path.trials[0].circle).toBe(true);
    expect(path.trials[0].radii).toEqual([0.5, 0.5]);
    // μ = ‖DΔθ‖ = ‖(2·1, 4·(−1))‖ = √20; plane axis a is DOF 2 (column 1, D = 4), b is DOF 0 (column 0, D = 2).
    expect(path.trials[1].circle).toBe(false);
    expect(path.trials[1].mu).toBeCloseTo(Math.sqrt(20), 14);
    expect(path.trials[1].radii).toBeCloseToArray([Math.sqrt(20) / 4, Math.sqrt(20) / 2], 1e-14);
  });
  it('treats a DOF that is not a moving column as not stepping, and a zero D_k as unbounded', () => {
    const p = thetaPath(
      { events: [events[0], ev('lm-trial', 1, [0, 9, 0], { dTheta: [0.3, 0.4], D: [0, 1], mu: 1, accepted: false })] },
      [1, 0],
      [0, 2],
    );
    expect(p.trials[0].trial).toBeCloseToArray([9, 0.3], 1e-15);
    expect(p.trials[0].radii[1]).toBe(Infinity);
  });
});
