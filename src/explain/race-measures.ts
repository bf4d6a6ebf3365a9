/** What a race's shared axis counts, as its menu, its plot's axis and its position line name it. */
import { t } from '../i18n';
import { ALIGN_MEASURES, type AlignMeasure } from '../analysis/race';

/** Read at look-up, so the names follow the page's language. */
export const raceMeasureNames: Readonly<Record<AlignMeasure, string>> = Object.defineProperties(
  {} as Record<AlignMeasure, string>,
  Object.fromEntries(ALIGN_MEASURES.map((m) => [m, { get: () => t().analysis.measures[m], enumerable: true }])),
);
