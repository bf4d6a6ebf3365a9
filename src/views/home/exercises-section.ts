/**
 * The home page's list of exercises: each a link to its page (#/exercise/<id>), with the
 * lesson it belongs to. Loaded after the heading, like the lessons, in the catalog's order.
 */
import { t } from '../../i18n';
import { el } from '../../ui/el';

export function homeSection(host: HTMLElement): void {
  const w = t().home.exercises;
  const sec = el('section', 'home-section exercises-section');
  const p = el('p', undefined, w.intro);
  const slot = el('ul', 'exercises-slot');
  slot.setAttribute('aria-busy', 'true');
  sec.append(el('h2', undefined, w.heading), p, slot);
  // After the lessons, before the playground's starting points.
  const lessons = host.querySelector('.lessons-section');
  host.insertBefore(sec, lessons?.nextSibling ?? host.querySelector('h2'));
  void Promise.all([import('../../ui/exercise/exercise-list'), import('../../exercises/catalog')]).then(
    ([{ exerciseLinks }, { EXERCISES }]) => {
      for (const x of exerciseLinks(EXERCISES.map((e) => e.id))) {
        const li = el('li');
        const a = el('a', undefined, x.title);
        a.href = x.href;
        const lesson = el('a', 'exercise-lesson', t().home.exercises.lesson);
        lesson.href = `#/lesson/${encodeURIComponent(x.lesson)}`;
        const w = t().home.exercises;
        li.append(a, w.lessonOpen, lesson, w.lessonClose);
        slot.appendChild(li);
      }
      slot.removeAttribute('aria-busy');
    },
    (err: unknown) => {
      slot.textContent = t().home.exercises.failed((err as Error).message);
      slot.removeAttribute('aria-busy');
    },
  );
}
