import { describe, expect, it } from 'vitest';
import '../test-utils';
import { humanoidWave } from '../../src/motion/humanoid-clips';
import { canRedo, canUndo, commit, EMPTY_HISTORY, makeEdit, redo, undo } from '../../src/motion/edits';

describe('commit', () => {
  it('writes the rows and drops the redo tail', () => {
    const m = humanoidWave();
    const n = m.skeleton.dofCount;
    const original = m.theta.slice();
    let h = commit(EMPTY_HISTORY, m, makeEdit(m, 'a', 2, new Float64Array(2 * n).fill(1)));
    expect(m.theta.subarray(2 * n, 4 * n).every((v) => v === 1)).toBe(true);
    h = undo(h, m);
    expect(canRedo(h)).toBe(true);
    h = commit(h, m, makeEdit(m, 'b', 0, new Float64Array(n).fill(2)));
    expect(canRedo(h)).toBe(false);
    expect(h.edits.map((e) => e.label)).toEqual(['b']);
    undo(h, m);
    expect(m.theta).toEqual(original);
  });
});

describe('undo', () => {
  it('returns exactly to every recorded state, in any order of undo and redo', () => {
    const m = humanoidWave();
    const n = m.skeleton.dofCount;
    const states = [m.theta.slice()];
    let h = EMPTY_HISTORY;
    for (let i = 0; i < 4; i++) {
      h = commit(h, m, makeEdit(m, `edit ${i}`, i, new Float64Array(3 * n).fill(i + 0.5)));
      states.push(m.theta.slice());
    }
    h = undo(undo(h, m), m);
    expect(m.theta).toEqual(states[2]);
    h = redo(h, m);
    expect(m.theta).toEqual(states[3]);
    while (canUndo(h)) h = undo(h, m);
    expect(m.theta).toEqual(states[0]);
    expect(undo(h, m)).toBe(h);
    while (canRedo(h)) h = redo(h, m);
    expect(m.theta).toEqual(states[4]);
  });

  it('refuses an edit outside the clip', () => {
    const m = humanoidWave();
    expect(() => makeEdit(m, 'x', m.frameCount, new Float64Array(m.skeleton.dofCount))).toThrow(/outside the clip/);
  });
});
