/**
 * Errors in the page, never a blank page: an uncaught error or rejected promise is
 * shown with where it happened (file:line:column from the stack, or the location a
 * parser put in the message), and the rest of the page keeps working. The message itself is
 * quoted as it was thrown; the words around it are the page's language.
 */
import { t } from '../i18n';

/** "file:line:col" of the first stack frame that is ours, or '' if the stack says nothing. */
export function errorLocation(err: unknown): string {
  const stack = err instanceof Error ? (err.stack ?? '') : '';
  for (const line of stack.split('\n').slice(1)) {
    const m = /\(?((?:https?|file):\/\/[^\s)]+):(\d+):(\d+)\)?\s*$/.exec(line.trim());
    if (m) {
      const file = m[1].replace(/^.*\/(assets|src)\//, '$1/');
      return `${file}:${m[2]}:${m[3]}`;
    }
  }
  return '';
}

export function describeError(err: unknown): string {
  if (err instanceof Error) return `${err.name === 'Error' ? '' : err.name + ': '}${err.message}`;
  return String(err);
}

/** A box in `host` saying what failed, where, and what still works. */
export function renderError(host: HTMLElement, title: string, err: unknown): HTMLElement {
  const box = document.createElement('div');
  box.className = 'error-box';
  box.setAttribute('role', 'alert');
  const h = document.createElement('h2');
  h.textContent = title;
  const w = t().errors;
  const msg = document.createElement('pre');
  const where = errorLocation(err);
  msg.textContent = describeError(err) + (where ? `\n  ${w.at(where)}` : '');
  const hint = document.createElement('p');
  const home = document.createElement('a');
  home.href = '#/';
  home.textContent = w.home;
  hint.append(w.stillWorks, home, w.orReload);
  box.append(h, msg, hint);
  host.appendChild(box);
  return box;
}

/** A link that asks for what cannot be shown: its message in a box, the page otherwise empty. */
export function linkErrorBox(host: HTMLElement, err: unknown): HTMLElement {
  const box = document.createElement('div');
  box.className = 'race-error';
  box.setAttribute('role', 'alert');
  box.textContent = err instanceof Error ? err.message : String(err);
  host.append(box);
  return box;
}

let toastHost: HTMLElement | null = null;

export function toast(message: string, kind: 'info' | 'error' = 'info'): void {
  if (!toastHost) {
    toastHost = document.createElement('div');
    toastHost.className = 'toast-host';
    toastHost.setAttribute('aria-live', 'polite');
    document.body.appendChild(toastHost);
  }
  const t = document.createElement('div');
  t.className = `toast ${kind}`;
  t.textContent = message;
  t.addEventListener('click', () => t.remove());
  toastHost.appendChild(t);
  // Long enough to read: 3.5 s plus about the time a sentence takes, at most 12 s.
  if (kind === 'info') setTimeout(() => t.remove(), Math.min(12_000, 3500 + 50 * message.length));
}

/** Uncaught errors become a toast with their location instead of a silent console line. */
export function installGlobalErrorHandlers(): void {
  window.addEventListener('error', (e) => {
    const err = e.error ?? new Error(`${e.message} (${e.filename}:${e.lineno}:${e.colno})`);
    const where = errorLocation(err);
    toast(where ? t().errors.toastAt(describeError(err), where) : describeError(err), 'error');
  });
  window.addEventListener('unhandledrejection', (e) => {
    const where = errorLocation(e.reason);
    toast(where ? t().errors.toastAt(describeError(e.reason), where) : describeError(e.reason), 'error');
  });
}
