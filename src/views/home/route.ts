/** #/ (and #/home): what Kinelab is, and ways in. Picked up by src/app/routes.ts. */
import type { RouteDef } from '../view';

export const route: RouteDef = {
  name: 'home',
  title: 'Kinelab',
  nav: { label: 'Home', href: '#/', order: 0 },
  match: (p) => p.length === 0 || (p.length === 1 && p[0] === 'home'),
  load: () => import('./view'),
};
