/**
 * The page shell: the top bar with the navigation, and the view of the current
 * route, loaded lazily and remounted when the route changes.
 */
import { formatRoute, parseRoute, type Route } from '../ui/route';
import { findRoute, routes } from './routes';
import type { View, ViewContext } from '../views/view';
import { el } from '../ui/el';
import { renderError, toast } from '../ui/errors';
import { keepLanguageInLink, markCurrentRoute, renderTopBar, routeWords } from './top-bar';
import {
  language,
  languageOf,
  loadCatalogue,
  rememberLanguage,
  t,
  useLanguage,
  LANGUAGE_KEY,
  type Language,
} from '../i18n';

export function startApp(root: HTMLElement): void {
  root.textContent = '';
  const bar = el('header', 'topbar');
  const main = el('main', 'view');
  root.append(bar, main);
  const switchLanguage = (next: Language) => {
    if (next === language()) return;
    // The view writes what its link lacks (a playing cursor) now, as the reader clicked, before it goes.
    current?.view.persist?.();
    loadCatalogue(next).then(
      () => {
        useLanguage(next);
        rememberLanguage(next);
        keepLanguageInLink(next);
        renderTopBar(bar, switchLanguage);
        void show(true);
      },
      (err: unknown) => toast(t().app.languageFailed((err as Error).message), 'error'),
    );
  };
  renderTopBar(bar, switchLanguage);
  // Another window of Kinelab switched (the presenter's window beside the lecture's): follow it.
  window.addEventListener('storage', (e) => {
    const next = e.key === LANGUAGE_KEY ? languageOf(e.newValue) : undefined;
    if (next) switchLanguage(next);
  });

  let current: { name: string; view: View } | null = null;
  let generation = 0;

  const ctxFor = (route: Route): ViewContext => ({
    root: main,
    route,
    navigate: (hash) => {
      location.hash = hash;
    },
    replaceQuery: (query) => {
      const path = location.hash.replace(/^#/, '').split('?')[0] || '/';
      const qs = query.toString().replace(/%(2C|2F|3A|3B|40)/gi, (c) => decodeURIComponent(c));
      history.replaceState(history.state, '', `${location.pathname}${location.search}#${path}${qs ? '?' + qs : ''}`);
    },
    toast,
  });

  /** Shows the route of the link; `remount` mounts it again even when it is the view shown (a new language). */
  async function show(remount = false): Promise<void> {
    if (openBvhInMotion()) return;
    const route = parseRoute(location.hash, location.search);
    const def = findRoute(route.path);
    markCurrentRoute(bar, def?.name);
    if (!remount && current && def && current.name === def.name && current.view.update) {
      current.view.update(route);
      return;
    }
    const mine = ++generation;
    current?.view.unmount();
    current = null;
    main.textContent = '';
    if (!def) {
      document.title = t().app.notFoundTitle;
      renderNotFound(main, route);
      return;
    }
    document.title = routeWords(def.name)?.title ?? def.title;
    try {
      const mod = await def.load();
      if (mine !== generation) return;
      const view = await mod.mount(ctxFor(route));
      if (mine !== generation) {
        view.unmount();
        return;
      }
      current = { name: def.name, view };
    } catch (err) {
      if (mine !== generation) return;
      main.textContent = '';
      renderError(main, t().app.viewFailed(routeWords(def.name)?.label ?? def.name), err);
    }
  }

  /**
   * `?bvh=URL` on any route opens that file in the motion view. The link is
   * rewritten, without a new history entry, to `#/motion?bvh=URL`: the parameter moves
   * from before the hash into the motion route's own query, so that it does not send
   * every later route back to the motion view. Returns whether it navigated (the
   * resulting hashchange shows the motion view).
   */
  function openBvhInMotion(): boolean {
    const search = new URLSearchParams(location.search);
    const route = parseRoute(location.hash, location.search);
    const bvh = route.query.get('bvh');
    if (!bvh) return false;
    const motion = routes.find((r) => r.name === 'motion');
    const def = findRoute(route.path);
    const fromSearch = search.has('bvh');
    if (def === motion && !fromSearch) return false;
    if (!motion) {
      toast(t().app.noMotionView(bvh), 'error');
      return false;
    }
    search.delete('bvh');
    const query = def === motion ? new URLSearchParams(route.query) : new URLSearchParams();
    query.delete('bvh');
    query.set('bvh', bvh);
    const qs = search.toString();
    const hash = formatRoute(['motion'], query);
    history.replaceState(history.state, '', `${location.pathname}${qs ? '?' + qs : ''}${hash}`);
    if (def !== motion) toast(t().app.openedInMotion(fileName(bvh)));
    // replaceState fires no hashchange: show the motion view now.
    void show();
    return true;
  }

  window.addEventListener('hashchange', () => void show());
  void show();
}

/** The last path segment of a URL, for messages ("walk.bvh"). */
function fileName(url: string): string {
  const clean = url.split(/[?#]/)[0];
  const last = clean.slice(clean.lastIndexOf('/') + 1);
  try {
    return decodeURIComponent(last) || url;
  } catch {
    return last || url;
  }
}

function renderNotFound(host: HTMLElement, route: Route): void {
  const box = el('div', 'home');
  const lead = el('p', 'lead', t().app.noView(route.path.join('/')));
  const ul = el('ul');
  for (const r of routes.filter((x) => x.nav)) {
    const a = el('a', undefined, `${routeWords(r.name)?.label ?? r.nav!.label} (${r.nav!.href})`);
    a.href = r.nav!.href;
    ul.appendChild(el('li')).appendChild(a);
  }
  box.append(el('h1', undefined, t().app.notFound), lead, ul);
  host.appendChild(box);
}
