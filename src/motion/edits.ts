/**
 * Undo and redo as a pure history of edits. An edit says which frames it wrote and
 * holds their θ rows before and after; the history is an immutable list with a
 * cursor. Undo writes the "before" rows back, redo the "after" rows, so any sequence
 * of undo and redo returns exactly to a recorded state (bit for bit).
 */
import type { Motion } from './motion';

export interface Edit {
  /** What the user did, for the undo button's tooltip, e.g. "IK on LeftHand, frame 12". */
  readonly label: string;
  /** First frame written; the rows cover frames first … first + rows − 1. */
  readonly first: number;
  readonly before: Float64Array;
  readonly after: Float64Array;
}

export interface History {
  readonly edits: readonly Edit[];
  /** Number of edits applied: edits[0 … cursor − 1] are done, the rest can be redone. */
  readonly cursor: number;
}

export const EMPTY_HISTORY: History = { edits: [], cursor: 0 };

/** Builds an edit of frames first… from the motion's current rows and the new rows. */
export function makeEdit(motion: Motion, label: string, first: number, after: Float64Array): Edit {
  const n = motion.skeleton.dofCount;
  if (n > 0 && after.length % n !== 0)
    throw new RangeError(`an edit must hold whole frames of ${n} values, got ${after.length}`);
  const rows = n === 0 ? 0 : after.length / n;
  if (first < 0 || first + rows > motion.frameCount)
    throw new RangeError(`frames ${first}…${first + rows - 1} are outside the clip (0…${motion.frameCount - 1})`);
  return { label, first, before: motion.theta.slice(first * n, (first + rows) * n), after: after.slice() };
}

function write(motion: Motion, first: number, rows: Float64Array): void {
  motion.theta.set(rows, first * motion.skeleton.dofCount);
}

/** Applies an edit to the motion and records it, dropping anything that could be redone. */
export function commit(history: History, motion: Motion, edit: Edit): History {
  write(motion, edit.first, edit.after);
  return { edits: [...history.edits.slice(0, history.cursor), edit], cursor: history.cursor + 1 };
}

export function canUndo(history: History): boolean {
  return history.cursor > 0;
}

export function canRedo(history: History): boolean {
  return history.cursor < history.edits.length;
}

/** Undoes the last applied edit (no-op when there is none). */
export function undo(history: History, motion: Motion): History {
  if (!canUndo(history)) return history;
  const e = history.edits[history.cursor - 1];
  write(motion, e.first, e.before);
  return { edits: history.edits, cursor: history.cursor - 1 };
}

/** Re-applies the next undone edit (no-op when there is none). */
export function redo(history: History, motion: Motion): History {
  if (!canRedo(history)) return history;
  const e = history.edits[history.cursor];
  write(motion, e.first, e.after);
  return { edits: history.edits, cursor: history.cursor + 1 };
}
