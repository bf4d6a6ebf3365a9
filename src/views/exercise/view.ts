/**
 * #/exercise/<id>: the statement (Markdown and KaTeX, as the lessons render it), the hints one
 * at a time, the editor (CodeMirror, loaded with this page only), "Check", the result in a
 * role=status region and, for exercises with a chain, the student's chain as a ghost over the
 * reference. The code is kept in localStorage; it can be reset to the starter, downloaded and
 * uploaded. #/exercise alone lists the exercises.
 */
import 'katex/dist/katex.min.css';
import './exercise.css';
import type { View, ViewContext } from '../view';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { renderNarration } from '../../ui/lesson/narration';
import { lessonLibrary } from '../../ui/lesson-catalog/library';
import { exerciseHref, exerciseWords, pageExercise, pageExercises, type PageExercise } from '../../ui/exercise/library';
import { frameSandbox, type FrameSandbox } from '../../ui/exercise/frame-sandbox';
import type { CodeEditor } from '../../ui/exercise/code-editor';
import type { GhostChainView } from '../../scene/ghost-chain-view';
import { drawCases } from '../../exercises/grade';
import { checkSubmission } from './check';
import { renderError, renderGrade, renderRunning } from './result';
import { forgetCode, loadCode, saveCode } from './code-store';
import { failureSentence } from './failure-words';

function listPage(root: HTMLElement): void {
  const page = el('div', 'exercise-page exercise-list');
  const w = t().exercise;
  const list = el('ul', 'ex-list');
  for (const e of pageExercises()) {
    const li = el('li');
    const a = el('a', undefined, exerciseWords(e)?.title ?? e.def.id);
    a.href = exerciseHref(e.def.id);
    li.append(a, el('code', 'ex-list-id', e.def.id));
    list.appendChild(li);
  }
  page.append(el('h1', undefined, w.list.heading), el('p', undefined, w.list.intro), list);
  root.appendChild(page);
}

function button(text: string, cls: string): HTMLButtonElement {
  const b = el('button', cls, text);
  b.type = 'button';
  return b;
}

class ExercisePage {
  readonly page = el('div', 'exercise-page');
  private editor: CodeEditor | undefined;
  private ghost: GhostChainView | undefined;
  private disposed = false;
  private readonly sandbox: FrameSandbox;
  private readonly status = el('div', 'ex-result');
  private readonly sceneBox = el('section', 'ex-scene');
  private readonly check = button(t().exercise.check, 'ex-check');

  constructor(
    private readonly ctx: ViewContext,
    private readonly ex: PageExercise,
  ) {
    const content = ex.content;
    const w = t().exercise;
    const title = exerciseWords(ex)?.title ?? ex.def.id;
    document.title = `${title} · Kinelab`;
    const header = el('header', 'ex-header');
    const crumbs = el('p', 'ex-crumbs');
    const all = el('a', undefined, w.crumbsAll);
    all.href = '#/exercise';
    crumbs.append(all);
    if (content) {
      // The lesson by its title in the page's language (its id when the library has no such lesson).
      const lessonTitle = lessonLibrary().find(content.lesson)?.lesson?.meta.title ?? content.lesson;
      const lesson = el('a', 'ex-lesson-link', w.lessonLink(lessonTitle));
      lesson.href = `#/lesson/${encodeURIComponent(content.lesson)}`;
      crumbs.append(w.fromLesson, lesson);
    }
    header.append(crumbs, el('h1', undefined, title));
    const columns = el('div', 'ex-columns');
    columns.append(this.statement(), this.work());
    this.page.append(header, columns);
    ctx.root.appendChild(this.page);
    this.sandbox = frameSandbox(this.page);
    void this.loadEditor();
  }

  private statement(): HTMLElement {
    const sec = el('section', 'ex-statement');
    const w = t().exercise;
    const words = exerciseWords(this.ex);
    const text = el('div', 'ex-text');
    if (words) text.innerHTML = renderNarration(words.statement);
    else for (const f of this.ex.faults) text.appendChild(el('p', 'ex-fault', f));
    sec.appendChild(text);
    this.sceneBox.hidden = true;
    const hints = words?.hints ?? [];
    if (hints.length) {
      const list = el('ol', 'ex-hints');
      list.setAttribute('aria-label', w.hints);
      const more = button('', 'ex-hint-button');
      const label = () => {
        const shown = list.childElementCount;
        more.textContent = shown < hints.length ? w.showHint(String(shown + 1), String(hints.length)) : w.noMoreHints;
        more.disabled = shown >= hints.length;
      };
      more.addEventListener('click', () => {
        const k = list.childElementCount;
        if (k >= hints.length) return;
        const li = el('li', 'ex-hint');
        li.innerHTML = renderNarration(hints[k]);
        li.tabIndex = -1;
        list.appendChild(li);
        label();
        li.focus();
      });
      label();
      sec.append(el('h2', undefined, w.hints), list, more);
    }
    sec.append(this.sceneBox);
    return sec;
  }

