/**
 * Registers the lessons with the app's router (picked up by src/app/routes.ts):
 * #/lesson (the list), #/lesson/<id> and #/lesson/<id>/<step> (see link.ts).
 */
import type { RouteDef } from '../view';

export const route: RouteDef = {
  name: 'lesson',
  title: 'Lessons · Kinelab',
  nav: { label: 'Lessons', href: '#/lesson', order: 5 },
  match: (p) => p[0] === 'lesson' || p[0] === 'lessons',
  load: () => import('./view'),
};
