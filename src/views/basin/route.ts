/** Registers #/basin with the app's router (picked up by src/app/routes.ts). */
import type { RouteDef } from '../view';

export const route: RouteDef = {
  name: 'basin',
  title: 'Convergence basins · Kinelab',
  nav: { label: 'Basins', href: '#/basin', order: 34 },
  match: (p) => p[0] === 'basin',
  load: () => import('./basin-route'),
};
