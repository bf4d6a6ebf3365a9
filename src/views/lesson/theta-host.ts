/**
 * The θ-space panel beside a lesson's figure, when the step asks for it (or an embed
 * of the θ-space shows it): the error landscape over two of the step's DOFs with the
 * trace's path, kept while the step's landscape is the same and only re-traced.
 */
import type { LessonStep, StepRun } from '../../lessons';
import type { LessonLink } from '../../ui/lesson-catalog/link';
import { mountThetaSpacePanel, type ThetaSpacePanel } from '../../ui/theta-space/panel';
import { t } from '../../i18n';

export class LessonThetaHost {
  private theta: ThetaSpacePanel | null = null;
  private key = '';

  constructor(
    private readonly host: HTMLElement,
    private readonly figures: HTMLElement,
    private readonly link: Pick<LessonLink, 'mode' | 'figure'>,
    private readonly toast: (message: string) => void,
  ) {}

  get shown(): boolean {
    return this.theta !== null;
  }

  /** Shows (or closes) the panel for a step's `thetaSpace` view with its run, at event `cursor`. */
  update(spec: boolean | { dofs: [string, string] }, step: LessonStep, run: StepRun, cursor: number): void {
    const { problem } = run;
    const trace = run.trace.solve;
    const embed = this.link.mode === 'embed';
    // An embed of the θ-space shows it for any solve with two or more moving DOFs.
    const asked = spec !== false || (embed && this.link.figure === 'theta-space');
    const wanted = asked && !!problem && !!trace && problem.n >= 2 && (!embed || this.link.figure === 'theta-space');
    if (!wanted || !problem || !trace) {
      this.close();
      return;
    }
    let dofs: [number, number] = [problem.dofs[0], problem.dofs[1]];
    if (typeof spec === 'object') {
      const a = run.skeleton.dofs.findIndex((d) => d.name === spec.dofs[0]);
      const b = run.skeleton.dofs.findIndex((d) => d.name === spec.dofs[1]);
      if (a >= 0 && b >= 0) dofs = [a, b];
    }
    const key = JSON.stringify([step.state.scene, problem.effectors[0].target, dofs, Array.from(run.theta0)]);
    if (this.theta && key === this.key) {
      this.open();
      this.theta.setTrace(trace, cursor);
      return;
    }
    this.close();
    this.open();
    this.key = key;
    this.theta = mountThetaSpacePanel(this.host, {
      problem,
      trace,
      cursor,
      dofs,
      theta: run.theta0,
      resolution: 160,
      onStartPose: () => this.toast(t().lesson.thetaStartPose),
    });
  }

  setCursor(cursor: number): void {
    this.theta?.setCursor(cursor);
  }

  private open(): void {
    this.host.hidden = false;
    this.figures.classList.add('with-theta');
  }

  close(): void {
    this.theta?.dispose();
    this.theta = null;
    this.key = '';
    this.host.textContent = '';
    this.host.hidden = true;
    this.figures.classList.remove('with-theta');
  }
}
