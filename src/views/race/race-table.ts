/**
 * The race view's table: one row per method with its status, iterations, evaluations and
 * final error, and a cell for the error at the shared position. Each row carries
 * data-method, and data-event once the position is shown.
 */
import type { Race } from '../../analysis/race';
import type { SolverKind } from '../../trace/trace';
import { methodColors, methodLabels } from '../../explain/method-colors';
import { el } from '../../ui/el';
import { t } from '../../i18n';

export const fmtError = (v: number) => (v === 0 ? '0' : v.toExponential(2));

export interface RaceTableRow {
  readonly row: HTMLTableRowElement;
  readonly now: HTMLTableCellElement;
}

/** Fills the table with a row per entry of the race; returns the rows by method. */
export function buildRaceTable(table: HTMLTableElement, race: Race): Map<SolverKind, RaceTableRow> {
  const rows = new Map<SolverKind, RaceTableRow>();
  const head = el('tr');
  const w = t();
  head.append(...Object.values(w.race.columns).map((h) => el('th', undefined, h)));
  const body = race.entries.map((e) => {
    const tr = el('tr');
    tr.dataset.method = e.kind;
    const name = el('td', 'race-method');
    const sw = el('span', 'swatch');
    sw.style.background = methodColors[e.kind];
    name.append(sw, methodLabels[e.kind]);
    const status = el('td', `race-status status-${e.summary.status}`, w.analysis.statuses[e.summary.status]);
    const now = el('td', 'race-now');
    tr.append(
      name,
      status,
      el('td', 'num', String(e.summary.iterations)),
      el('td', 'num', String(e.summary.functionEvaluations)),
      el('td', 'num', String(e.summary.jacobianEvaluations)),
      el('td', 'num', fmtError(e.summary.finalError)),
      now,
    );
    rows.set(e.kind, { row: tr, now });
    return tr;
  });
  const thead = el('thead');
  thead.append(head);
  const tbody = el('tbody');
  tbody.append(...body);
  table.replaceChildren(thead, tbody);
  return rows;
}
