/**
 * The playground's legend: a swatch and a name for each thing drawn in the 3D view,
 * and only for what is on screen (the mode, the solver and the overlays decide).
 *
 * legendItems() says what to name, without a DOM; ui/legend.ts's renderLegend() draws it.
 */
import { palette } from '../../explain/palette';
import type { PlaygroundOverlay } from '../../explain/overlays';
import type { SolverKind } from '../../trace/trace';
import type { LegendItem } from '../../ui/legend';
import type { Mode } from './url-state';
import { t } from '../../i18n';

export interface LegendInput {
  readonly mode: Mode;
  readonly solver: SolverKind;
  readonly overlays: readonly PlaygroundOverlay[];
  /** ‖Δθ‖ the manipulability ellipsoid is drawn for (rad). */
  readonly ellipsoidStep: number;
}

/** The methods whose overlay draws J's columns (the others have no J to draw). */
const WITH_JACOBIAN: readonly SolverKind[] = ['gd', 'gn', 'lm'];

export function legendItems({ mode, solver, overlays, ellipsoidStep }: LegendInput): LegendItem[] {
  const has = (o: PlaygroundOverlay) => overlays.includes(o);
  const w = t().playground.legend;
  const items: LegendItem[] = [{ colour: palette.effector, text: w.effector }];
  if (mode === 'ik') {
    items.push({ colour: palette.target, text: w.target });
    if (has('residual')) items.push({ colour: palette.residual, text: w.residual });
    if (has('jacobian') && WITH_JACOBIAN.includes(solver)) {
      items.push({ colour: palette.jacobian, text: w.columns });
    }
    if (has('ghost')) items.push({ colour: palette.step, text: w.ghost });
    if (solver === 'ccd') {
      items.push({ colour: palette.effector, text: w.ccdE }, { colour: palette.target, text: w.ccdT });
    }
  }
  if (has('manipulability')) {
    items.push({ colour: palette.ellipsoid, text: w.ellipsoid(String(ellipsoidStep)) });
  }
  if (has('workspace')) {
    items.push(
      { colour: palette.reachable, text: w.reachable, lineBefore: true },
      { colour: palette.unreachable, text: w.unreachable },
    );
  }
  return items;
}
