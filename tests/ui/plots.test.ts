import { describe, expect, it } from 'vitest';
import { logTickLabels, rhoRange } from '../../src/ui/plots';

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

describe(logTickLabels, () => {
  it('labels only powers of ten, at most about five, on an axis of many decades', () => {
    const vals = [1e-8, 2e-8, 5e-8, 1e-6, 1e-4, 1e-2, 1, 2];
    expect(logTickLabels(vals)).toEqual(['1e-8', '', '', '1e-6', '1e-4', '1e-2', '1', '']);
  });

  it('labels 2 and 5 as well on an axis of less than two decades, so a plateau never shows one number', () => {
    expect(logTickLabels([0.3, 0.5, 0.7, 1, 2])).toEqual(['', '0.5', '', '1', '2']);
    expect(logTickLabels([2e-5, 5e-5, 7e-5])).toEqual(['2e-5', '5e-5', '']);
  });
});
