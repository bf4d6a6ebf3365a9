/**
 * What a route's view is: a module with `mount(ctx)`. Views are loaded lazily (the
 * first view's JavaScript stays small) and mounted into `ctx.root`.
 *
 * A route folder adds a route without editing the app: its
 * `src/views/<route>/route.ts` exporting `route: RouteDef` is picked up by
 * src/app/routes.ts. It should keep its view behind `load()` (a dynamic import).
 */
import type { Route } from '../ui/route';

export interface ViewContext {
  /** The element the view renders into (emptied before mount). */
  readonly root: HTMLElement;
  readonly route: Route;
  /** Goes to another route ("#/playground?chain=arm2"), adding a history entry. */
  navigate(hash: string): void;
  /** Replaces the current link's query without remounting: the view's state in the URL. */
  replaceQuery(query: URLSearchParams): void;
  /** A short message at the bottom of the page; 'error' messages stay until clicked. */
  toast(message: string, kind?: 'info' | 'error'): void;
}

export interface View {
  /** The same route with a new query (the user edited the link): update in place. */
  update?(route: Route): void;
  /**
   * Writes into the link what it does not yet hold (a playing cursor), just before the
   * view is mounted again from that link (a change of language).
   */
  persist?(): void;
  unmount(): void;
}

export interface ViewModule {
  mount(ctx: ViewContext): View | Promise<View>;
}

export interface RouteDef {
  readonly name: string;
  /** Shown in the window title. */
  readonly title: string;
  /** In the top bar's navigation, at this position (lower first); absent = not in the nav. */
  readonly nav?: { readonly label: string; readonly href: string; readonly order: number };
  match(path: readonly string[]): boolean;
  load(): Promise<ViewModule>;
}
