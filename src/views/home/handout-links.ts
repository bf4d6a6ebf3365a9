/**
 * The home page's lesson list with a "Handout" link under each lesson (its printable
 * page, #/handout/<id>), one for every lesson (#/handout) and one to the notation (#/notation).
 */
import { t } from '../../i18n';
import { el } from '../../ui/el';

export function addHandoutLinks(list: HTMLElement): void {
  const w = t().home.lessons;
  for (const card of list.querySelectorAll<HTMLAnchorElement>('a.lesson-card[data-lesson]')) {
    const a = el('a', 'handout-link', w.handout);
    a.href = `#/handout/${encodeURIComponent(card.dataset.lesson!)}`;
    a.title = w.handoutTitle;
    a.style.cssText = 'display:inline-block;font-size:0.85rem;margin:0.2rem 0 0 0.4rem';
    // The card fills its grid cell: the cell becomes a column so that the link sits under the card, not in the gap.
    const cell = card.parentElement;
    if (cell) cell.style.cssText = 'display:flex;flex-direction:column';
    card.style.cssText = 'flex:1;height:auto';
    card.after(a);
  }
  const all = el('p', 'handout-all');
  const a = el('a', undefined, w.handoutAll);
  a.href = '#/handout';
  const notation = el('a', undefined, w.notation);
  notation.href = '#/notation';
  all.append(a, ' · ', notation);
  list.after(all);
}
