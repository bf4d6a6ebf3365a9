/**
 * One colour per IK method, used by every view that compares methods (race scene,
 * race plot and table, θ-space path, basin maps, batch histograms), so CCD is the
 * same blue everywhere. Chosen from Okabe–Ito plus a purple, distinct from each other
 * for the common colour-blindnesses; the target is drawn in ink so it never competes.
 */
import { t } from '../i18n';
import { SOLVER_KINDS } from '../solvers/registry';
import type { SolverKind } from '../trace/trace';

export const methodColors: Readonly<Record<SolverKind, string>> = {
  ccd: '#0072b2',
  gd: '#009e73',
  gn: '#d55e00',
  lm: '#7b3294',
  'two-joint': '#e69f00',
};

/** A table by kind whose entries are read when they are looked up, so they follow the page's language. */
function byKind(word: (kind: SolverKind) => string): Readonly<Record<SolverKind, string>> {
  const table = {} as Record<SolverKind, string>;
  for (const kind of SOLVER_KINDS) Object.defineProperty(table, kind, { get: () => word(kind), enumerable: true });
  return table;
}

/** Menu, legend and title names by kind, in the current language. */
export const methodLabels: Readonly<Record<SolverKind, string>> = byKind((k) => t().analysis.methods[k]);

/** Short names for legends and plot series, in the current language. */
export const methodShort: Readonly<Record<SolverKind, string>> = byKind((k) => t().analysis.methodsShort[k]);
