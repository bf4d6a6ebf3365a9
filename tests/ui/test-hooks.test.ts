import { afterEach, describe, expect, it } from 'vitest';
import { exposeView, withdrawView } from '../../src/ui/test-hooks';

const hooks = () => (globalThis as { kinelab?: Record<string, unknown> }).kinelab;

describe('exposeView', () => {
  afterEach(() => {
    delete (globalThis as { kinelab?: unknown }).kinelab;
  });

  it('puts a view at window.kinelab under its name, beside the others', () => {
    const a = { name: 'a' },
      b = { name: 'b' };
    exposeView('race', a);
    exposeView('lesson', b);
    expect(hooks()).toEqual({ race: a, lesson: b });
  });

  it('is withdrawn only while it is still the one there', () => {
    const old = { v: 1 },
      current = { v: 2 };
    exposeView('race', old);
    exposeView('race', current);
    withdrawView('race', old);
    expect(hooks()?.race).toBe(current);
    withdrawView('race', current);
    expect(hooks()).toEqual({});
  });
});
