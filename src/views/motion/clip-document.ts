/**
 * The loaded clip and its edits: the motion, its undo history, the last frame edit
 * (for "apply to range"), and the pose being shown (θ and its FK).
 */
import { createFkState, type FkState } from '../../kinematics/fk';
import { canRedo, canUndo, commit, EMPTY_HISTORY, makeEdit, redo, undo, type History } from '../../motion/edits';
import type { Motion } from '../../motion/motion';
import { MotionSampler } from '../../motion/sampling';

/** One frame edited by a drag: the frame's θ before and after, and the edit's label in the history. */
export interface FrameEdit {
  readonly frame: number;
  readonly before: Float64Array;
  readonly after: Float64Array;
  readonly label: string;
}

export class ClipDocument {
  motion!: Motion;
  sampler!: MotionSampler;
  /** FK of the pose shown. */
  fk!: FkState;
  /** θ of the pose shown. */
  theta!: Float64Array;
  history: History = EMPTY_HISTORY;
  lastFrameEdit: FrameEdit | null = null;

  load(motion: Motion): void {
    this.motion = motion;
    this.sampler = new MotionSampler(motion);
    this.fk = createFkState(motion.skeleton);
    this.theta = new Float64Array(motion.skeleton.dofCount);
    this.history = EMPTY_HISTORY;
    this.lastFrameEdit = null;
  }

  get loaded(): boolean {
    return this.motion !== undefined;
  }
  get canUndo(): boolean {
    return canUndo(this.history);
  }
  get canRedo(): boolean {
    return canRedo(this.history);
  }
  /** The labels of the edits in force, oldest first. */
  get applied(): string[] {
    return this.history.edits.slice(0, this.history.cursor).map((e) => e.label);
  }
  /** The newest edit in force (what Undo takes back). */
  get lastEdit(): string | null {
    return this.history.edits[this.history.cursor - 1]?.label ?? null;
  }
  /** The edit Redo puts back. */
  get nextEdit(): string | null {
    return this.history.edits[this.history.cursor]?.label ?? null;
  }

  /** Writes `rows` (whole frames of θ from frame `first`) into the motion as one undoable edit. */
  edit(label: string, first: number, rows: Float64Array): void {
    this.history = commit(this.history, this.motion, makeEdit(this.motion, label, first, rows));
  }

  undo(): void {
    this.history = undo(this.history, this.motion);
    this.lastFrameEdit = null;
  }
  redo(): void {
    this.history = redo(this.history, this.motion);
    this.lastFrameEdit = null;
  }
}
