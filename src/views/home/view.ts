/**
 * The home page: what Kinelab is, and ways in, with a section for the lessons and
 * one for the motion view (lessons-section.ts, motion-section.ts).
 */
import type { View, ViewContext } from '../view';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { homeSection as lessonsSection } from './lessons-section';
import { homeSection as motionSection } from './motion-section';
import { homeSection as exercisesSection } from './exercises-section';

/** The starting points: a link each, its words looked up by key when the page renders. */
const starts = [
  { key: 'arm', href: '#/playground?chain=arm3&solver=lm&target=1.2,1,0' },
  { key: 'fk', href: '#/playground?chain=arm3&mode=fk&show=frames,hinges,labels' },
  { key: 'ccd', href: '#/playground?chain=arm3&solver=ccd&target=-0.6,1.4,0&g=event' },
  { key: 'gd', href: '#/playground?chain=arm2&solver=gd&target=0.4,1.3,0' },
  {
    key: 'gn',
    href:
      '#/playground?chain=arm2&solver=gn&target=1.79,0.05,0&theta0=0.5,0.5' +
      '&show=hinges,jacobian,residual,ghost,ellipsoid,labels&t=0',
  },
  {
    key: 'workspace',
    href: '#/playground?chain=arm4&solver=lm&show=workspace,hinges,residual,labels&target=0.3,0.2,0',
  },
  { key: 'chain20', href: '#/playground?chain=chain20&solver=lm' },
] as const;

const sections: readonly ((host: HTMLElement) => void)[] = [lessonsSection, exercisesSection, motionSection];

export function mount(ctx: ViewContext): View {
  const w = t().home;
  const page = el('div', 'home');
  const lead = el('p', 'lead', w.lead);
  const cards = el('div', 'cards');
  for (const s of starts) {
    const a = el('a', 'card');
    a.href = s.href;
    a.append(el('h2', undefined, w.starts[s.key].title), el('p', undefined, w.starts[s.key].text));
    cards.appendChild(a);
  }
  page.append(el('h1', undefined, 'Kinelab'), lead, el('h2', undefined, w.startHere), cards);
  for (const section of sections) section(page);
  ctx.root.appendChild(page);
  return { unmount: () => page.remove() };
}
