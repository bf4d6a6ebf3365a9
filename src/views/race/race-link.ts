/**
 * The race view's own keys in its link, beside the analysis routes' chain, target and
 * theta0 (ui/analysis-route-state.ts):
 *   layout=overlay|split, measure=iteration|jacobian|function, t=<position on the
 *   measure's axis> (left out: the end), batch=<number of random targets> (default 200).
 * A key at its default is left out, so a link says only what differs.
 */
import { ALIGN_MEASURES, type AlignMeasure } from '../../analysis/race';
import type { RaceLayout } from '../../scene/race/race-scene';
import { validCount } from './race-batch';
import type { RaceViewState } from './race-view';
import { t } from '../../i18n';

export const DEFAULT_BATCH_COUNT = 200;

export interface RaceLink {
  readonly layout: RaceLayout;
  readonly measure: AlignMeasure;
  /** The shared cursor; absent = the end of the race. */
  readonly position?: number;
  readonly batchCount: number;
}

/** The view's keys of a link; a bad value throws an error that names the key and what it takes. */
export function readRaceLink(q: URLSearchParams): RaceLink {
  const measure = (q.get('measure') ?? 'iteration') as AlignMeasure;
  if (!ALIGN_MEASURES.includes(measure)) throw new Error(t().race.badMeasure(measure, ALIGN_MEASURES.join(', ')));
  const layout = (q.get('layout') ?? 'overlay') as RaceLayout;
  if (layout !== 'overlay' && layout !== 'split') throw new Error(t().race.badLayout(layout));
  const at = q.get('t');
  const position = at === null ? undefined : Number(at);
  if (position !== undefined && !(at!.trim() !== '' && Number.isInteger(position) && position >= 0))
    throw new Error(t().race.badPosition(at ?? ''));
  const b = q.get('batch');
  const batchCount = b === null ? DEFAULT_BATCH_COUNT : Number(b);
  if (b !== null && !(b.trim() !== '' && validCount(batchCount))) throw new Error(t().race.badBatch(b));
  return { layout, measure, position, batchCount };
}

/** `base` (the route's query) with the view's state written over its keys. */
export function writeRaceLink(base: URLSearchParams, s: RaceViewState): URLSearchParams {
  const q = new URLSearchParams(base);
  const put = (key: string, value: string | null) => (value === null ? q.delete(key) : q.set(key, value));
  put('layout', s.layout === 'overlay' ? null : s.layout);
  put('measure', s.measure === 'iteration' ? null : s.measure);
  put('t', s.position >= s.extent ? null : String(s.position));
  put('batch', s.batchCount === DEFAULT_BATCH_COUNT ? null : String(s.batchCount));
  return q;
}
