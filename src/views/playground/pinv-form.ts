/**
 * Which pseudoinverse a Gauss–Newton step used, for the status line and the sidebar:
 * the left (JᵀJ)⁻¹Jᵀ, the right Jᵀ(JJᵀ)⁻¹, or the truncated SVD when J is singular or
 * the form the options forced (pseudoinverse=left|right) cannot be taken, and why.
 */
import type { TraceEvent, TraceEventOf } from '../../trace/trace';
import { t } from '../../i18n';

type GnEvent = TraceEventOf<'gn-iteration'>;

const gnEvent = (e: TraceEvent): GnEvent | null => (e.type === 'gn-iteration' ? e : null);

/** " · J⁺ left" for a GN step (plain text for the status line), '' for any other event. */
export function pinvStatus(e: TraceEvent): string {
  const g = gnEvent(e);
  return g ? ` · J⁺ ${t().playground.pinvForms[g.pseudoinverse]}` : '';
}

/**
 * The sidebar's sentence on the form a GN step used when it is not the one the formula
 * names: the asked-for form could not be taken (pseudoinverseFallback says why), or J
 * was singular and the truncated SVD was used. null when the step used its formula's form.
 */
export function pinvExplain(e: TraceEvent): string | null {
  const g = gnEvent(e);
  if (!g) return null;
  if (g.pseudoinverseFallback) return t().playground.pinvFallback(g.pseudoinverseFallback);
  if (g.pseudoinverse === 'truncated-svd') return t().playground.pinvSingular;
  return null;
}
