import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { toDegrees, toRadians } from '../../src/kinematics';

describe('toRadians', () => {
  it('converts hand-checked angles', () => {
    expect(toRadians(180)).toBeCloseTo(Math.PI, 15);
    expect(toRadians(-90)).toBeCloseTo(-Math.PI / 2, 15);
    expect(toRadians(0)).toBe(0);
  });
});

describe('toDegrees', () => {
  it('converts hand-checked angles and round-trips with toRadians', () => {
    expect(toDegrees(Math.PI / 4)).toBeCloseTo(45, 13);
    fc.assert(
      fc.property(fc.double({ min: -1e4, max: 1e4, noNaN: true }), (deg) => {
        expect(toDegrees(toRadians(deg))).toBeCloseTo(deg, 9);
      }),
      { seed: 42, numRuns: 200 },
    );
  });
});
