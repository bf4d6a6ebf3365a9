/**
 * The link words of the Jacobian panels: `jac=on` shows the three Jacobians compared, with
 * `jac.h=` its FD step and `jac.fd=forward` its difference (central when absent); `null=rest`
 * or `null=limits` shows the null-space panel with that secondary objective.
 */
import { H_MAX, H_MIN } from '../../analysis/jacobian-compare';
import { NULL_OBJECTIVES, type NullObjective } from '../../analysis/null-space';
import type { FdMode } from '../../solvers/jacobian-fd';
import { t } from '../../i18n';

/** The link errors' words, in the page's language. */
const L = () => t().playground.links;

export interface JacobianWords {
  /** The comparison panel is shown. */
  compare: boolean;
  /** Its FD step h, in [1e−12, 1e−1]. */
  h: number;
  fd: FdMode;
  /** The null-space panel's objective; null = the panel is off. */
  nullSpace: NullObjective | null;
}

export const DEFAULT_FD_STEP = 1e-6;

export const defaultJacobianWords = (): JacobianWords => ({
  compare: false,
  h: DEFAULT_FD_STEP,
  fd: 'central',
  nullSpace: null,
});

/** h to two significant digits, so a dragged log slider gives a short link that reads back the same. */
export const quantiseStep = (h: number): number => Number(h.toPrecision(2));

export function writeJacobianWords(w: JacobianWords, q: URLSearchParams): void {
  if (w.compare) {
    q.set('jac', 'on');
    if (w.h !== DEFAULT_FD_STEP) q.set('jac.h', String(w.h));
    if (w.fd !== 'central') q.set('jac.fd', w.fd);
  }
  if (w.nullSpace) q.set('null', w.nullSpace);
}

/** Reads the words over the defaults; a bad one goes to `problems` and stays at its default. */
export function readJacobianWords(q: URLSearchParams, problems: string[]): JacobianWords {
  const w = defaultJacobianWords();
  const jac = q.get('jac');
  if (jac !== null) {
    if (jac === 'on' || jac === 'off') w.compare = jac === 'on';
    else problems.push(L().jacOnOff(jac));
  }
  const h = q.get('jac.h');
  if (h !== null) {
    const v = Number(h);
    if (h.trim() !== '' && Number.isFinite(v) && v >= H_MIN && v <= H_MAX) w.h = quantiseStep(v);
    else problems.push(L().jacStep(String(H_MIN), String(H_MAX), h));
  }
  const fd = q.get('jac.fd');
  if (fd !== null) {
    if (fd === 'central' || fd === 'forward') w.fd = fd;
    else problems.push(L().jacFd(fd));
  }
  const ns = q.get('null');
  if (ns !== null) {
    if ((NULL_OBJECTIVES as readonly string[]).includes(ns)) w.nullSpace = ns as NullObjective;
    else if (ns !== 'off') problems.push(L().nullObjective(NULL_OBJECTIVES.join(', '), ns));
  }
  return w;
}
