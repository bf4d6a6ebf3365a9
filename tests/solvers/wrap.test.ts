import { describe, expect, it } from 'vitest';
import { createFkState, forwardKinematics, serialChain, planarArm } from '../../src/kinematics';
import { unwrapTurns } from '../../src/solvers/wrap';

describe(unwrapTurns, () => {
  const chain = serialChain({ lengths: [1, 0.8, 0.6], joint: 'ball' });
  const all = Array.from({ length: chain.dofCount }, (_, k) => k);

  it('takes whole turns out of each rotation DOF and leaves every joint where it was', () => {
    const theta0 = new Float64Array(chain.dofCount);
    const theta = Float64Array.from(all, (k) => 0.3 * k - 1 + (k % 3) * 2 * Math.PI * (k % 2 ? 2 : -1));
    const before = createFkState(chain),
      after = createFkState(chain);
    forwardKinematics(chain, theta, before);
    const changed = unwrapTurns(chain, all, theta, theta0);
    expect(changed).toBeGreaterThan(0);
    forwardKinematics(chain, theta, after);
    for (let i = 0; i < before.p.length; i++) expect(after.p[i]).toBeCloseTo(before.p[i], 12);
    for (const k of all) expect(Math.abs(theta[k] - theta0[k])).toBeLessThanOrEqual(Math.PI + 1e-12);
  });

  it('measures the half turn from the start value, not from zero', () => {
    const theta0 = Float64Array.from(all, () => 3);
    const theta = Float64Array.from(all, () => 3 + 0.5 + 2 * Math.PI);
    unwrapTurns(chain, all, theta, theta0);
    for (const k of all) expect(theta[k]).toBeCloseTo(3.5, 12);
  });

  it('leaves a step of less than half a turn alone, and DOFs not listed', () => {
    const theta0 = new Float64Array(chain.dofCount);
    const theta = Float64Array.from(all, (k) => (k === 0 ? 7 : 3));
    expect(unwrapTurns(chain, [1, 2], theta, theta0)).toBe(0);
    expect(theta[0]).toBe(7);
    expect(theta[1]).toBe(3);
  });

  it('keeps the value when the wrapped one would break a joint limit', () => {
    const arm = planarArm([1, 1], { min: 0, max: 7 });
    const theta0 = new Float64Array(arm.dofCount);
    const theta = Float64Array.from([6.5, 6.5]);
    // 6.5 − 2π ≈ 0.22 is inside [0, 7]: wrapped; with a floor of 1 it would not be.
    expect(unwrapTurns(arm, [0, 1], theta, theta0)).toBe(2);
    expect(theta[0]).toBeCloseTo(6.5 - 2 * Math.PI, 12);
    const tight = planarArm([1, 1], { min: 1, max: 7 });
    const t2 = Float64Array.from([6.5, 6.5]);
    expect(unwrapTurns(tight, [0, 1], t2, theta0)).toBe(0);
    expect(t2[0]).toBe(6.5);
  });
});
