/**
 * The status line over a lesson's figure: what the figure shows at the cursor, e.g.
 * "Levenberg–Marquardt · error 0.087 · iteration 2", "FK root to leaf · joint elbow",
 * in the page's language (numbers the same in every language).
 * A solve's line tells only the cursor's own state: how the solve ends (its status and
 * its number of iterations) is news only when the cursor reaches the end.
 */
import type { StepRun } from '../../lessons';
import { t } from '../../i18n';
import { jointName, methodName, statusWord } from '../../explain/words';
import { textNumber } from '../../explain/tex';
import { describeStop } from './positions';

const escape = (s: string) => s.replace(/[&<>"]/g, (c) => `&#${c.charCodeAt(0)};`);

/** The line as HTML (the error and the outcome in spans of their own); '' past the trace. */
export function statusHtml(run: StepRun, cursor: number, jacobianStep = false): string {
  const trace = run.trace;
  const e = trace.events[cursor];
  if (!e) return '';
  const w = t().lesson.status;
  if (trace.kind === 'solve') {
    // A step about J shows the pose J was taken at (scene-host.ts): the start of the
    // iteration, not the solver's result. The line names that pose and its error, not the solver.
    if (jacobianStep && cursor > 0 && e.J !== undefined && trace.solve) {
      const at = trace.solve.events[cursor - 1];
      const where = at.type === 'start' ? w.startPose : w.poseAfter(String(at.iteration));
      return `${escape(w.jacobianAt(where))} · <span class="err">${escape(w.error(textNumber(at.error, 3)))}</span>`;
    }
    const last = cursor === trace.events.length - 1;
    const { status, solver, iterations } = trace.summary;
    const cls = status === 'converged' ? 'converged' : 'failed';
    const error = textNumber(typeof e.error === 'number' ? e.error : NaN, 3);
    const head = `${escape(methodName(solver))} · <span class="err">${escape(w.error(error))}</span> · `;
    return (
      head +
      (last
        ? `${escape(w.iteration(String(iterations)))} · <span class="st ${cls}">${escape(statusWord(status))}</span>`
        : escape(w.iteration(String(e.iteration))))
    );
  }
  if (trace.kind === 'clip') return `${escape(w.clip)} · ${escape(describeStop(trace, cursor))}`;
  if (trace.kind === 'race') {
    const names = trace.summary.contestants.map((n) => w.racer[n] ?? n).join(w.separator);
    return `${escape(w.race(names))} · ${escape(describeStop(trace, cursor))}`;
  }
  if (trace.kind === 'batch') return `${escape(w.batch)} · ${escape(describeStop(trace, cursor))}`;
  if (trace.kind === 'null-space') {
    const { h, drift, step } = trace.events[cursor];
    const of = w.stepOf(String(step), String(trace.summary.steps));
    return escape(`${w.nullSpace} · h ${textNumber(h, 4)} · ${w.drift(textNumber(drift, 2))} · ${of}`);
  }
  const at = trace.events[cursor];
  const name = at.type === 'start' ? w.start : w.joint(jointName(at.name));
  const what = trace.kind === 'fk' ? w.fkRootToLeaf : w.fkLeafToRoot;
  return escape(`${what} · ${name}`);
}
