/**
 * Hash routes, readable and stable because instructors put them in slides:
 *   #/                       home
 *   #/playground?…           a chain, a target, a solver (the view state is the query)
 *   #/lesson/<id>/<step>     a lesson step
 *   #/motion, #/race, #/theta-space, #/basin   the other views (each route folder says its query)
 * A `?bvh=URL` before the hash (or in the hash's query) is kept on every route.
 */
export interface Route {
  /** Path segments after "#/", decoded: "#/lesson/ccd/3" → ["lesson", "ccd", "3"]. */
  readonly path: readonly string[];
  /** The hash's query merged over the page's own query (the hash wins). */
  readonly query: URLSearchParams;
}

export function parseRoute(hash: string, search = ''): Route {
  const h = hash.replace(/^#/, '');
  const q = h.indexOf('?');
  const pathPart = q >= 0 ? h.slice(0, q) : h;
  const query = new URLSearchParams(search);
  if (q >= 0) for (const [k, v] of new URLSearchParams(h.slice(q + 1))) query.set(k, v);
  const path = pathPart
    .split('/')
    .filter((s) => s.length > 0)
    .map((s) => {
      try {
        return decodeURIComponent(s);
      } catch {
        return s;
      }
    });
  return { path, query };
}

/**
 * "#/a/b?x=1". Commas and slashes stay readable in the query (URLSearchParams would
 * escape them, which makes a target "1.2,0.8,0" unreadable in a slide).
 */
export function formatRoute(path: readonly string[], query?: URLSearchParams): string {
  const p = '#/' + path.map((s) => encodeURIComponent(s)).join('/');
  const qs = query ? query.toString().replace(/%2C/gi, ',').replace(/%2F/gi, '/') : '';
  return qs ? `${p}?${qs}` : p;
}
