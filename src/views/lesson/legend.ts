/**
 * The legend over a lesson's figure: a swatch and a name for each colour the figure
 * shows at this step (the effector, the target, each overlay that is on, a race's
 * methods, a batch's dots by outcome), and nothing the figure does not show;
 * ui/legend.ts's renderLegend() draws it.
 */
import type { StepRun, StepState } from '../../lessons';
import { methodColors, methodShort } from '../../explain/method-colors';
import { palette } from '../../explain/palette';
import type { LegendItem } from '../../ui/legend';
import { batchDots } from './batch-dots';
import { t } from '../../i18n';
import { valueWord } from '../../explain/words';

/** What the figure of a step shows, in the order the legend names it. */
export function lessonLegend(state: StepState, run: StepRun): LegendItem[] {
  const trace = run.trace;
  const w = t().lesson.legend;
  const sw = (colour: string, text: string): LegendItem => ({ colour, text });
  if (trace.kind === 'race') {
    // The figure is one arm per method, in the method's colour (scene-host.ts): say which is which.
    const names = trace.summary.contestants;
    const items = trace.race.entries.map((e, i) => {
      const own = names[i] && names[i] !== e.kind.replace(/-/g, '_');
      return sw(methodColors[e.kind], own ? `${methodShort[e.kind]} (${valueWord(names[i])})` : methodShort[e.kind]);
    });
    return run.problem ? [...items, sw(palette.target, w.target)] : items;
  }
  if (trace.kind === 'batch') {
    // The dots are the batch's targets so far, by outcome (scene-host.ts).
    const seen = new Set(batchDots(trace.batch).colours);
    const items = [sw(palette.effector, w.effectorStart), sw(palette.target, w.everyConverged)];
    for (const sv of trace.batch.solvers) {
      const c = methodColors[sv.kind];
      if (seen.has(c)) items.push(sw(c, w.missedBy(methodShort[sv.kind])));
    }
    if (seen.has(palette.step)) items.push(sw(palette.step, w.missedBySeveral));
    return items;
  }
  const ov = new Set(state.view.overlays);
  const items = [sw(palette.effector, w.effector)];
  if (run.problem) items.push(sw(palette.target, w.target));
  if (trace.kind === 'solve') {
    if (ov.has('residual')) items.push(sw(palette.residual, w.residual));
    if (ov.has('jacobian')) items.push(sw(palette.jacobian, w.columns));
    // CCD draws its vectors and the pale arm at a joint step only: not at the start or the end.
    const ccd = trace.solve?.solver === 'ccd';
    const atJoint = trace.solve?.events[run.cursor]?.type === 'ccd-joint';
    if ((ov.has('ghost') || ov.has('step')) && (!ccd || atJoint))
      items.push(sw(palette.step, ccd ? w.paleArm : w.ghost));
    if (ov.has('ccd-vectors') && (!ccd || atJoint)) {
      items.push(sw(palette.ccdE, w.e), sw(palette.ccdT, w.t));
    }
  }
  if (ov.has('euler-axes')) {
    items.push(sw(palette.axisX, 'a_x'), sw(palette.axisY, 'a_y'), sw(palette.axisZ, w.az));
  }
  if (ov.has('frames')) {
    items.push(sw(palette.axisX, 'x'), sw(palette.axisY, 'y'), sw(palette.axisZ, w.frameAxes));
  }
  if (ov.has('workspace')) items.push(sw(palette.reachable, w.reachable), sw(palette.unreachable, w.unreachable));
  if (ov.has('leaf-to-root-x') && trace.kind === 'fk-leaf-to-root') items.push(sw(palette.step, w.xInFrames));
  if (ov.has('two-joint') && trace.kind === 'solve') {
    items.push(sw(palette.axis, w.axis));
    // The circle and the pole are drawn from the alignment on (geometry-overlays.ts).
    const e = trace.events[run.cursor];
    const phase = e?.type === 'two-joint-phase' ? e.phase : e?.type;
    if (phase !== 'start' && phase !== 'bend') items.push(sw(palette.step, w.swivel), sw(palette.rho, w.pole));
  }
  if (ov.has('reach-boundary') && run.problem) items.push(sw(palette.unreachable, w.reachBoundary));
  if (ov.has('lever') && run.problem) items.push(sw(palette.ccdE, w.lever));
  if (ov.has('trust-region') && trace.kind === 'solve' && trace.solve?.events[run.cursor]?.type === 'lm-trial')
    items.push(sw(palette.ink, w.trustRegion), sw(palette.step, w.modelMove));
  return items;
}
