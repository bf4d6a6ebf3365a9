/**
 * The null-space panel: for a redundant chain, a slider that moves the arm through the null
 * space of J, decreasing a secondary objective (stay near the rest pose θ = 0, or keep away
 * from the joint limits) while the hand stays where it is (analysis/null-space.ts). The path
 * is laid out once per pose on screen; the slider picks a point on it and the arm is drawn there.
 */
import { nullSpacePath, type NullObjective, type NullSpacePath } from '../../analysis/null-space';
import { formatDifference } from '../../explain/jacobian-table';
import { el } from '../../ui/el';
import type { ComparePose } from './jacobian-compare';
import type { JacobianWords } from './jacobian-link';
import { t } from '../../i18n';

/** Slider positions after the start: 100 small re-linearised steps. */
const STEPS = 100;

export class NullSpaceView {
  readonly element = el('section', 'null-space');
  private readonly select = el('select');
  private readonly slider = el('input');
  private readonly note = el('p', 'jac-note');
  private readonly readout = el('p', 'jac-summary');
  private pose: ComparePose | null = null;
  private path: NullSpacePath | null = null;

  constructor(
    private readonly words: JacobianWords,
    private readonly showPose: (theta: ArrayLike<number>) => void,
    private readonly onChange: () => void,
  ) {
    const w = t().playground.jacobians;
    this.element.setAttribute('aria-label', w.nullLabel);
    for (const o of ['rest', 'limits'] as const) {
      const opt = el('option', undefined, w.objectives[o]);
      opt.value = o;
      this.select.append(opt);
    }
    this.select.setAttribute('aria-label', w.objectiveMenu);
    this.select.addEventListener('change', () => {
      this.words.nullSpace = this.select.value as NullObjective;
      this.path = null;
      this.slider.value = '0';
      this.refresh();
      this.onChange();
    });
    Object.assign(this.slider, { type: 'range', min: '0', max: String(STEPS), step: '1', value: '0' });
    this.slider.setAttribute('aria-label', w.nullSlider);
    this.slider.addEventListener('input', () => this.move());
    const objective = el('label', undefined, w.objective);
    objective.append(this.select);
    const along = el('label', 'null-slider', w.moveAlong);
    along.append(this.slider);
    this.element.append(el('h2', undefined, w.nullLabel), this.note, objective, along, this.readout);
  }

  /** The slider's position, 0 … 100. */
  get position(): number {
    return Number(this.slider.value);
  }

  /** The pose on screen changed: the slider goes back to it. */
  setPose(pose: ComparePose | null): void {
    this.pose = pose;
    this.path = null;
    this.slider.value = '0';
    this.refresh();
  }

  private refresh(): void {
    const objective = this.words.nullSpace ?? 'rest';
    this.select.value = objective;
    const { pose } = this;
    const w = t().playground.jacobians;
    if (!pose) {
      this.note.textContent = w.nullNoPose;
      this.slider.disabled = true;
      this.readout.textContent = '';
      return;
    }
    const path = (this.path ??= nullSpacePath(pose.problem, pose.theta, { objective, steps: STEPS }));
    const { n } = pose.problem;
    const task = pose.planar ? 2 : pose.problem.m;
    if (path.nullity === 0) {
      this.note.textContent = w.noNullSpace(String(n), String(task));
    } else if (path.flat) {
      this.note.textContent = w.flat(String(path.nullity));
    } else {
      this.note.textContent = w.nullSteps(String(path.nullity), w.objectiveText[objective]);
    }
    this.slider.disabled = path.nullity === 0 || path.flat;
    this.move();
  }

  private move(): void {
    const path = this.path;
    if (!path) return;
    const k = this.position;
    this.showPose(path.thetas[k]);
    const maxDrift = Math.max(...path.drift.slice(0, k + 1));
    this.readout.textContent = t().playground.jacobians.nullReadout(
      String(k),
      String(STEPS),
      path.h[k].toPrecision(4),
      path.h[0].toPrecision(4),
      formatDifference(path.drift[k]),
      formatDifference(maxDrift),
    );
  }

  /** For the probe. */
  probe() {
    const p = this.path;
    return p && { position: this.position, drift: p.drift[this.position], h: p.h[this.position], nullity: p.nullity };
  }
}
