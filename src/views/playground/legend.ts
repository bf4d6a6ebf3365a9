/**
 * The playground's legend: a swatch and a name for each thing drawn in the 3D view,
 * and only for what is on screen (the mode, the solver and the overlays decide).
 *
 * Two steps, so that the list can be checked without a DOM and the drawing shared:
 * legendItems() says what to name, renderLegend() writes the swatches.
 */
import { palette } from '../../explain/palette';
import type { PlaygroundOverlay } from '../../explain/overlays';
import type { SolverKind } from '../../trace/trace';
import type { Mode } from './url-state';

export interface LegendItem {
  /** The swatch's CSS colour. */
  readonly colour: string;
  readonly text: string;
  /** Starts a new line (a second group, e.g. the workspace's bands). */
  readonly lineBefore?: boolean;
}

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

/** The items as swatches in `host` (a `.legend` element); what was there before is replaced. */
export function renderLegend(host: HTMLElement, items: readonly LegendItem[]): void {
  const nodes: Node[] = [];
  for (const i of items) {
    if (i.lineBefore) nodes.push(document.createElement('br'));
    const sw = document.createElement('span');
    sw.className = 'sw';
    sw.setAttribute('style', `background:${i.colour}`);
    nodes.push(sw, document.createTextNode(i.text));
  }
  host.replaceChildren(...nodes);
}
