/**
 * The θ-space panel inside the playground (src/ui/theta-space/panel.ts draws it):
 * the landscape F(θ) = ½‖f(θ) − x̃‖² over two DOFs with the recorded solve's iterates
 * as a path that follows the playback cursor; a click sets the start pose θ₀.
 *
 * For a chain with more than two moving DOFs the landscape is a slice through θ₀:
 * the other DOFs are held at their start values, so the path (along which they do
 * change) is only exactly on the map at its start; the heading says so.
 *
 * The panel's code and its analysis worker are loaded the first time it is shown,
 * so a playground without it pays for neither. The landscape is recomputed only when
 * what it depends on changes (target, limits, the chosen DOFs, the held DOFs), not
 * when a click only moves the start within the slice.
 */
import type { Problem } from '../../solvers/problem';
import type { Trace } from '../../trace/trace';
import type { ThetaSpacePanel } from '../../ui/theta-space/panel';
import type { AnalysisClient, WorkerLike } from '../../ui/analysis-client';
import { t } from '../../i18n';

export interface ThetaHostEvents {
  /** A click on the landscape: the full pose vector to start from (a fresh array). */
  onStartPose(theta: Float64Array): void;
  /** The user picked other DOFs in the panel. */
  onDofs(dofs: [number, number]): void;
  /** The panel could not load (its module or worker); the playground keeps working. */
  onError(message: string): void;
}

export interface ThetaView {
  readonly problem: Problem;
  readonly trace: Trace | null;
  /** Event index of the playback cursor. */
  readonly cursor: number;
  /** θ₀, the pose the slice passes through. */
  readonly theta0: Float64Array;
  readonly dofs: [number, number];
}

/** The two DOFs to show: the chosen ones if both move, else the first two moving DOFs. */
export function thetaDofsFor(problem: Problem, chosen: readonly [number, number] | null): [number, number] {
  if (chosen && chosen[0] !== chosen[1] && problem.dofs.includes(chosen[0]) && problem.dofs.includes(chosen[1]))
    return [chosen[0], chosen[1]];
  return [problem.dofs[0], problem.dofs[1]];
}

/** What the landscape depends on; the panel recomputes when it changes. */
export function landscapeKey(v: ThetaView): string {
  const t = v.problem.effectors.map((e) => Array.from(e.target).join(',')).join(';');
  const held = Array.from(v.problem.dofs)
    .filter((k) => k !== v.dofs[0] && k !== v.dofs[1])
    .map((k) => v.theta0[k])
    .join(',');
  return `${t}|${v.problem.limits ? 'limits' : 'free'}|${v.dofs.join(',')}|${held}`;
}

export class ThetaSpaceHost {
  readonly element = document.createElement('section');
  private readonly heading = document.createElement('h2');
  private readonly note = document.createElement('p');
  private readonly body = document.createElement('div');
  private panel: ThetaSpacePanel | null = null;
  private client: AnalysisClient | null = null;
  private loading: Promise<void> | null = null;
  private view: ThetaView | null = null;
  private shownKey = '';
  private shownTrace: Trace | null = null;
  private disposed = false;

  /** `worker` makes the analysis worker (default: the page's module worker); tests pass a stand-in. */
  constructor(
    private readonly events: ThetaHostEvents,
    private readonly worker?: () => WorkerLike,
  ) {
    this.element.className = 'theta-host';
    this.element.setAttribute('aria-label', t().playground.thetaLabel);
    this.heading.textContent = t().playground.thetaHeading;
    this.note.className = 'theta-note';
    this.body.className = 'theta-body-host';
    this.element.append(this.heading, this.note, this.body);
    this.element.hidden = true;
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  /** The panel, once it is loaded (for the tests' probe). */
  get loaded(): ThetaSpacePanel | null {
    return this.panel;
  }

  hide(): void {
    this.element.hidden = true;
  }

  /** Shows the panel with this problem, trace and cursor, loading it on first use. */
  show(v: ThetaView): void {
    this.view = v;
    this.element.hidden = false;
    const moving = v.problem.n;
    const names = v.problem.skeleton.dofs;
    const held = Array.from(v.problem.dofs)
      .filter((k) => k !== v.dofs[0] && k !== v.dofs[1])
      .map((k) => names[k].name);
    const w = t().playground;
    this.note.textContent =
      moving > 2
        ? held.length === 1
          ? w.thetaSliceOne(held[0])
          : w.thetaSliceMany(String(held.length))
        : w.thetaWhole;
    if (this.panel) {
      this.sync();
      return;
    }
    this.loading ??= this.load();
  }

  setCursor(eventIndex: number): void {
    if (this.view) this.view = { ...this.view, cursor: eventIndex };
    this.panel?.setCursor(eventIndex);
  }

  private async load(): Promise<void> {
    try {
      const [{ mountThetaSpacePanel }, { createAnalysisClient }] = await Promise.all([
        import('../../ui/theta-space/panel'),
        import('../../ui/analysis-client'),
      ]);
      if (this.disposed || !this.view) return;
      const v = this.view;
      this.client = createAnalysisClient(this.worker);
      this.panel = mountThetaSpacePanel(this.body, {
        problem: v.problem,
        trace: v.trace,
        cursor: v.cursor,
        dofs: v.dofs,
        theta: v.theta0,
        client: this.client,
        onStartPose: (theta) => this.events.onStartPose(theta),
        onDofsChange: (d) => this.events.onDofs(d),
      });
      this.shownKey = landscapeKey(v);
      this.shownTrace = v.trace;
      // Anything that changed while the module loaded.
      this.sync();
    } catch (e) {
      this.events.onError(t().playground.thetaCouldNotLoad((e as Error).message));
    }
  }

  private sync(): void {
    const p = this.panel,
      v = this.view;
    if (!p || !v) return;
    const key = landscapeKey(v);
    if (key !== this.shownKey) {
      this.shownKey = key;
      // DOFs first, so setProblem checks them against the new problem; the panel posts
      // what one task asks for as one landscape job, so the two calls start one.
      p.setDofs(v.dofs);
      p.setProblem(v.problem, v.theta0);
    }
    if (v.trace !== this.shownTrace) {
      this.shownTrace = v.trace;
      p.setTrace(v.trace, v.cursor);
    } else p.setCursor(v.cursor);
  }

  dispose(): void {
    this.disposed = true;
    this.panel?.dispose();
    this.client?.dispose();
    this.element.remove();
  }
}
