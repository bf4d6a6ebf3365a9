/**
 * The playground's Jacobian panels in the sidebar, under the parameters: the three Jacobians
 * compared (jacobian-compare.ts) and the null space (null-space-view.ts), both off by default,
 * switched on from a "Jacobians" folder of the parameter panel and kept in the link
 * (jacobian-link.ts). Both follow the pose of the playback cursor.
 */
import type GUI from 'lil-gui';
import { NULL_OBJECTIVES, type NullObjective } from '../../analysis/null-space';
import type { Problem } from '../../solvers/problem';
import { el } from '../../ui/el';
import { JacobianCompare, type ComparePose } from './jacobian-compare';
import type { JacobianWords } from './jacobian-link';
import { NullSpaceView } from './null-space-view';
import { t } from '../../i18n';

export interface JacobianPanelsHost {
  /** The parameter panel's lil-gui, where the folder goes; the panels go right after its host. */
  readonly gui: GUI;
  readonly guiHost: HTMLElement;
  readonly planar: boolean;
  showPose(theta: ArrayLike<number>): void;
  onChange(): void;
}

/** The null-space menu: label → value, the labels in the page's language. */
function nullMenu(): Record<string, NullObjective | 'off'> {
  const o = t().playground.jacobians.objectives;
  return { [o.off]: 'off', [o.rest]: 'rest', [o.limits]: 'limits' };
}

export class JacobianPanels {
  readonly element = el('div', 'jac-panels');
  private compare: JacobianCompare | null = null;
  private nullSpace: NullSpaceView | null = null;
  private pose: ComparePose | null = null;
  private readonly flags: { compare: boolean; nullSpace: NullObjective | 'off' } = { compare: false, nullSpace: 'off' };
  /** The link words the panels show and change (the state's, replaced when a link is read). */
  private words: JacobianWords | null = null;

  constructor(private readonly host: JacobianPanelsHost) {
    const w = t().playground.jacobians;
    const folder = host.gui.addFolder(w.folder).close();
    folder
      .add(this.flags, 'compare')
      .name(w.compareToggle)
      .onChange((v: boolean) => {
        if (!this.words) return;
        this.words.compare = v;
        this.build(this.words);
        host.onChange();
      });
    folder
      .add(this.flags, 'nullSpace', nullMenu())
      .name(w.nullToggle)
      .onChange((v: NullObjective | 'off') => {
        if (!this.words) return;
        this.words.nullSpace = (NULL_OBJECTIVES as readonly string[]).includes(v) ? (v as NullObjective) : null;
        this.build(this.words);
        host.onChange();
      });
    host.guiHost.after(this.element);
  }

  /** Shows the panels the words ask for; new words (a link was read) rebuild them. */
  private build(w: JacobianWords): void {
    if (w !== this.words) this.clear();
    this.words = w;
    this.flags.compare = w.compare;
    this.flags.nullSpace = w.nullSpace ?? 'off';
    for (const c of this.host.gui.controllersRecursive()) if (c.object === this.flags) c.updateDisplay();
    if (w.compare && !this.compare) {
      this.compare = new JacobianCompare(w, () => this.host.onChange());
      this.element.prepend(this.compare.element);
      this.compare.setPose(this.pose);
    } else if (!w.compare && this.compare) {
      this.compare.dispose();
      this.compare.element.remove();
      this.compare = null;
    }
    if (w.nullSpace && !this.nullSpace) {
      this.nullSpace = new NullSpaceView(
        w,
        (t) => this.host.showPose(t),
        () => this.host.onChange(),
      );
      this.element.append(this.nullSpace.element);
      this.nullSpace.setPose(this.pose);
    } else if (!w.nullSpace && this.nullSpace) {
      this.nullSpace.element.remove();
      this.nullSpace = null;
    }
  }

  private clear(): void {
    this.compare?.dispose();
    this.compare?.element.remove();
    this.nullSpace?.element.remove();
    this.compare = this.nullSpace = null;
  }

  /** The pose of the playback cursor (null: none to speak of), and the link words of the state shown. */
  setPose(problem: Problem, theta: ArrayLike<number> | null, words: JacobianWords): void {
    this.build(words);
    this.pose = theta ? { problem, theta: Float64Array.from(theta), planar: this.host.planar } : null;
    this.compare?.setPose(this.pose);
    this.nullSpace?.setPose(this.pose);
  }

  probe() {
    return { compare: this.compare?.probe() ?? null, nullSpace: this.nullSpace?.probe() ?? null };
  }

  dispose(): void {
    this.clear();
    this.element.remove();
  }
}
