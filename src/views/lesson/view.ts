/**
 * #/lesson/<id>/<step>: a lesson step (lesson-view.ts), the list of lessons, the
 * presenter's own window (?notes, without any 3D) or a lesson's faults. The same
 * lesson view serves presenter mode (?present) and embed mode (?embed); its keys are
 * in keys.ts. A lesson that fails to parse shows its faults as file:line: field:
 * message; the other lessons keep working.
 */
import 'katex/dist/katex.min.css';
import type { View, ViewContext } from '../view';
import type { Route } from '../../ui/route';
import { findStep, type StepRun } from '../../lessons';
import { liveValuesAt } from '../../ui/lesson/narration';
import { NotesView } from '../../ui/presenter/notes-view';
import { renderLessonCatalog } from '../../ui/lesson-catalog/catalog';
import { issueLines, lessonLibrary, LESSONS_UPDATED } from '../../ui/lesson-catalog/library';
import { lessonHash, readLessonLink } from '../../ui/lesson-catalog/link';
import { runLessonStep } from '../../ui/lesson-catalog/run-step';
import { LessonView } from './lesson-view';
import './lesson-view.css';
import { el } from '../../ui/el';
import { t } from '../../i18n';

export function mount(ctx: ViewContext): View {
  const page = new LessonPage(ctx);
  page.open(ctx.route);
  const onUpdate = () => page.reload();
  window.addEventListener(LESSONS_UPDATED, onUpdate);
  return {
    update: (route) => page.open(route),
    persist: () => page.persist(),
    unmount() {
      window.removeEventListener(LESSONS_UPDATED, onUpdate);
      page.dispose();
    },
  };
}

/** Whatever is on screen for the current route: a lesson, the list, the notes window or an error. */
class LessonPage {
  private route: Route | null = null;
  private lessonView: LessonView | null = null;
  private notes: NotesView | null = null;
  private other: HTMLElement | null = null;
  private readonly notesCache = new Map<string, StepRun>();

  constructor(private readonly ctx: ViewContext) {}

  open(route: Route): void {
    this.route = route;
    const link = readLessonLink(route);
    const w = t().lesson;
    for (const p of link.problems) this.ctx.toast(w.linkProblem(p), 'error');
    const lib = lessonLibrary();
    const entry = link.lesson === undefined ? undefined : lib.find(link.lesson);
    if (link.lesson === undefined || !entry || !entry.lesson) {
      this.clear();
      this.other = el('div', 'home lv-index');
      this.ctx.root.appendChild(this.other);
      if (link.lesson === undefined) {
        document.title = t().app.routes.lesson.title;
        this.other.append(el('h1', undefined, w.heading));
        this.other.append(el('p', 'lead', w.lead));
        renderLessonCatalog(this.other);
      } else if (!entry) {
        document.title = w.noSuchLessonTitle;
        renderFault(this.other, w.noLesson(link.lesson), [w.theLessonsAre(lib.entries.map((e) => e.id).join(', '))]);
      } else {
        document.title = w.fileTitle(entry.file);
        renderFault(this.other, w.cannotRead(entry.file), issueLines(entry));
      }
      return;
    }
    const lesson = entry.lesson;
    const index = link.step === undefined ? 0 : findStep(lesson, link.step);
    if (link.mode === 'notes') {
      this.lessonView?.dispose();
      this.lessonView = null;
      this.removeOther();
      const step = Math.max(0, index) + 1;
      if (this.notes) this.notes.setStep(lesson, step);
      else {
        this.notes = new NotesView(this.ctx.root, lesson, step, {
          show: (s) =>
            history.replaceState(
              history.state,
              '',
              `${location.pathname}${location.search}${lessonHash(lesson.meta.id, s, 'notes')}`,
            ),
          valuesAt: (s) => {
            const out = runLessonStep(entry.file, lesson.steps[s - 1], {}, this.notesCache);
            return out.ok ? liveValuesAt(out.run.trace, out.run.cursor) : undefined;
          },
        });
      }
      document.title = w.presenterTitle(lesson.meta.title);
      return;
    }
    this.notes?.dispose();
    this.notes = null;
    this.removeOther();
    if (this.lessonView && !this.lessonView.accepts(entry, link)) {
      this.lessonView.dispose();
      this.lessonView = null;
    }
    this.lessonView ??= new LessonView(this.ctx, entry, link);
    this.lessonView.show(index, link.step, link.overrides);
  }

  /** The step and the cursor on screen go into the link, which the view is mounted from again. */
  persist(): void {
    this.lessonView?.persist();
  }

  /** The lesson files changed (dev server): the same link, re-read. */
  reload(): void {
    this.lessonView?.dispose();
    this.lessonView = null;
    if (this.route) this.open(this.route);
  }

  private removeOther(): void {
    this.other?.remove();
    this.other = null;
  }

  private clear(): void {
    this.lessonView?.dispose();
    this.lessonView = null;
    this.notes?.dispose();
    this.notes = null;
    this.removeOther();
  }

  dispose(): void {
    this.clear();
  }
}

function renderFault(host: HTMLElement, title: string, lines: readonly string[]): void {
  const box = el('div', 'error-box lv-fault');
  box.setAttribute('role', 'alert');
  box.append(el('h2', undefined, title));
  const pre = el('pre');
  pre.textContent = lines.join('\n');
  box.append(pre);
  const w = t().lesson;
  const p = el('p', undefined, `${w.otherLessonsWork} `);
  const all = el('a', undefined, w.allLessons);
  all.href = '#/lesson';
  const home = el('a', undefined, w.home);
  home.href = '#/';
  p.append(all, ' · ', home);
  box.append(p);
  host.appendChild(box);
}
