/**
 * The motion page's own keys, beside the playback bar's (space, ← →, Home, End):
 * Ctrl/⌘+Z undoes, Ctrl/⌘+Shift+Z and Ctrl/⌘+Y redo, L toggles loop. Not while
 * typing in a form field. Returns the function that removes the listener.
 */
export interface MotionKeyActions {
  undoRedo(d: -1 | 1): void;
  toggleLoop(): void;
}

export function listenForMotionKeys(actions: MotionKeyActions): () => void {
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
    }
  };
  document.addEventListener('keydown', onKey);
  return () => document.removeEventListener('keydown', onKey);
}
