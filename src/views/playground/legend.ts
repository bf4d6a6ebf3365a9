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
  const items: LegendItem[] = [{ colour: palette.effector, text: 'effector f(θ)' }];
  if (mode === 'ik') {
    items.push({ colour: palette.target, text: 'target x̃' });
    if (has('residual')) items.push({ colour: palette.residual, text: '−r = x̃ − f(θ)' });
    if (has('jacobian') && WITH_JACOBIAN.includes(solver)) {
      items.push({ colour: palette.jacobian, text: 'columns of J' });
    }
    if (has('ghost')) items.push({ colour: palette.step, text: 'ghost: other end of the step Δθ' });
    if (solver === 'ccd') {
      items.push(
        { colour: palette.effector, text: 'e: joint → effector' },
        { colour: palette.target, text: 't: joint → target' },
      );
    }
  }
  if (has('manipulability')) {
    items.push({ colour: palette.ellipsoid, text: `ellipsoid: f + JΔθ for ‖Δθ‖ ≤ ${ellipsoidStep} rad` });
  }
  if (has('workspace')) {
    items.push(
      { colour: palette.reachable, text: 'reachable band', lineBefore: true },
      { colour: palette.unreachable, text: 'unreachable (outside, inner hole); joint limits ignored' },
    );
  }
  return items;
}
