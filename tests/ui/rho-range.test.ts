import { describe, expect, it } from 'vitest';
import { rhoRange } from '../../src/ui/plots';

describe(rhoRange, () => {
  it('always shows 0 … 1, where the acceptance thresholds lie', () => {
    expect(rhoRange(0.4, 0.9)).toEqual([0, 1]);
  });

  it('widens to the trials it can show, but never past −1 … 2', () => {
    expect(rhoRange(-0.3, 1.6)).toEqual([-0.3, 1.6]);
    // A rejected trial whose error rose a thousand times more than predicted.
    expect(rhoRange(-1000, 0.99)).toEqual([-1, 1]);
    expect(rhoRange(0.2, 40)).toEqual([0, 2]);
  });

  it('falls back to 0 … 1 with no finite trial', () => {
    expect(rhoRange(Number.NaN, Number.NaN)).toEqual([0, 1]);
    expect(rhoRange(-Infinity, Infinity)).toEqual([0, 1]);
  });
});
