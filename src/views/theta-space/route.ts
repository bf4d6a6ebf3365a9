/** Registers #/theta-space with the app's router (picked up by src/app/routes.ts). */
import type { RouteDef } from '../view';

export const route: RouteDef = {
  name: 'theta-space',
  title: 'θ-space · Kinelab',
  nav: { label: 'θ-space', href: '#/theta-space', order: 32 },
  match: (p) => p[0] === 'theta-space',
  load: () => import('./theta-route'),
};