  private work(): HTMLElement {
    const w = t().exercise;
    const sec = el('section', 'ex-work');
    const bar = el('div', 'ex-toolbar');
    bar.setAttribute('role', 'toolbar');
    bar.setAttribute('aria-label', w.toolbar);
    const reset = button(w.reset, 'ex-reset');
    const download = button(w.download, 'ex-download');
    const upload = button(w.upload, 'ex-upload');
    const file = el('input', 'ex-file');
    file.type = 'file';
    file.accept = '.js,.mjs,text/javascript';
    file.hidden = true;
    file.setAttribute('aria-label', w.uploadLabel);
    this.check.disabled = true;
    this.check.addEventListener('click', () => void this.runCheck());
    reset.addEventListener('click', () => {
      if (!this.editor) return;
      this.editor.setText(this.ex.starter);
      forgetCode(this.ex.def.id);
      this.ctx.toast(w.resetDone);
    });
    download.addEventListener('click', () => this.download());
    upload.addEventListener('click', () => file.click());
    file.addEventListener('change', () => {
      const f = file.files?.[0];
      file.value = '';
      if (!f) return;
      f.text().then(
        (t) => this.editor?.setText(t),
        (err: unknown) => this.ctx.toast(w.unreadable(f.name, (err as Error).message), 'error'),
      );
    });
    bar.append(this.check, reset, download, upload, file);
    const editorBox = el('div', 'ex-editor');
    editorBox.setAttribute('aria-busy', 'true');
    editorBox.textContent = w.loadingEditor;
    this.status.setAttribute('role', 'status');
    this.status.setAttribute('aria-live', 'polite');
    this.status.dataset.state = 'idle';
    this.status.appendChild(el('p', 'ex-summary', w.pressCheck));
    sec.append(bar, el('p', 'ex-keys', w.keys), editorBox, this.status);
    return sec;
  }

  private async loadEditor(): Promise<void> {
    const box = this.page.querySelector<HTMLElement>('.ex-editor')!;
    try {
      const { createCodeEditor } = await import('../../ui/exercise/code-editor');
      if (this.disposed) return;
      box.textContent = '';
      const id = this.ex.def.id;
      const label = t().exercise.editorLabel(id);
      this.editor = createCodeEditor(box, loadCode(id) ?? this.ex.starter, label, (text) => {
        saveCode(id, text);
        this.editor?.clearErrors();
      });
      this.editor.view.dom.addEventListener('keydown', (e) => {
        if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) {
          e.preventDefault();
          void this.runCheck();
        }
      });
      box.removeAttribute('aria-busy');
      this.check.disabled = false;
    } catch (err) {
      box.textContent = t().exercise.editorFailed((err as Error).message);
    }
  }

  private download(): void {
    if (!this.editor) return;
    const url = URL.createObjectURL(new Blob([this.editor.text()], { type: 'text/javascript' }));
    const a = el('a');
    a.href = url;
    a.download = `${this.ex.def.id}.js`;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  }

  private async runCheck(): Promise<void> {
    if (!this.editor || this.check.disabled) return;
    this.check.disabled = true;
    this.editor.clearErrors();
    try {
      renderRunning(this.status, drawCases(this.ex.def, this.ex.data).length);
      const result = await checkSubmission(this.ex, this.editor.text(), this.sandbox);
      if (this.disposed) return;
      renderGrade(this.status, result.grade);
      const first = result.grade.first;
      if (first?.line) this.editor.showError(first.line, first.column ?? 0, failureSentence(first));
      await this.draw(result.drawn);
    } catch (err) {
      renderError(this.status, (err as Error).message);
    } finally {
      this.check.disabled = false;
    }
  }

  private async draw(drawn: Awaited<ReturnType<typeof checkSubmission>>['drawn']): Promise<void> {
    if (!drawn || !drawn.reference) {
      this.sceneBox.hidden = true;
      return;
    }
    this.sceneBox.hidden = false;
    if (!this.ghost) {
      const { GhostChainView } = await import('../../scene/ghost-chain-view');
      if (this.disposed) return;
      const caption = el('p', 'ex-scene-caption');
      const canvasBox = el('div', 'ex-scene-canvas');
      this.sceneBox.append(caption, canvasBox);
      this.ghost = new GhostChainView(canvasBox);
    }
    const caption = this.sceneBox.querySelector('.ex-scene-caption')!;
    const w = t().exercise.scene;
    const legend = [el('span', 'ex-key ex-key-reference', w.reference), el('span', 'ex-key ex-key-ghost', w.yours)];
    caption.replaceChildren(
      w.caseLabel(t().exercise.caseName(drawn.name)),
      legend[0],
      drawn.submitted ? w.and : w.noChain,
      ...(drawn.submitted ? [legend[1], w.asGhost] : []),
    );
    this.ghost.show(drawn.reference, drawn.submitted);
  }

  unmount(): void {
    this.disposed = true;
    this.editor?.destroy();
    this.ghost?.dispose();
    this.sandbox.dispose();
    this.page.remove();
  }
}

export function mount(ctx: ViewContext): View {
  const id = ctx.route.path[1];
  if (id === undefined) {
    listPage(ctx.root);
    return { unmount: () => ctx.root.replaceChildren() };
  }
  const ex = pageExercise(id);
  if (!ex) {
    const page = el('div', 'exercise-page');
    page.append(
      el('h1', undefined, t().exercise.notFound),
      el(
        'p',
        undefined,
        t().exercise.noSuch(
          id,
          pageExercises()
            .map((e) => e.def.id)
            .join(', '),
        ),
      ),
    );
    ctx.root.appendChild(page);
    return { unmount: () => page.remove() };
  }
  const page = new ExercisePage(ctx, ex);
  return { unmount: () => page.unmount() };
}
