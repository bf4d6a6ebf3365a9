/**
 * The playground at the playback cursor: in IK mode the recorded event there (pose, the method's
 * overlays, J's conditioning, status, plot and θ-space cursors, formulas); in FK mode the sliders'
 * pose; and the θ-space panel beside them. Playback never re-solves: every moment drawn is one the session recorded.
 */
import type { PlaybackBar } from '../../ui/playback-bar';
import type { TracePlots } from '../../ui/plots';
import type { ChainPreset } from '../../explain/chains';
import type { ConditioningView } from './conditioning-view';
import { JacobianPanels, type JacobianPanelsHost } from './jacobian-panels';
import type { FkMode } from './fk-mode';
import type { Formulas } from './formulas';
import type { PlaygroundLayout } from './layout';
import type { PlaygroundPlayback } from './playback';
import type { PlaygroundScene } from './scene-host';
import { fromDegrees, type PlaygroundSession } from './session';
import { noTraceStatus, traceStatus } from './status';
import { thetaDofsFor, type ThetaSpaceHost } from './theta-host';
import type { PlaygroundState } from './url-state';

/** The parts of the page a moment is drawn on. */
export interface CursorParts {
  readonly preset: ChainPreset;
  readonly session: PlaygroundSession;
  readonly layout: PlaygroundLayout;
  readonly scene: PlaygroundScene;
  readonly playback: PlaygroundPlayback;
  readonly playbar: PlaybackBar;
  readonly plots: TracePlots;
  readonly formulas: Formulas;
  readonly fkMode: FkMode;
  readonly conditioning: ConditioningView;
  readonly theta: ThetaSpaceHost;
  /** Where the Jacobian panels' menu goes (the parameter panel) and what they do to the page. */
  readonly jacobianHost: Omit<JacobianPanelsHost, 'planar' | 'showPose'>;
}

export class CursorDrawing {
  /** x of every event of the trace on the plots (plotX). */
  plotXs: number[] = [];

  /** The three Jacobians compared and the null space, at the cursor's pose. */
  readonly jacobians: JacobianPanels;

  constructor(private readonly p: CursorParts) {
    const showPose = (theta: ArrayLike<number>) => p.scene.showPose(theta);
    this.jacobians = new JacobianPanels({ ...p.jacobianHost, planar: p.preset.planar, showPose });
  }

  /** Draws the trace at the cursor: pose, overlays, formula, status, plot cursor. */
  show(state: PlaygroundState): void {
    const { preset, session, scene, playback, conditioning, layout, playbar } = this.p;
    if (state.mode === 'fk') {
      this.p.fkMode.show();
      return;
    }
    const { trace, event: e, index } = playback;
    if (!trace || !e || index === null) {
      scene.showPose(fromDegrees(preset, state.theta0Deg));
      conditioning.clear();
      this.jacobians.setPose(session.problem, fromDegrees(preset, state.theta0Deg), state.jacobians);
      layout.status.textContent = noTraceStatus();
      this.formulas(state);
      playbar.refresh();
      return;
    }
    session.showEvent(index);
    scene.showPose(session.theta);
    const { problem, target } = session;
    scene.showEventOverlays(e, playback.previous, problem, target, state.overlays);
    conditioning.update(session.problem, session.theta, state.overlays.includes('manipulability'));
    this.jacobians.setPose(problem, session.theta, state.jacobians);
    layout.status.innerHTML = traceStatus(trace, e, index);
    this.p.plots.setCursor(this.plotXs[index]);
    this.p.theta.setCursor(index);
    this.formulas(state);
    playbar.refresh();
  }

  /** Shows or hides the θ-space panel and gives it the current problem, trace and cursor. */
  thetaSpace(state: PlaygroundState): void {
    const { preset, session, layout, theta, playback } = this.p;
    const on = state.thetaSpace && state.mode === 'ik' && session.problem.n >= 2;
    layout.root.classList.toggle('with-theta', on);
    if (!on) {
      theta.hide();
      return;
    }
    theta.show({
      problem: session.problem,
      trace: session.trace,
      cursor: playback.index ?? 0,
      theta0: fromDegrees(preset, state.theta0Deg),
      dofs: thetaDofsFor(session.problem, state.thetaDofs),
    });
  }

  /** The formula panel for the moment on screen, with its numbers. */
  formulas(state: PlaygroundState): void {
    const p = this.p.playback;
    this.p.formulas.show(
      state.mode === 'fk'
        ? this.p.fkMode.moment()
        : { mode: 'ik', solver: state.solver, trace: p.trace, event: p.event, previous: p.previous },
      this.p.session.problem,
      this.p.conditioning.current,
    );
  }
}
