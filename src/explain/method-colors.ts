/**
 * One colour per IK method, used by every view that compares methods (race scene,
 * race plot and table, θ-space path, basin maps, batch histograms), so CCD is the
 * same blue everywhere. Chosen from Okabe–Ito plus a purple, distinct from each other
 * for the common colour-blindnesses; the target is drawn in ink so it never competes.
 */
import { listSolvers } from '../solvers/registry';
import type { SolverKind } from '../trace/trace';

export const methodColors: Readonly<Record<SolverKind, string>> = {
  ccd: '#0072b2',
  gd: '#009e73',
  gn: '#d55e00',
  lm: '#7b3294',
  'two-joint': '#e69f00',
};

/** Menu, legend and title names by kind: the registry's labels, the one table of them. */
export const methodLabels: Readonly<Record<SolverKind, string>> = Object.fromEntries(
  listSolvers().map((e) => [e.kind, e.label]),
) as Record<SolverKind, string>;

export const methodShort: Readonly<Record<SolverKind, string>> = {
  ccd: 'CCD',
  gd: 'GD',
  gn: 'GN',
  lm: 'LM',
  'two-joint': '2-joint',
};
