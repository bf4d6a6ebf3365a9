/**
 * FK mode: a slider per DOF sets the start pose θ₀, and the chain is drawn there with
 * its frames, the table of Q_i and p_i at the active joint, and J's conditioning.
 */
import type { ChainPreset } from '../../explain/chains';
import type { Problem } from '../../solvers/problem';
import { FkPanel } from '../../ui/fk-panel';
import type { ConditioningView } from './conditioning-view';
import type { FormulaMoment } from './formulas';
import type { PlaygroundScene } from './scene-host';
import { fromDegrees } from './session';
import { fkStatus } from './status';
import type { PlaygroundState } from './url-state';

export interface FkModeHost {
  readonly scene: PlaygroundScene;
  readonly conditioning: ConditioningView;
  readonly status: HTMLElement;
  state(): PlaygroundState;
  problem(): Problem;
  /** A slider moved θ₀ (already in the state): the link records it. */
  onStartPose(): void;
  /** The active joint changed: the formulas follow. */
  refreshFormulas(): void;
}

export class FkMode {
  private readonly panel: FkPanel;
  private joint = 0;
  private dof = -1;

  /** The sliders go into `host`. */
  constructor(
    host: HTMLElement,
    private readonly preset: ChainPreset,
    private readonly h: FkModeHost,
  ) {
    const { skeleton } = preset;
    this.panel = new FkPanel(skeleton, {
      onChange: (k, v) => {
        const state = h.state();
        state.theta0Deg[k] = v;
        this.dof = k;
        this.joint = skeleton.dofs[k].joint;
        state.cursor = -1;
        this.show();
        h.onStartPose();
      },
      onActivate: (j) => {
        this.joint = j;
        h.refreshFormulas();
        this.panel.setFk(h.scene.fk, j);
      },
    });
    host.appendChild(this.panel.element);
  }

  /** θ₀ from the sliders, drawn with its frames and table. */
  show(): void {
    const { scene, conditioning } = this.h;
    const state = this.h.state();
    const theta = fromDegrees(this.preset, state.theta0Deg);
    scene.showPose(theta);
    scene.hideMethodOverlays();
    conditioning.update(this.h.problem(), theta, state.overlays.includes('manipulability'));
    this.panel.setValues(state.theta0Deg);
    this.panel.setFk(scene.fk, this.joint);
    this.h.status.innerHTML = fkStatus(scene.effector());
    this.h.refreshFormulas();
  }

  /** What the formula panel shows in FK mode. */
  moment(): FormulaMoment {
    return { mode: 'fk', fk: this.h.scene.fk, joint: this.joint, dof: this.dof };
  }
}
