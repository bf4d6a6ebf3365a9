/**
 * The lesson's keys: → PageDown next step, ← PageUp previous step (space too in
 * presenter mode); Shift+→ / Shift+← or . and , step through the trace; space plays
 * it (not in presenter mode); Home / End jump to its start / end; the rest (F, P, B)
 * go to the projector. Keys typed into a field are the field's; with the screen
 * blanked, the projector has them all.
 */
import type { Projector } from '../../ui/presenter/projector';

export interface KeyActions {
  readonly present: boolean;
  /** Whether the step lets the reader move through its trace. */
  canPlay(): boolean;
  nextStep(): void;
  prevStep(): void;
  stepTrace(d: 1 | -1): void;
  togglePlay(): void;
  first(): void;
  last(): void;
  readonly projector: Projector | null;
}

/** Listens on the document for the lesson's keys until the returned function is called. */
export function listenLessonKeys(act: KeyActions): () => void {
  const onKey = (e: KeyboardEvent): void => {
    const t = e.target;
    if (t instanceof Element && t.closest('input, select, textarea, [contenteditable="true"]')) return;
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (act.projector?.isBlank) {
      if (act.projector.handleKey(e)) e.preventDefault();
      return;
    }
    const trace = act.canPlay();
    const k = e.key;
    let handled = true;
    if ((k === 'ArrowRight' && e.shiftKey) || k === '.') {
      if (trace) act.stepTrace(1);
    } else if ((k === 'ArrowLeft' && e.shiftKey) || k === ',') {
      if (trace) act.stepTrace(-1);
    } else if (k === 'ArrowRight' || k === 'PageDown' || (k === ' ' && act.present)) act.nextStep();
    else if (k === 'ArrowLeft' || k === 'PageUp') act.prevStep();
    else if (k === ' ') {
      if (trace) act.togglePlay();
    } else if (k === 'Home') {
      if (trace) act.first();
    } else if (k === 'End') {
      if (trace) act.last();
    } else handled = act.projector?.handleKey(e) ?? false;
    if (handled) e.preventDefault();
  };
  document.addEventListener('keydown', onKey);
  return () => document.removeEventListener('keydown', onKey);
}
