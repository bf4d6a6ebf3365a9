/** #/playground?…: a chain, a target and a solver; the view's state is the query (url-state.ts). */
import type { RouteDef } from '../view';

export const route: RouteDef = {
  name: 'playground',
  title: 'Playground · Kinelab',
  nav: { label: 'Playground', href: '#/playground', order: 10 },
  match: (p) => p[0] === 'playground',
  load: () => import('./view'),
};
