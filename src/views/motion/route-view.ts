/** The motion view mounted as the #/motion route: `?bvh=URL` opens a file, errors also go to the page's toast. */
import type { Route } from '../../ui/route';
import type { View, ViewContext } from '../view';
import { mountMotionView } from './motion-view';

export function mount(ctx: ViewContext): View {
  let url = ctx.route.query.get('bvh') ?? '';
  const view = mountMotionView(ctx.root, {
    bvhUrl: url || undefined,
    onError: (message) => ctx.toast(message, 'error'),
  });
  return {
    update(route: Route) {
      const next = route.query.get('bvh') ?? '';
      if (next && next !== url) void view.openUrl(next);
      url = next;
    },
    unmount() {
      view.dispose();
    },
  };
}
