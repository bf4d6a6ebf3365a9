/**
 * #/handout/<id>: a whole lesson on one page to print (A4, handout.css): for every
 * step its title, narration, formula with its numbers and a still of its scene, at the
 * cursor where the lesson places it. #/handout prints every lesson, each from a new
 * sheet. The text comes at once; the stills are drawn one after another by one
 * offscreen scene (stills.ts), and the page says when it is ready to print
 * (data-state="ready" on .handout, for the tests too).
 */
import 'katex/dist/katex.min.css';
import type { View, ViewContext } from '../view';
import type { Lesson } from '../../lessons';
import { el } from '../../ui/el';
import { lessonLibrary, type LessonEntry } from '../../ui/lesson-catalog/library';
import { prepareBvh, runLessonStep } from '../../ui/lesson-catalog/run-step';
import { loadStepParts, type StepParts } from '../../ui/lesson/step-parts';
import { faultyStep, handoutStep } from './handout-step';
import { StillRenderer } from './stills';
import './handout.css';
import { t } from '../../i18n';

export function mount(ctx: ViewContext): View {
  const page = new HandoutPage(ctx);
  void page.open(ctx.route.path[1]);
  return {
    update: (route) => void page.open(route.path[1]),
    unmount: () => page.dispose(),
  };
}

class HandoutPage {
  private root: HTMLElement | null = null;
  private stills: StillRenderer | null = null;
  private generation = 0;

  constructor(private readonly ctx: ViewContext) {}

  async open(id: string | undefined): Promise<void> {
    const mine = ++this.generation;
    this.clear();
    const root = (this.root = el('div', 'handout'));
    root.dataset.state = 'drawing';
    this.ctx.root.appendChild(root);
    const lib = lessonLibrary();
    const entries = id === undefined ? lib.entries.filter((e) => e.lesson) : [lib.find(id)].filter((e) => !!e);
    root.append(this.bar(id, entries));
    if (entries.length === 0 || !entries[0].lesson) {
      document.title = t().handout.noSuchTitle;
      const box = el('div', 'error-box');
      box.setAttribute('role', 'alert');
      box.append(
        el(
          'h2',
          undefined,
          entries.length === 0 ? t().lesson.noLesson(id ?? '') : t().lesson.cannotRead(entries[0].file),
        ),
        el('p', undefined, t().lesson.theLessonsAre(lib.entries.map((e) => e.id).join(', '))),
      );
      root.append(box);
      root.dataset.state = 'ready';
      return;
    }
    document.title = entries.length === 1 ? t().handout.oneTitle(entries[0].lesson!.meta.title) : t().handout.allTitle;
    let parts: StepParts;
    try {
      parts = await loadStepParts();
    } catch (err) {
      this.ctx.toast(t().handout.cannotDraw((err as Error).message), 'error');
      return;
    }
    if (mine !== this.generation) return;
    this.stills = new StillRenderer(parts);
    const status = root.querySelector<HTMLElement>('.ho-status')!;
    let drawn = 0;
    const total = entries.reduce((n, e) => n + (e.lesson?.steps.length ?? 0), 0);
    for (const entry of entries) {
      const section = this.lessonSection(entry.lesson!);
      root.append(section);
      for (const step of entry.lesson!.steps) {
        if (mine !== this.generation) return;
        status.textContent = t().handout.drawing(String(drawn), String(total));
        try {
          if (step.state.scene?.bvh) await prepareBvh(entry.file, step.state);
        } catch (err) {
          section.append(faultyStep(entry.lesson!, step, `${entry.file}:${step.line}: ${(err as Error).message}`));
          drawn++;
          continue;
        }
        const out = runLessonStep(entry.file, step, {}, new Map());
        if (!out.ok) {
          section.append(faultyStep(entry.lesson!, step, out.message));
          drawn++;
          continue;
        }
        const s = handoutStep(entry.lesson!, step, out.state, out.run, parts);
        section.append(s.element);
        const url = await this.stills.still(out.state, out.run, out.run.cursor, step.own.highlight?.objects ?? []);
        if (mine !== this.generation) return;
        s.still.src = url;
        drawn++;
      }
    }
    status.textContent = t().handout.ready(String(total));
    this.stills.dispose();
    this.stills = null;
    root.dataset.state = 'ready';
  }

  /** The screen-only bar: what this is, print, and the way back. */
  private bar(id: string | undefined, entries: readonly (LessonEntry | undefined)[]): HTMLElement {
    const bar = el('header', 'ho-bar');
    const w = t().handout;
    const print = el('button', 'ho-print', w.print);
    print.type = 'button';
    print.title = w.printTitle;
    print.addEventListener('click', () => window.print());
    const back = el('a', undefined, id === undefined ? w.allLessons : w.backToLesson);
    back.href = id === undefined ? '#/lesson' : `#/lesson/${encodeURIComponent(id)}`;
    const all = el('a', undefined, w.everyLesson);
    all.href = '#/handout';
    bar.append(el('span', 'ho-status'), print, back);
    if (id !== undefined && entries.length > 0) bar.append(all);
    return bar;
  }

  private lessonSection(lesson: Lesson): HTMLElement {
    const section = el('section', 'ho-lesson');
    section.dataset.lesson = lesson.meta.id;
    section.append(
      el('h2', 'ho-lesson-title', `${lesson.meta.order}. ${lesson.meta.title}`),
      el('p', 'ho-summary', lesson.meta.summary),
    );
    if (lesson.meta.lecture) section.append(el('p', 'ho-lecture', t().handout.lecture(lesson.meta.lecture)));
    return section;
  }

  private clear(): void {
    this.stills?.dispose();
    this.stills = null;
    this.root?.remove();
    this.root = null;
  }

  dispose(): void {
    this.generation++;
    this.clear();
  }
}
