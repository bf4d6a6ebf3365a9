/**
 * The sidebar's explanation and formula rows: in IK mode what the solver did at the
 * event on screen, with its numbers; in FK mode the chain's FK at the active joint.
 * Both end with J's conditioning at the pose on screen, when it is known.
 */
import type { ChainPreset } from '../../explain/chains';
import { describeConditioning, describeEvent, describeFk } from '../../explain/describe';
import type { FkState } from '../../kinematics/fk';
import type { Problem } from '../../solvers/problem';
import type { SolverKind, Trace, TraceEvent } from '../../trace/trace';
import type { FormulaPanel } from '../../ui/formula-panel';
import type { PanelConditioning } from './conditioning';
import { pinvExplain } from './pinv-form';
import './formula-fit.css';
import { t } from '../../i18n';

export type FormulaMoment =
  | { readonly mode: 'fk'; readonly fk: FkState; readonly joint: number; readonly dof: number }
  | {
      readonly mode: 'ik';
      readonly solver: SolverKind;
      readonly trace: Trace | null;
      readonly event: TraceEvent | null;
      readonly previous: TraceEvent | null;
    };

export class Formulas {
  constructor(
    private readonly explain: HTMLElement,
    private readonly formula: FormulaPanel,
    private readonly preset: ChainPreset,
  ) {}

  show(m: FormulaMoment, problem: Problem, conditioning: PanelConditioning | null): void {
    const cond = conditioning ? describeConditioning(conditioning, m.mode === 'ik' ? m.solver : undefined) : [];
    if (m.mode === 'fk') {
      this.explain.textContent = t().playground.fkExplain;
      this.formula.show([...describeFk(this.preset.skeleton, m.fk, m.joint, m.dof), ...cond]);
      return;
    }
    if (!m.event || !m.trace) {
      this.formula.show([]);
      return;
    }
    const d = describeEvent(m.trace, m.event, m.previous, problem);
    this.explain.textContent = pinvExplain(m.event) ?? d.explain;
    this.formula.show([...d.rows, ...cond]);
  }
}
