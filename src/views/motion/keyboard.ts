/**
 * The motion page's own keys, beside the playback bar's (space, ← →, Home, End):
 * Ctrl/⌘+Z undoes, Ctrl/⌘+Shift+Z and Ctrl/⌘+Y redo, L toggles loop, B the body. Not while
 * typing in a form field. With the 3D view focused, ← → still step frames (the bar
 * leaves arrows on a canvas to the view) and the IK handle moves one step a press:
 * A / D along −x / +x, S / W along −y / +y, Q / E along −z / +z, Shift for a fifth
 * of the step. Returns the function that removes the listener.
 */
import { t } from '../../i18n';

export interface MotionKeyActions {
  undoRedo(d: -1 | 1): void;
  toggleLoop(): void;
  toggleBody(): void;
  /** One frame back or on. */
  step(d: -1 | 1): void;
  /** Moves the IK handle by `d` (world units of one step, already scaled). */
  nudge(d: [number, number, number]): void;
}

export type KeyLike = Pick<KeyboardEvent, 'key' | 'altKey' | 'ctrlKey' | 'metaKey' | 'shiftKey'>;

/** What the canvas's label says about its keys, in the page's language (the words are the motion area's viewKeys). */
export const viewKeysLabel = (): string => t().motion.viewKeys;

const AXIS_KEYS: Readonly<Record<string, readonly [number, number]>> = {
  a: [0, -1],
  d: [0, 1],
  s: [1, -1],
  w: [1, 1],
  q: [2, -1],
  e: [2, 1],
};

/** The handle's move for a key press (steps of `step`), or null when the key does not move it. */
export function handleNudge(e: KeyLike, step: number): [number, number, number] | null {
  if (e.altKey || e.ctrlKey || e.metaKey) return null;
  const axis = AXIS_KEYS[e.key.toLowerCase()];
  if (!axis) return null;
  const d: [number, number, number] = [0, 0, 0];
  d[axis[0]] = axis[1] * step * (e.shiftKey ? 0.2 : 1);
  return d;
}

export function listenForMotionKeys(actions: MotionKeyActions, canvas: HTMLElement, step: () => number): () => void {
  const onKey = (e: KeyboardEvent) => {
    const target = e.target instanceof Element ? e.target : null;
    if (target?.closest('input, select, textarea, [contenteditable="true"]')) return;
    const key = e.key.toLowerCase();
    const command = e.ctrlKey || e.metaKey;
    if (command && key === 'z') {
      e.preventDefault();
      actions.undoRedo(e.shiftKey ? 1 : -1);
    } else if (command && key === 'y') {
      e.preventDefault();
      actions.undoRedo(1);
    } else if (!command && !e.altKey && key === 'l') {
      e.preventDefault();
      actions.toggleLoop();
    } else if (!command && !e.altKey && key === 'b') {
      e.preventDefault();
      actions.toggleBody();
    } else if (target === canvas) {
      const d = handleNudge(e, step());
      if (d) {
        e.preventDefault();
        actions.nudge(d);
      } else if (!command && !e.altKey && (e.key === 'ArrowLeft' || e.key === 'ArrowRight')) {
        e.preventDefault();
        actions.step(e.key === 'ArrowLeft' ? -1 : 1);
      }
    }
  };
  document.addEventListener('keydown', onKey);
  return () => document.removeEventListener('keydown', onKey);
}
