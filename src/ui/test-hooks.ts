/**
 * window.kinelab: what the views on screen offer the browser tests, the tours and the
 * embed host, one entry per view (window.kinelab.lesson, .playground, .race, …).
 */
interface KinelabGlobal {
  kinelab?: Record<string, unknown>;
}

/** Puts `value` at window.kinelab[name]. */
export function exposeView(name: string, value: unknown): void {
  const g = globalThis as KinelabGlobal;
  (g.kinelab ??= {})[name] = value;
}

/** Takes window.kinelab[name] off if it is still `value` (a newer view's entry stays). */
export function withdrawView(name: string, value: unknown): void {
  const g = globalThis as KinelabGlobal;
  if (g.kinelab && g.kinelab[name] === value) delete g.kinelab[name];
}
