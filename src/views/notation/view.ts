/**
 * #/notation: two tables from src/explain/notation.ts. The symbols: the lecture's,
 * the lessons' (when they differ), what each means, its name in the code and the
 * lessons that use it (by their titles in the page's language). The corrections: where
 * the lecture prints a formula wrong, the correct form, why, and the lesson step that shows it.
 */
import 'katex/dist/katex.min.css';
import katex from 'katex';
import type { View, ViewContext } from '../view';
import { LECTURE_CORRECTIONS, NOTATION, type LessonRef } from '../../explain/notation';
import { language, t } from '../../i18n';
import { el } from '../../ui/el';
import { lessonLibrary } from '../../ui/lesson-catalog/library';
import './notation.css';

export function mount(ctx: ViewContext): View {
  const w = t().notation;
  document.title = t().app.routes.notation.title;
  const page = el('div', 'home notation');
  page.append(
    el('h1', undefined, w.heading),
    el('p', 'lead', w.lead),
    el('h2', undefined, w.symbols),
    symbolTable(),
    el('h2', undefined, w.corrections),
    correctionTable(),
  );
  ctx.root.appendChild(page);
  return { unmount: () => page.remove() };
}

function tex(source: string): HTMLElement {
  const span = el('span', 'nt-tex');
  katex.render(source, span, { throwOnError: false, strict: 'ignore', output: 'htmlAndMathml' });
  return span;
}

function cell(row: HTMLTableRowElement, ...content: (Node | string)[]): HTMLTableCellElement {
  const td = row.insertCell();
  td.append(...content);
  return td;
}

/** "Lesson › step" by their titles in the page's language (the ids when a lesson is not in the library). */
function refTitle(r: LessonRef): string {
  const lesson = lessonLibrary().find(r.lesson)?.lesson;
  const title = lesson?.meta.title ?? r.lesson;
  if (!r.step) return title;
  const step = lesson?.steps.find((s) => s.id === r.step);
  return `${title} › ${step?.title ?? r.step}`;
}

function links(refs: readonly LessonRef[]): HTMLElement {
  const span = el('span', 'nt-links');
  refs.forEach((r, i) => {
    const a = el('a', undefined, refTitle(r));
    a.href = `#/lesson/${encodeURIComponent(r.lesson)}${r.step ? `/${encodeURIComponent(r.step)}` : ''}`;
    if (i > 0) span.append(t().notation.separator);
    span.append(a);
  });
  return span;
}

function table(caption: string, heads: readonly string[]): HTMLTableElement {
  const table = el('table', 'nt-table');
  table.createCaption().textContent = caption;
  const tr = table.createTHead().insertRow();
  for (const h of heads) {
    const th = el('th', undefined, h);
    th.scope = 'col';
    tr.append(th);
  }
  table.createTBody();
  return table;
}

function symbolTable(): HTMLTableElement {
  const w = t().notation;
  const lang = language();
  const h = w.symbolHeads;
  const symbols = table(w.symbolsCaption, [h.lecture, h.lessons, h.meaning, h.code, h.see]);
  symbols.classList.add('nt-symbols');
  for (const n of NOTATION) {
    const row = symbols.tBodies[0].insertRow();
    cell(row, tex(n.lecture));
    cell(row, n.lessons === n.lecture ? el('span', 'nt-same', w.same) : tex(n.lessons));
    const meaning = cell(row, n.meaning[lang]);
    if (n.note) meaning.append(el('span', 'nt-note', n.note[lang]));
    cell(row, n.code ? el('code', undefined, n.code) : '');
    cell(row, links(n.seeIn));
  }
  return symbols;
}

function correctionTable(): HTMLTableElement {
  const w = t().notation;
  const lang = language();
  const h = w.correctionHeads;
  const corrections = table(w.correctionsCaption, [h.formula, h.printed, h.correct, h.see]);
  corrections.classList.add('nt-corrections');
  for (const c of LECTURE_CORRECTIONS) {
    const row = corrections.tBodies[0].insertRow();
    row.dataset.correction = c.id;
    const topic = cell(row, el('strong', undefined, c.topic[lang]));
    topic.append(el('span', 'nt-where', c.where[lang]));
    cell(row, c.printed === null ? el('span', 'nt-same', w.compareSlides) : tex(c.printed));
    const correct = cell(row, tex(c.correct));
    correct.append(el('span', 'nt-note', c.why[lang]));
    cell(row, links(c.seeIn));
  }
  return corrections;
}
