/**
 * The home page's lesson list. The heading is drawn at once; the list itself (which
 * parses every lesson) is loaded after it, so the home page's first JavaScript stays small.
 */
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { addHandoutLinks } from './handout-links';

export function homeSection(host: HTMLElement): void {
  const w = t().home.lessons;
  const sec = el('section', 'home-section lessons-section');
  const p = el('p', undefined, w.intro);
  const slot = el('div', 'lessons-slot');
  slot.setAttribute('aria-busy', 'true');
  sec.append(el('h2', undefined, w.heading), p, slot);
  // Lessons go first, before the playground's starting points.
  const cards = host.querySelector('h2');
  host.insertBefore(sec, cards ?? null);
  void import('../../ui/lesson-catalog/catalog').then(
    ({ renderLessonCatalog }) => {
      addHandoutLinks(renderLessonCatalog(slot));
      slot.removeAttribute('aria-busy');
    },
    (err: unknown) => {
      slot.textContent = t().home.lessons.failed((err as Error).message);
      slot.removeAttribute('aria-busy');
    },
  );
}
