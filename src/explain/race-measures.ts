/** What a race's shared axis counts, as its menu, its plot's axis and its position line name it. */
import type { AlignMeasure } from '../analysis/race';

export const raceMeasureNames: Readonly<Record<AlignMeasure, string>> = {
  iteration: 'iterations',
  jacobian: 'Jacobian evaluations',
  function: 'function evaluations',
};
