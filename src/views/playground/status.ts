/**
 * The status line over the 3D view: what the pose on screen is (a moment of the
 * recorded solve, a live drag, or FK's effector position), as HTML for `.status`.
 */
import { methodLabels } from '../../explain/method-colors';
import { textNumber } from '../../explain/tex';
import type { Trace, TraceEvent } from '../../trace/trace';
import { orientationStatus } from './orientation-error';
import { pinvStatus } from './pinv-form';
import { t } from '../../i18n';

/** The status line when nothing is recorded, in the page's language. */
export const noTraceStatus = (): string => t().playground.noTrace;

/**
 * At event `index` of the trace: the method, the error, and the iteration (or, at the
 * last event, how it ended); for a Gauss–Newton step, the pseudoinverse it used.
 */
export function traceStatus(trace: Trace, event: TraceEvent, index: number): string {
  const final = index === trace.events.length - 1;
  const st = final ? trace.status : 'running';
  const cls = st === 'converged' ? 'converged' : st === 'running' ? '' : 'failed';
  const w = t();
  const where = final
    ? w.analysis.statuses[trace.status]
    : w.playground.iterationOf(String(event.iteration), String(trace.iterations));
  return (
    `${methodLabels[trace.solver]} · <span class="err">${w.playground.error(textNumber(event.error, 3))}</span>` +
    `${orientationStatus(event)} · ` +
    `<span class="st ${cls}">${where}</span>` +
    pinvStatus(event)
  );
}

/** While the target is dragged: the live solve's error and its iterations this frame. */
export function dragStatus(error: number, iterations: number): string {
  const w = t().playground;
  return w.drag(`<span class="err">${w.error(textNumber(error, 3))}</span>`, String(iterations));
}

/** FK mode: where the effector is. */
export function fkStatus(effector: ArrayLike<number>): string {
  const [x, y, z] = [0, 1, 2].map((k) => textNumber(effector[k], 3));
  return t().playground.fkAt(x, y, z);
}
