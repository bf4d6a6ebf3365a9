/**
 * The top bar: the brand, the navigation, the language switch and "Copy link". It is
 * rendered again in the new language when the language changes.
 */
import { el } from '../ui/el';
import { toast } from '../ui/errors';
import { routes } from './routes';
import { language, t, LANGUAGES, LANGUAGE_NAMES, htmlLang, type Language } from '../i18n';

/** A route's name in the top bar, in the current language (the route's own label for a route the catalogue lacks). */
export function routeWords(name: string): { label: string; title: string } | undefined {
  return (t().app.routes as Record<string, { label: string; title: string } | undefined>)[name];
}

export function renderTopBar(bar: HTMLElement, onLanguage: (language: Language) => void): void {
  const words = t().app;
  bar.textContent = '';
  const brand = el('a', 'brand');
  brand.href = '#/';
  const logo = el('img');
  logo.src = './favicon.svg';
  logo.alt = '';
  brand.append(logo, 'Kinelab');
  const nav = el('nav');
  nav.setAttribute('aria-label', words.views);
  for (const r of routes.filter((x) => x.nav).sort((a, b) => a.nav!.order - b.nav!.order)) {
    const a = el('a', undefined, routeWords(r.name)?.label ?? r.nav!.label);
    a.href = r.nav!.href;
    a.dataset.route = r.name;
    nav.appendChild(a);
  }
  bar.append(brand, nav, el('div', 'spacer'), languageSwitch(onLanguage), copyLinkButton());
}

/** One button per language, each written in its own language, the current one pressed. */
function languageSwitch(onLanguage: (language: Language) => void): HTMLElement {
  const group = el('div', 'lang-switch');
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t().app.language);
  group.title = t().app.languageTitle;
  for (const l of LANGUAGES) {
    const b = el('button', undefined, LANGUAGE_NAMES[l]);
    b.type = 'button';
    b.lang = htmlLang(l);
    b.dataset.lang = l;
    b.setAttribute('aria-pressed', String(l === language()));
    b.addEventListener('click', () => onLanguage(l));
    group.appendChild(b);
  }
  return group;
}

function copyLinkButton(): HTMLElement {
  const words = t().app;
  const copy = el('button', undefined, words.copyLink);
  copy.type = 'button';
  copy.title = words.copyLinkTitle;
  copy.addEventListener('click', () => {
    const url = location.href;
    navigator.clipboard?.writeText(url).then(
      () => toast(t().app.linkCopied),
      () => toast(url),
    );
  });
  return copy;
}

/** Marks the navigation link of the route shown. */
export function markCurrentRoute(bar: HTMLElement, name: string | undefined): void {
  for (const a of bar.querySelectorAll<HTMLElement>('nav a')) {
    if (name && a.dataset.route === name) a.setAttribute('aria-current', 'page');
    else a.removeAttribute('aria-current');
  }
}

/** Writes `?lang=` into the page's own query (before the hash), which every route keeps, without a new history entry. */
export function keepLanguageInLink(language: Language): void {
  const search = new URLSearchParams(location.search);
  search.set('lang', language);
  let hash = location.hash;
  // A lang inside the hash's query would win over the page's: it goes too.
  const q = hash.indexOf('?');
  if (q >= 0) {
    const hq = new URLSearchParams(hash.slice(q + 1));
    if (hq.has('lang')) {
      hq.delete('lang');
      const rest = hq.toString();
      hash = hash.slice(0, q) + (rest ? '?' + rest : '');
    }
  }
  history.replaceState(history.state, '', `${location.pathname}?${search.toString()}${hash}`);
}
