/** The motion view's entry on the home page. */
import { el } from '../../ui/el';

export function homeSection(host: HTMLElement): void {
  const sec = el('section', 'home-section');
  const p = el('p');
  p.innerHTML =
    'A character walking, made by Kinelab itself: play it, open your own BVH file, drag a hand with IK while the feet stay pinned, and export the result. <a href="#/motion">Open the motion view</a>.';
  sec.append(el('h2', undefined, 'Motion'), p);
  host.appendChild(sec);
}
