/**
 * The toolbar above the view: the motion's name, "Open BVH file…", the built-in
 * clips, the drop hint, the Body switch, and Undo, Redo and Export BVH.
 */
import { BUILT_IN_IDS, type BuiltInId } from '../../motion/builtins';
import type { Motion } from '../../motion/motion';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import type { ClipDocument } from './clip-document';
import { motionDisplayName } from './display-name';

export interface ToolbarActions {
  openFile(file: File): void;
  openBuiltIn(id: BuiltInId): void;
  undoRedo(d: -1 | 1): void;
  exportFile(): void;
  /** The Body box was ticked or cleared. */
  showBody(on: boolean): void;
}

export class MotionToolbar {
  readonly element = el('div', 'motion-toolbar');
  readonly exportBtn = el('button', '', t().motion.toolbar.export);
  private readonly nameLabel = el('span', 'motion-name');
  private readonly fileInput = el('input');
  private readonly builtInSel = el('select');
  private readonly undoBtn = el('button', '', t().motion.toolbar.undo);
  private readonly redoBtn = el('button', '', t().motion.toolbar.redo);
  /** Draws a body (capsules) around the skeleton; a checkbox, so Tab and Space work as anywhere. */
  readonly bodyBox = el('input');

  constructor(actions: ToolbarActions) {
    const w = t().motion.toolbar;
    const input = this.fileInput;
    input.type = 'file';
    input.accept = '.bvh,text/plain';
    input.className = 'motion-file';
    input.setAttribute('aria-label', w.openLabel);
    input.addEventListener('change', () => {
      const f = input.files?.[0];
      if (f) actions.openFile(f);
      input.value = '';
    });
    // The browser's own file control reads "Choose File · No file chosen", cut short in a
    // toolbar: a plain button opens it instead, and the input itself stays out of sight.
    const openBtn = el('button', 'motion-open', w.open);
    openBtn.type = 'button';
    openBtn.dataset.action = 'open';
    openBtn.onclick = () => input.click();
    input.tabIndex = -1;
    const open = el('span', 'motion-open-wrap');
    open.append(openBtn, input);
    const sel = this.builtInSel;
    sel.add(new Option(w.builtIn, ''));
    for (const id of BUILT_IN_IDS) sel.add(new Option(w.builtIns[id] ?? id, id));
    sel.addEventListener('change', () => {
      const id = BUILT_IN_IDS.find((b) => b === sel.value);
      if (id) actions.openBuiltIn(id);
      sel.value = '';
    });
    sel.setAttribute('aria-label', w.builtInLabel);
    this.undoBtn.onclick = () => actions.undoRedo(-1);
    this.redoBtn.onclick = () => actions.undoRedo(1);
    this.exportBtn.onclick = () => actions.exportFile();
    for (const b of [this.undoBtn, this.redoBtn, this.exportBtn]) b.type = 'button';
    this.undoBtn.dataset.action = 'undo';
    this.redoBtn.dataset.action = 'redo';
    this.exportBtn.dataset.action = 'export';
    const hint = el('span', 'muted', w.drop);
    const box = this.bodyBox;
    box.type = 'checkbox';
    box.name = 'body';
    box.addEventListener('change', () => actions.showBody(box.checked));
    const body = el('label', 'motion-body');
    body.title = w.bodyTitle;
    body.append(box, w.body);
    this.element.append(
      this.nameLabel,
      open,
      sel,
      hint,
      el('span', 'spacer'),
      body,
      this.undoBtn,
      this.redoBtn,
      this.exportBtn,
    );
  }

  showMotion(motion: Motion): void {
    const s = motion.skeleton;
    this.nameLabel.textContent = motionDisplayName(motion.name);
    const fps = (1 / motion.frameTime).toFixed(1);
    this.nameLabel.title = t().motion.toolbar.summary(
      String(s.jointCount),
      String(s.dofCount),
      String(motion.frameCount),
      fps,
    );
  }

  /** Undo and Redo say what they would take back or put back. */
  showHistory(doc: ClipDocument): void {
    this.undoBtn.disabled = !doc.canUndo;
    this.redoBtn.disabled = !doc.canRedo;
    const w = t().motion.toolbar;
    this.undoBtn.title = doc.canUndo ? w.undoTitle(doc.lastEdit ?? '') : w.nothingToUndo;
    this.redoBtn.title = doc.canRedo ? w.redoTitle(doc.nextEdit ?? '') : w.nothingToRedo;
  }
}
