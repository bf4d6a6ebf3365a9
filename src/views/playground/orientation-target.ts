/**
 * The target's orientation Q̃ in the playground: R (or the "Rotate target" button) turns
 * the gizmo between moving the target and turning it; a turn re-solves as a move does
 * (target-drag.ts). The link keeps Q̃ (orient-link.ts). CCD and the two-joint solver
 * aim positions only: with one of them and an orientation set, the status says so and
 * offers to clear the orientation, instead of a solve that cannot start.
 */
import { el } from '../../ui/el';
import type { PlaygroundLayout } from './layout';
import { quantiseQuaternion } from './orient-link';
import type { PlaygroundScene } from './scene-host';
import type { PlaygroundSession } from './session';
import type { PlaygroundState } from './url-state';
import { t } from '../../i18n';

export class OrientationTarget {
  readonly button: HTMLButtonElement;
  private refusal: string | null = null;

  constructor(
    private readonly layout: PlaygroundLayout,
    private readonly scene: PlaygroundScene,
    private readonly session: PlaygroundSession,
    private readonly state: () => PlaygroundState,
    /** Re-solves from θ₀ with the state as it is now. */
    private readonly resolve: () => void,
  ) {
    const w = t().playground;
    const b = (this.button = el('button', 'rotate-toggle', w.rotate));
    b.type = 'button';
    b.title = w.rotateTitle;
    b.setAttribute('aria-pressed', 'false');
    b.onclick = () => this.toggle();
    layout.hud.querySelector('.modebar')?.appendChild(b);
    layout.stage.addEventListener('keydown', (e) => {
      if (e.key !== 'r' && e.key !== 'R') return;
      if (e.altKey || e.ctrlKey || e.metaKey || this.state().mode !== 'ik') return;
      if ((e.target as HTMLElement).closest('input, select, textarea')) return;
      e.preventDefault();
      this.toggle();
    });
  }

  get rotating(): boolean {
    return this.scene.chain.handle.mode === 'rotate';
  }

  /** Move ↔ rotate; the status line (a live region) says which. */
  toggle(): void {
    const on = !this.rotating;
    this.scene.chain.handle.mode = on ? 'rotate' : 'translate';
    this.button.setAttribute('aria-pressed', String(on));
    this.layout.status.textContent = on ? t().playground.rotateOn : t().playground.rotateOff;
  }

  /**
   * Before a solve: the session and the handle take the state's orientation. Returns
   * whether the chosen solver refuses it (then nothing is recorded; see showRefusal).
   */
  sync(): boolean {
    const { orientation, solver } = this.state();
    this.session.setOrientation(orientation);
    const q = orientation ?? [0, 0, 0, 1];
    this.scene.chain.handle.setOrientation(q[0], q[1], q[2], q[3]);
    const w = t().playground;
    // CCD and the two-joint solver aim positions only.
    const positionOnly = solver === 'ccd' || solver === 'two-joint';
    this.refusal = orientation && positionOnly ? w.cannotAim(w.positionOnly[solver]) : null;
    if (this.refusal) this.session.trace = null;
    return this.refusal !== null;
  }

  /** A turn of the gizmo ended: the state keeps the orientation the session solved for. */
  endDrag(): void {
    const q = this.session.orientation;
    this.state().orientation = q ? quantiseQuaternion(q) : null;
  }

  /** After the solve is drawn: a refusal replaces the status, with a button that clears the orientation. */
  showRefusal(): void {
    if (!this.refusal) return;
    const status = this.layout.status;
    status.replaceChildren(el('span', 'st failed', this.refusal), ' ');
    const clear = el('button', 'clear-orientation', t().playground.clearOrientation);
    clear.type = 'button';
    clear.onclick = () => {
      this.state().orientation = null;
      this.resolve();
    };
    status.append(clear);
    this.layout.explain.textContent = t().playground.cannotAimExplain;
  }
}
