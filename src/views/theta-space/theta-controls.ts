/**
 * The θ-space page's method pickers: the solver, and LM's form (damped or trust region),
 * shown only for LM. A pick hands back the link's query with that key set.
 */
import { methodLabels } from '../../explain/method-colors';
import { el } from '../../ui/el';
import type { SolverKind } from '../../trace/trace';
import { t } from '../../i18n';

/** The solvers the θ-space page records (two-joint has no iterations to draw). */
export const THETA_SOLVERS: readonly SolverKind[] = ['lm', 'gn', 'gd', 'ccd'];

/** LM's forms by their link word. */
const FORMS = ['damped', 'trust-region'] as const;

function labelled(text: string, control: HTMLElement): HTMLLabelElement {
  const l = el('label', undefined, text);
  l.append(control);
  return l;
}

function select(label: string, options: readonly [string, string][], value: string): HTMLSelectElement {
  const s = el('select');
  s.setAttribute('aria-label', label);
  for (const [v, text] of options) {
    const o = el('option', undefined, text);
    o.value = v;
    s.append(o);
  }
  s.value = value;
  return s;
}

/** The pickers for `kind` and `form`; `onPick(key, value)` when one changes. */
export function thetaControls(
  kind: SolverKind,
  form: string,
  onPick: (key: 'solver' | 'form', value: string) => void,
): HTMLElement {
  const box = el('div', 'theta-controls');
  const w = t().thetaSpace;
  const solver = select(
    w.solverMenu,
    THETA_SOLVERS.map((k) => [k, methodLabels[k]]),
    kind,
  );
  const lmForm = select(
    w.formMenu,
    FORMS.map((f) => [f, w.forms[f]]),
    form,
  );
  solver.addEventListener('change', () => onPick('solver', solver.value));
  lmForm.addEventListener('change', () => onPick('form', lmForm.value));
  const formLabel = labelled(w.formLabel, lmForm);
  formLabel.hidden = kind !== 'lm';
  box.append(labelled(w.solverLabel, solver), formLabel);
  return box;
}
