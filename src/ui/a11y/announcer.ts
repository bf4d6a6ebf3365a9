/**
 * Accessibility for the lesson views: an ARIA live region that announces each step
 * and each position of the trace in words ("iteration 3: error 0.021, λ 0.01, step
 * accepted"), and the user's reduced-motion preference.
 *
 *   const a = createAnnouncer(host);
 *   a.announce('Step 2 of 8: The second joint');
 *   a.announce(describeCursor(event, 'lm'));
 *
 * Repeating the same text re-announces it (screen readers skip an unchanged region).
 */
import { isNums } from '../../trace/fields';
import { textNumber } from '../../explain/tex';
import { t } from '../../i18n';
import { jointName } from '../../explain/words';

export interface Announcer {
  readonly element: HTMLElement;
  announce(text: string): void;
  /** What the region said last (for tests). */
  readonly last: string;
  dispose(): void;
}

export function createAnnouncer(host: HTMLElement): Announcer {
  const el = document.createElement('div');
  el.className = 'sr-only';
  el.setAttribute('role', 'status');
  el.setAttribute('aria-live', 'polite');
  el.setAttribute('aria-atomic', 'true');
  el.dataset.announcer = '';
  host.appendChild(el);
  let last = '';
  let timer = 0;
  return {
    element: el,
    get last() {
      return last;
    },
    announce(text: string) {
      last = text;
      clearTimeout(timer);
      // Clear first, then write in the next task: the change is what gets read.
      el.textContent = '';
      timer = window.setTimeout(() => {
        el.textContent = text;
      }, 30);
    },
    dispose() {
      clearTimeout(timer);
      el.remove();
    },
  };
}

const num = (v: unknown, digits = 2): string | null => (typeof v === 'number' ? textNumber(v, digits) : null);
const vec = (v: unknown): string | null =>
  isNums(v) ? `(${v.map((x) => textNumber(Math.abs(x) < 1e-12 ? 0 : x, 3)).join(', ')})` : null;

/** A trace event in one spoken line. */
export function describeCursor(e: Readonly<Record<string, unknown>> | undefined, index: number, count: number): string {
  const w = t().a11y;
  if (!e) return w.noTrace;
  const parts: string[] = [];
  const type = String(e.type);
  if (type === 'start') parts.push(w.start);
  else if (type === 'end') parts.push(w.endOfSolve);
  else if (type === 'fk-joint' || type === 'fk-leaf-step') parts.push(w.jointNamed(jointName(String(e.name))));
  else if (typeof e.iteration === 'number') parts.push(w.iteration(String(e.iteration)));
  const bits: string[] = [];
  if (type === 'ccd-joint' && e.joint !== undefined) bits.push(w.joint(String(e.joint)));
  if (typeof e.angle === 'number' && type !== 'fk-joint') bits.push(w.angle(textNumber((e.angle * 180) / Math.PI, 3)));
  const err = num(e.error);
  if (err !== null) bits.push(w.error(err));
  const lambda = num(e.lambda);
  if (lambda !== null) bits.push(`λ ${lambda}`);
  const rho = num(e.rho);
  if (rho !== null) bits.push(`ρ ${rho}`);
  const alpha = num(e.alpha);
  if (alpha !== null) bits.push(`α ${alpha}`);
  if (typeof e.accepted === 'boolean') bits.push(e.accepted ? w.accepted : w.rejected);
  if (type === 'fk-joint') {
    const p = vec(e.p);
    if (p) bits.push(w.position(p));
  }
  if (type === 'fk-leaf-step') {
    const x = vec(e.x);
    if (x) bits.push(`x ${x}`);
  }
  if (type === 'end' && typeof e.reason === 'string' && e.reason) bits.push(t().explain.reason(e.reason));
  return w.line(parts.join(' '), bits, String(index), String(count - 1));
}

/** Whether the user asked the system for less motion (animations off, slower playback). */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}
