/**
 * The θ-space panel's legend as HTML: the colour scale of F(θ) with its range, the
 * solver's iterates, LM's trust regions and rejected trials when the path has any, and
 * what a click does.
 */
import type { Landscape } from '../../analysis/landscape';
import type { ThetaPath } from '../../analysis/theta-path';
import type { Trace } from '../../trace/trace';
import { methodColors, methodShort } from '../../explain/method-colors';
import { viridis, lutCss } from './colormap';
import { REJECTED } from './overlay-svg';
import { t } from '../../i18n';

const fmtSci = (v: number) => (v === 0 ? '0' : v.toExponential(1));
const swatch = (style: string) => `<span class="swatch" style="${style}"></span>`;

export function legendMarkup(landscape: Landscape | null, trace: Trace | null, path: ThetaPath | null): string {
  const parts: string[] = [];
  const w = t().thetaSpace;
  if (landscape) {
    const stops = [0, 0.25, 0.5, 0.75, 1].map((x) => lutCss(viridis, x)).join(', ');
    const range = w.legendF(fmtSci(Math.max(landscape.min, landscape.max * 1e-6)), fmtSci(landscape.max));
    parts.push(`<span>${swatch(`background:linear-gradient(90deg, ${stops})`)}${range}</span>`);
  }
  if (trace) {
    const iterates = w.legendIterates(methodShort[trace.solver]);
    parts.push(`<span>${swatch(`background:${methodColors[trace.solver]}`)}${iterates}</span>`);
    if (path && path.trials.length) {
      const shape = path.trials.some((x) => !x.circle) ? w.legendEllipse : w.legendCircle;
      parts.push(`<span>${swatch('border:2px solid #fff;background:#444')}${w.legendTrust(shape)}</span>`);
      parts.push(`<span style="color:${REJECTED}">${w.legendRejected}</span>`);
    }
  }
  parts.push(`<span>${w.legendClick}</span>`);
  return parts.join('');
}
