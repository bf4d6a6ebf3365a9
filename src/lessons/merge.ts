/**
 * How a step's state overrides the previous step's (lessons/README.md, "Inheritance"):
 *  - a mapping merges key by key, recursively;
 *  - a list, a number, a string or a boolean replaces what was there;
 *  - null removes the inherited value (the field goes back to its default);
 *  - a mapping whose `kind` changes (e.g. `solver: { kind: lm }` after gd) replaces
 *    the previous mapping instead of merging, so one method's options never leak
 *    into another's.
 * Neither input is changed; the result shares nothing with them.
 */
export function isPlainObject(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

export function mergeState(base: unknown, patch: unknown): unknown {
  if (patch === undefined) return clone(base);
  if (patch === null) return undefined;
  if (isPlainObject(patch)) {
    const from = isPlainObject(base) && !('kind' in patch && 'kind' in base && patch.kind !== base.kind) ? base : {};
    const out: Record<string, unknown> = {};
    for (const [k, v] of Object.entries(from)) out[k] = clone(v);
    for (const [k, v] of Object.entries(patch)) {
      const merged = mergeState(from[k], v);
      if (merged === undefined) delete out[k];
      else out[k] = merged;
    }
    return out;
  }
  return clone(patch);
}

function clone<T>(v: T): T {
  if (Array.isArray(v)) return v.map(clone) as T;
  if (isPlainObject(v)) {
    const out: Record<string, unknown> = {};
    for (const [k, x] of Object.entries(v)) if (x !== null) out[k] = clone(x);
    return out as T;
  }
  return v;
}
