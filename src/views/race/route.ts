/** Registers #/race with the app's router (picked up by src/app/routes.ts). */
import type { RouteDef } from '../view';

export const route: RouteDef = {
  name: 'race',
  title: 'Race · Kinelab',
  nav: { label: 'Race', href: '#/race', order: 30 },
  match: (p) => p[0] === 'race',
  load: () => import('./race-route'),
};
