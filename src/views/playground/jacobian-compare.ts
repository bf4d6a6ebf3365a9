/**
 * The three Jacobians compared at the pose on screen (analysis/jacobian-compare.ts): a table
 * of the geometric, finite-difference and autodiff J entry by entry with their differences,
 * an h slider (log, 1e−12 … 1e−1) and the central/forward choice, and the FD error against h.
 * The table scrolls inside its own box, so even ball3's 27 entries fit the sidebar.
 */
import {
  compareJacobians,
  fdSweep,
  H_MAX,
  H_MIN,
  type FdSweep,
  type JacobianComparison,
} from '../../analysis/jacobian-compare';
import { jacobianTableRows, formatDifference } from '../../explain/jacobian-table';
import type { Problem } from '../../solvers/problem';
import type { FdMode } from '../../solvers/jacobian-fd';
import { el } from '../../ui/el';
import { FdErrorPlot } from './fd-error-plot';
import { quantiseStep, type JacobianWords } from './jacobian-link';
import { t } from '../../i18n';

export interface ComparePose {
  readonly problem: Problem;
  readonly theta: ArrayLike<number>;
  readonly planar: boolean;
}

export class JacobianCompare {
  readonly element = el('section', 'jac-compare');
  private readonly slider = el('input');
  private readonly stepOut = el('output');
  private readonly modeSelect = el('select');
  private readonly summary = el('p', 'jac-summary');
  private readonly body = el('tbody');
  private readonly slopes = el('p', 'jac-note');
  private readonly plot = new FdErrorPlot();
  private pose: ComparePose | null = null;
  /** The FD sweeps of the pose they were taken at (they depend on the pose only, not on h). */
  private sweeps: { pose: ComparePose; central: FdSweep; forward: FdSweep } | null = null;
  private last: JacobianComparison | null = null;

  constructor(
    private readonly words: JacobianWords,
    private readonly onChange: () => void,
  ) {
    const w = t().playground.jacobians;
    this.element.setAttribute('aria-label', w.compareLabel);
    const intro = el('p', 'jac-note', w.compareIntro);
    const controls = el('div', 'jac-controls');
    const stepLabel = el('label', undefined, w.fdStep);
    Object.assign(this.slider, { type: 'range', min: String(Math.log10(H_MIN)), max: String(Math.log10(H_MAX)) });
    this.slider.step = '0.05';
    this.slider.setAttribute('aria-label', w.fdStepSlider);
    this.slider.value = String(Math.log10(words.h));
    this.slider.addEventListener('input', () => {
      this.words.h = quantiseStep(10 ** Number(this.slider.value));
      this.refresh();
      this.onChange();
    });
    stepLabel.append(this.slider, this.stepOut);
    for (const m of ['central', 'forward'] as const) {
      const o = el('option', undefined, w.fdModes[m]);
      o.value = m;
      this.modeSelect.append(o);
    }
    this.modeSelect.value = words.fd;
    this.modeSelect.setAttribute('aria-label', w.fdDifference);
    this.modeSelect.addEventListener('change', () => {
      this.words.fd = this.modeSelect.value as FdMode;
      this.refresh();
      this.onChange();
    });
    controls.append(stepLabel, this.modeSelect);
    const table = el('table', 'jac-table');
    const head = el('tr');
    const c = w.columns;
    for (const [text, title] of [
      [w.entry, c.entry],
      ['J', c.geometric],
      ['FD', c.fd],
      ['AD', c.ad],
      ['J − FD', c.geomMinusFd],
      ['J − AD', c.geomMinusAd],
    ]) {
      const th = el('th', undefined, text);
      th.title = title;
      th.scope = 'col';
      head.append(th);
    }
    table.append(el('thead'), this.body);
    table.tHead!.append(head);
    const box = el('div', 'jac-table-box');
    box.tabIndex = 0;
    box.setAttribute('aria-label', w.tableBox);
    box.append(table);
    this.element.append(el('h2', undefined, w.heading), intro, controls, this.summary, box, this.plot.element);
    this.element.append(this.slopes);
  }

  /** The pose changed (or there is none: a drag, no trace). */
  setPose(pose: ComparePose | null): void {
    this.pose = pose;
    this.refresh();
  }

  private refresh(): void {
    const { words, pose } = this;
    const w = t().playground.jacobians;
    this.stepOut.textContent = ` = ${words.h.toExponential(1).replace('-', '−')}`;
    if (!pose) {
      this.summary.textContent = w.noPose;
      this.body.replaceChildren();
      this.last = null;
      return;
    }
    const c = (this.last = compareJacobians(pose.problem, pose.theta, words.h, words.fd));
    this.summary.textContent =
      `max |J − J_FD| = ${formatDifference(c.maxFd)} · max |J − J_AD| = ${formatDifference(c.maxAd)}` +
      (pose.planar ? w.planarRows : '');
    this.body.replaceChildren(
      ...jacobianTableRows(c, pose.planar).map((r) => {
        const tr = el('tr');
        for (const v of [r.entry, r.geometric, r.fd, r.ad, r.geomMinusFd, r.geomMinusAd])
          tr.append(el('td', undefined, v));
        return tr;
      }),
    );
    if (this.sweeps?.pose !== pose) {
      const central = fdSweep(pose.problem, pose.theta, 'central');
      this.sweeps = { pose, central, forward: fdSweep(pose.problem, pose.theta, 'forward') };
    }
    const { central, forward } = this.sweeps;
    const sw = words.fd === 'central' ? central : forward;
    const minus = (s: string) => s.replaceAll('-', '−');
    this.slopes.textContent = w.slopes(
      w.fdNames[words.fd],
      minus(sw.truncationSlope.toFixed(1)),
      sw.best.h.toExponential(0),
      minus(sw.roundoffSlope.toFixed(1)),
    );
    this.plot.show({ central, forward, h: words.h, mode: words.fd, error: c.maxFd });
  }

  /** For the probe: the numbers on screen. */
  probe() {
    const c = this.last;
    return c && { h: c.h, mode: c.mode, maxFd: c.maxFd, maxAd: c.maxAd, fd: [...c.fd], geometric: [...c.geometric] };
  }

  dispose(): void {
    this.plot.dispose();
  }
}
