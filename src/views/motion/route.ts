/**
 * #/motion: open and play BVH files, character IK, clip-wide targets, export.
 * Picked up by src/app/routes.ts; the view stays behind load() so the first page
 * does not pay for it. `?bvh=URL` in the link opens that file.
 */
import type { RouteDef } from '../view';

export const route: RouteDef = {
  name: 'motion',
  title: 'Motion · Kinelab',
  nav: { label: 'Motion', href: '#/motion', order: 30 },
  match: (p) => p[0] === 'motion',
  load: () => import('./route-view'),
};
