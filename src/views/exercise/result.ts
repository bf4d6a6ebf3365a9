/**
 * The result of a check, in the page's role=status region: a one-line summary (which a screen
 * reader announces), the first failure in full (the quantity, the joint's index and both
 * values, in the page's language: failure-words.ts), and every case as passed or failed.
 */
import type { Grade } from '../../exercises/grade';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { caseMessage, failureSentence } from './failure-words';

export function renderRunning(host: HTMLElement, cases: number): void {
  host.replaceChildren(el('p', 'ex-summary', t().exercise.result.checking(String(cases))));
  host.dataset.state = 'running';
}

export function renderError(host: HTMLElement, message: string): void {
  host.replaceChildren(el('p', 'ex-summary ex-failed', t().exercise.result.couldNotRun(message)));
  host.dataset.state = 'error';
}

export function renderGrade(host: HTMLElement, grade: Grade): void {
  const w = t().exercise;
  const summary = grade.passed
    ? w.result.passed(String(grade.cases))
    : w.result.failed(String(grade.failed), String(grade.cases));
  const parts: HTMLElement[] = [el('p', `ex-summary ${grade.passed ? 'ex-passed' : 'ex-failed'}`, summary)];
  if (grade.first) {
    const first = el('p', 'ex-first');
    const c = grade.first.case;
    first.append(
      el('strong', undefined, c ? w.result.firstFailureOf(w.caseName(c)) : w.result.firstFailure),
      el('code', 'ex-first-message', failureSentence(grade.first)),
    );
    parts.push(first);
  }
  const list = el('ul', 'ex-cases');
  list.setAttribute('aria-label', w.result.everyCase);
  for (const r of grade.results) {
    const li = el('li', r.passed ? 'ex-case ex-case-passed' : 'ex-case ex-case-failed');
    li.append(el('span', 'ex-case-mark', r.passed ? '✓' : '✗'), el('span', 'ex-case-name', w.caseName(r.name)));
    li.append(el('span', 'ex-case-verdict', r.passed ? w.result.casePassed : w.result.caseFailed));
    if (!r.passed && r.message && r.message !== grade.first?.message)
      li.append(el('span', 'ex-case-why', caseMessage(r.message)));
    list.appendChild(li);
  }
  parts.push(list);
  host.replaceChildren(...parts);
  host.dataset.state = grade.passed ? 'passed' : 'failed';
}
