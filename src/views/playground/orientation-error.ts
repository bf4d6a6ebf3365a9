/**
 * How far the effector's orientation is from the target's at an event: the largest
 * angle ‖ω‖ left, ω = log(Q Q̃ᵀ) (radians), over the effectors with a target orientation.
 */
import { textNumber } from '../../explain/tex';
import type { TraceEvent } from '../../trace/trace';
import { t } from '../../i18n';

/** The event's orientation error in radians, or null when no effector has a target orientation. */
export function orientationErrorOf(e: TraceEvent | null | undefined): number | null {
  if (!e?.rotation || e.rotation.length === 0) return null;
  let worst = 0;
  for (const w of e.rotation) worst = Math.max(worst, Math.hypot(w[0], w[1], w[2]));
  return worst;
}

/** The status line's part for it (empty without a target orientation). */
export function orientationStatus(e: TraceEvent): string {
  const a = orientationErrorOf(e);
  return a === null ? '' : ` · <span class="err">${t().playground.orientationError(textNumber(a, 3))}</span>`;
}
