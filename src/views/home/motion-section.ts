/** The motion view's entry on the home page. */
import { t } from '../../i18n';
import { el } from '../../ui/el';

export function homeSection(host: HTMLElement): void {
  const w = t().home.motion;
  const sec = el('section', 'home-section');
  const open = el('a', undefined, w.open);
  open.href = '#/motion';
  const p = el('p', undefined, `${w.text} `);
  p.append(open, w.after);
  sec.append(el('h2', undefined, w.heading), p);
  host.appendChild(sec);
}
