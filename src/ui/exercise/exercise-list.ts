/**
 * The exercises' titles and lessons, for the links to them (the home page, a lesson's header):
 * only each lessons/exercises/<id>/exercise.md (and its translations' titles, exercise.<lang>.md)
 * is bundled here, not the code, the data or the grader, so that a page that only links to the
 * exercises stays small.
 */
import './zod-jitless';
import { parseExerciseText } from '../../exercises/content';
import { language, t, type Language } from '../../i18n';
import { readExerciseWords } from '../../exercises/content';

const texts = import.meta.glob<string>('/lessons/exercises/*/exercise.md', {
  query: '?raw',
  import: 'default',
  eager: true,
});
const translatedTexts = import.meta.glob<string>('/lessons/exercises/*/exercise.*.md', {
  query: '?raw',
  import: 'default',
  eager: true,
});

export interface ExerciseLink {
  readonly id: string;
  /** The title in the page's language (the English one when the exercise has no translation). */
  readonly title: string;
  /** The lesson it belongs to (its id). */
  readonly lesson: string;
  readonly href: string;
}

interface Entry {
  readonly id: string;
  readonly lesson: string;
  readonly titles: Readonly<Partial<Record<Language, string>>>;
}

let cache: Entry[] | undefined;

/** Each translated title by language, read from /lessons/exercises/<id>/exercise.<lang>.md. */
function translatedTitles(folder: string): Partial<Record<Language, string>> {
  const titles: Partial<Record<Language, string>> = {};
  for (const [path, text] of Object.entries(translatedTexts)) {
    const m = /^\/lessons\/exercises\/([^/]+)\/exercise\.([a-z]+)\.md$/.exec(path);
    if (!m || m[1] !== folder) continue;
    try {
      titles[m[2] as Language] = readExerciseWords(text, path.slice(1)).title;
    } catch {
      // A broken translation: the English title stands (lesson check names the fault).
    }
  }
  return titles;
}

function entries(): Entry[] {
  cache ??= Object.entries(texts).flatMap(([path, text]) => {
    const c = parseExerciseText(text).content;
    if (!c) return [];
    const folder = path.split('/').at(-2) ?? c.id;
    return [{ id: c.id, lesson: c.lesson, titles: { ...translatedTitles(folder), en: c.title } }];
  });
  return cache;
}

/** Every exercise whose exercise.md parses, in the order of `order` (ids first listed there, then by id). */
export function exerciseLinks(order: readonly string[] = []): readonly ExerciseLink[] {
  const lang = language();
  const rank = (id: string) => {
    const k = order.indexOf(id);
    return k < 0 ? order.length : k;
  };
  return entries()
    .map((e) => ({
      id: e.id,
      title: e.titles[lang] ?? e.titles.en ?? e.id,
      lesson: e.lesson,
      href: `#/exercise/${encodeURIComponent(e.id)}`,
    }))
    .sort((a, b) => rank(a.id) - rank(b.id) || (a.id < b.id ? -1 : 1));
}

/** The exercises of one lesson (by its id). */
export function exerciseLinksOfLesson(lessonId: string, order: readonly string[] = []): readonly ExerciseLink[] {
  return exerciseLinks(order).filter((e) => e.lesson === lessonId);
}

/**
 * "Exercise" links to a lesson's exercises, for its header; null when it has none.
 * The links are plain anchors, so they are in the tab order and open the exercise's page.
 */
export function lessonExerciseLinks(lessonId: string): HTMLElement | null {
  const links = exerciseLinksOfLesson(lessonId);
  if (links.length === 0) return null;
  const w = t().exercise.links;
  const nav = document.createElement('nav');
  nav.className = 'lesson-exercises';
  nav.setAttribute('aria-label', w.ofLesson);
  links.forEach((x, k) => {
    const a = document.createElement('a');
    a.href = x.href;
    // Short, so that the lesson's header keeps to one line; the full title is its accessible name.
    a.textContent = links.length > 1 ? w.numbered(String(k + 1)) : w.one;
    a.title = w.titled(x.title);
    a.setAttribute('aria-label', a.title);
    if (k > 0) nav.append(' · ');
    nav.appendChild(a);
  });
  return nav;
}
