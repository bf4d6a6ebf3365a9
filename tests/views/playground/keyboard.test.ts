import { describe, expect, it } from 'vitest';
import { targetNudge, type KeyLike } from '../../../src/views/playground/keyboard';

const key = (k: string, more: Partial<KeyLike> = {}): KeyLike => ({
  key: k,
  altKey: false,
  ctrlKey: false,
  metaKey: false,
  shiftKey: false,
  ...more,
});

describe('targetNudge', () => {
  it('moves the target by the key step along x and y, a fifth of it with Shift', () => {
    expect(targetNudge(key('ArrowLeft'), 0.05, true)).toEqual([-0.05, 0, 0]);
    expect(targetNudge(key('ArrowUp'), 0.05, true)).toEqual([0, 0.05, 0]);
    const fine = targetNudge(key('ArrowDown', { shiftKey: true }), 0.05, true)!;
    expect(fine[1]).toBeCloseTo(-0.01, 12);
  });

  it('moves along z with PageUp and PageDown only for a chain that is not planar', () => {
    expect(targetNudge(key('PageUp'), 0.1, false)).toEqual([0, 0, -0.1]);
    expect(targetNudge(key('PageDown'), 0.1, false)).toEqual([0, 0, 0.1]);
    expect(targetNudge(key('PageUp'), 0.1, true)).toBeNull();
  });

  it('ignores other keys and keys with a modifier', () => {
    expect(targetNudge(key('a'), 0.1, false)).toBeNull();
    expect(targetNudge(key('ArrowLeft', { ctrlKey: true }), 0.1, false)).toBeNull();
  });
});
