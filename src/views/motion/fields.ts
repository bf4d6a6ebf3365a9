/** The sidebar's small form parts: a labelled control and a number input. */
import { el } from '../../ui/el';

export function labelled(text: string, control: HTMLElement): HTMLLabelElement {
  const l = el('label', 'field');
  l.append(el('span', 'field-label', text), control);
  return l;
}

export function numberInput(value: number, step: number, min?: number): HTMLInputElement {
  const i = el('input');
  i.type = 'number';
  i.step = String(step);
  if (min !== undefined) i.min = String(min);
  i.value = String(value);
  return i;
}

/** An error's message for a status line. */
export const messageOf = (err: unknown): string => (err instanceof Error ? err.message : String(err));
