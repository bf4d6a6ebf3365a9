/**
 * The route table. Built-in routes are listed here; feature folders add theirs by
 * exporting `route` from `src/ui/<feature>/route.ts` (the lesson view of #7, the
 * race of #6, the motion view of #5), so none of them has to edit this file.
 */
import type { RouteDef } from './view';

const builtIn: RouteDef[] = [
  {
    name: 'home', title: 'Kinelab', nav: { label: 'Home', href: '#/', order: 0 },
    match: (p) => p.length === 0 || (p.length === 1 && p[0] === 'home'),
    load: () => import('./views/home'),
  },
  {
    name: 'playground', title: 'Playground · Kinelab', nav: { label: 'Playground', href: '#/playground', order: 10 },
    match: (p) => p[0] === 'playground',
    load: () => import('./views/playground'),
  },
];

const discovered = import.meta.glob<{ route?: RouteDef }>('../ui/*/route.ts', { eager: true });

export const routes: RouteDef[] = [
  ...builtIn,
  ...Object.values(discovered).flatMap((m) => (m.route ? [m.route] : [])),
];

export function findRoute(path: readonly string[]): RouteDef | undefined {
  return routes.find((r) => r.match(path));
}
