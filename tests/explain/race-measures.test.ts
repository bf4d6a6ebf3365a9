import { describe, expect, it } from 'vitest';
import { ALIGN_MEASURES } from '../../src/analysis/race';
import { raceMeasureNames } from '../../src/explain/race-measures';

describe('raceMeasureNames', () => {
  it('names what the shared axis counts, for every measure', () => {
    expect(ALIGN_MEASURES.map((m) => raceMeasureNames[m])).toEqual([
      'iterations',
      'Jacobian evaluations',
      'function evaluations',
    ]);
  });
});
