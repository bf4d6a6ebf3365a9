/**
 * The 3D view's keys: the arrow keys move the target in the view's plane, PageUp and
 * PageDown along z (not for a planar chain, whose target stays in its plane), Shift
 * for a fifth of the step. The playback bar's keys (Home, End, space) are its own.
 */

export type KeyLike = Pick<KeyboardEvent, 'key' | 'altKey' | 'ctrlKey' | 'metaKey' | 'shiftKey'>;

/** The target's move for a key press, or null when the key does not move the target. */
export function targetNudge(e: KeyLike, keyStep: number, planar: boolean): [number, number, number] | null {
  if (e.altKey || e.ctrlKey || e.metaKey) return null;
  const s = keyStep * (e.shiftKey ? 0.2 : 1);
  switch (e.key) {
    case 'ArrowLeft':
      return [-s, 0, 0];
    case 'ArrowRight':
      return [s, 0, 0];
    case 'ArrowUp':
      return [0, s, 0];
    case 'ArrowDown':
      return [0, -s, 0];
    case 'PageUp':
      return planar ? null : [0, 0, -s];
    case 'PageDown':
      return planar ? null : [0, 0, s];
    default:
      return null;
  }
}
