/**
 * The formula panel's content for a trace event or an FK pose: the method's update
 * formula, then the same formula with the event's numbers substituted. The term the
 * step changes is highlighted, and every symbol has the colour of its arrow in the
 * scene and its series on the plots (palette.ts).
 *
 * Sign convention (as the solvers compute it): r = f(θ) − x̃, F = ½‖r‖², g = Jᵀr.
 */
import type { FkState } from '../kinematics/fk';
import type { Skeleton } from '../kinematics/skeleton';
import { mat3FromQuat } from '../kinematics/rotation';
import type { Problem } from '../solvers/problem';
import type { Linearisation, SolverKind, Trace, TraceEvent } from '../trace/trace';
import { palette } from './palette';
import { colored, texMatrix, texNumber, texVector, textNumber, type FormulaRow } from './tex';
import { t } from '../i18n';
import { jointName, methodInText, statusWord } from './words';

const C = {
  r: (s: string) => colored(palette.residual, s),
  J: (s: string) => colored(palette.jacobian, s),
  d: (s: string) => colored(palette.step, s),
  lambda: (s: string) => colored(palette.lambda, s),
  rho: (s: string) => colored(palette.rho, s),
  f: (s: string) => colored(palette.effector, s),
  x: (s: string) => colored(palette.target, s),
  e: (s: string) => colored(palette.ellipsoid, s),
  ccdE: (s: string) => colored(palette.ccdE, s),
  ccdT: (s: string) => colored(palette.ccdT, s),
};
/** The term the current step changes, on a pale background. */
const hl = (tex: string) => `\\colorbox{#fff0c2}{$\\displaystyle ${tex}$}`;
const num = (v: unknown, digits = 3) => (typeof v === 'number' ? texNumber(v, digits) : '\\text{--}');

/** What a finer-than-iteration event is called, for the granularity menu ("event" without a solver). */
export function eventName(kind?: SolverKind): string {
  return (kind && t().explain.eventNames[kind]) ?? t().explain.event;
}

/** CCD's order in the page's language. */
function orderWord(order: string): string {
  return t().explain.orders[order] ?? order;
}

export function eventLabel(e: TraceEvent): string {
  const w = t().explain;
  switch (e.type) {
    case 'start':
      return w.startPose;
    case 'end':
      return w.end;
    case 'ccd-joint':
      return w.joint(jointName(String(e.joint)));
    case 'lm-trial':
      return w.trial(e.accepted);
    case 'line-search':
      return w.lineSearch(e.alpha.toPrecision(3));
    case 'two-joint-phase':
      return w.phase(w.phases[e.phase] ?? e.phase);
    default:
      return w.eventTypes[e.type] ?? e.type.replace(/-/g, ' ');
  }
}

export interface EventDescription {
  readonly explain: string;
  readonly rows: FormulaRow[];
}

/** All rows of J (3m × n, m effectors) and r (3m): a tall J shows all its equations. */
function jr(e: Linearisation): { J: number[]; r: number[]; rows: number } {
  return { J: e.J.flat(), r: e.r.slice(), rows: e.J.length };
}

function residualOf(e: TraceEvent, target: readonly number[]): number[] {
  const f = e.effectors[0] ?? [0, 0, 0];
  return [f[0] - target[0], f[1] - target[1], f[2] - target[2]];
}

export function describeEvent(
  trace: Trace,
  e: TraceEvent,
  prev: TraceEvent | null,
  problem: Problem,
): EventDescription {
  const target = trace.targets[0] ?? [0, 0, 0];
  const errRow: FormulaRow = {
    key: 'error',
    tex: `\\|${C.r('r')}\\| = \\|${C.f('f(\\theta)')} - ${C.x('\\tilde x')}\\| = ${C.r(num(e.error, 4))}`,
  };
  const n = problem.n;
  const w = t().explain;
  switch (e.type) {
    case 'start':
      return {
        explain: w.startExplain(methodInText(trace.solver), eventName(trace.solver)),
        rows: [
          { text: w.startRow },
          {
            key: 'residual',
            tex: `${C.r('r')} = ${C.f('f(\\theta_0)')} - ${C.x('\\tilde x')} = ${C.r(texVector(residualOf(e, target)))}`,
          },
          errRow,
        ],
      };
    case 'end': {
      const status = statusWord(trace.status);
      const iterations = w.iterations(String(trace.iterations));
      return {
        explain: w.endExplain(status, typeof e.reason === 'string' ? w.reason(e.reason) : '', iterations),
        rows: [{ text: w.endRow(status, iterations) }, errRow],
      };
    }
    case 'ccd-joint': {
      const { effectorVector: ev, targetVector: tv, axis } = e;
      return {
        explain: w.ccdExplain(orderWord(String(trace.options.order ?? 'leaf-to-root')), jointName(String(e.joint))),
        rows: [
          { text: w.ccdRow(String(e.iteration), jointName(String(e.joint)), !!e.clamped) },
          {
            key: 'vectors',
            tex: `${C.ccdE('e')} = ${C.f('f')} - p_i = ${C.ccdE(texVector(ev))},\\quad ${C.ccdT('t')} = ${C.x('\\tilde x')} - p_i = ${C.ccdT(texVector(tv))}`,
          },
          { key: 'axis', tex: `a = ${texVector(axis)}` },
          {
            key: 'update',
            tex: `\\varphi = \\operatorname{atan2}\\big(a\\cdot(${C.ccdE('e_\\perp')}\\times ${C.ccdT('t_\\perp')}),\\ ${C.ccdE('e_\\perp')}\\cdot ${C.ccdT('t_\\perp')}\\big) = ${hl(C.d(`${num((e.angle * 180) / Math.PI)}^\\circ`))}`,
          },
          { key: 'theta', tex: `\\theta_i \\leftarrow \\theta_i + \\varphi` },
          errRow,
        ],
      };
    }
    case 'two-joint-phase': {
      const rows: FormulaRow[] = [{ text: w.twoJointRow(w.phases[e.phase] ?? e.phase, jointName(String(e.joint))) }];
      let explain: string;
      if (e.phase === 'bend') {
        explain = w.twoJointBend;
        rows.push({
          key: 'update',
          tex: `\\cos\\beta = \\frac{l_{01}^2 + l_{12}^2 - \\|l_{0x}\\|^2}{2\\,l_{01}\\,l_{12}} = ${hl(num(e.cosBeta, 4))}`,
        });
        rows.push({ tex: `l_{01} = ${num(e.l01)},\\ l_{12} = ${num(e.l12)},\\ \\|l_{0x}\\| = ${num(e.l0x)}` });
      } else if (e.phase === 'align') {
        explain = w.twoJointAlign;
        rows.push({
          key: 'update',
          tex: t().explain.tex.turn(texVector(e.axis), hl(C.d(`${num((e.angle * 180) / Math.PI)}^\\circ`))),
        });
      } else {
        explain = w.twoJointTwist;
        rows.push({ key: 'update', tex: t().explain.tex.twist(hl(C.d(`${num((e.angle * 180) / Math.PI)}^\\circ`))) });
      }
      rows.push(errRow);
      return { explain, rows };
    }
    default:
      return describeIterative(trace, e, prev, problem, errRow, n);
  }
}

type IterativeEvent = Exclude<TraceEvent, { type: 'start' | 'end' | 'ccd-joint' | 'two-joint-phase' }>;

/** GD, GN, LM and line-search events: J, r, Δθ and the method's own numbers. */
function describeIterative(
  trace: Trace,
  e: IterativeEvent,
  prev: TraceEvent | null,
  problem: Problem,
  errRow: FormulaRow,
  n: number,
): EventDescription {
  const rows: FormulaRow[] = [];
  const dTheta = e.type === 'line-search' ? null : e.dTheta;
  const lin = e.type === 'line-search' ? null : jr(e);
  const Jtex = lin ? C.J(texMatrix(lin.J, lin.rows, n, 3)) : C.J('J');
  const rtex = lin ? C.r(texVector(lin.r)) : C.r('r');
  // Δθ is in radians (metres for a translation), though poses are shown in degrees: say so.
  const unit = problem.dofs.every((k) => problem.skeleton.dofKind[k] === 0) ? '\\,\\text{rad}' : '';
  const dtex = dTheta ? `${C.d(texVector(dTheta))}${unit}` : C.d('\\Delta\\theta');
  let explain: string;
  const w = t().explain;
  if (e.type === 'line-search') {
    explain = w.lineSearchExplain;
    rows.push({ text: w.lineSearchRow(String(e.iteration), textNumber(e.evaluation, 3), e.accepted) });
    rows.push({
      key: 'formula',
      tex: `F(\\theta - \\alpha g) \\le F(\\theta) + c\\, g^{\\mathsf T}${C.d('\\Delta\\theta')}`,
    });
    rows.push({
      key: 'update',
      tex: `\\alpha = ${hl(num(e.alpha))}:\\quad ${num(e.F, 4)} ${e.accepted ? '\\le' : '>'} ${num(e.F0, 4)} + (${num(e.bound - e.F0)}) = ${num(e.bound, 4)}`,
    });
  } else if (e.type === 'gd-iteration') {
    explain = w.gdExplain;
    rows.push({ text: w.iterationRow(String(e.iteration), eventLabel(e)) });
    rows.push({ key: 'formula', tex: `${C.d('\\Delta\\theta')} = -\\alpha\\, ${C.J('J')}^{\\mathsf T} ${C.r('r')}` });
    rows.push({ key: 'update', tex: `${hl(dtex)} = -${hl(num(e.alpha))}\\, ${Jtex}^{\\mathsf T} ${rtex}` });
    // The gradient itself, which the step only scales.
    const g = `${C.J('J')}^{\\mathsf T}${C.r('r')}`;
    rows.push({ key: 'gradient', tex: `${g} = ${texVector(e.g)},\\quad \\|${g}\\| = ${num(e.gradientNorm)}` });
  } else if (e.type === 'gn-iteration') {
    const right = e.pseudoinverse === 'right';
    explain = right ? w.gnRightExplain : w.gnLeftExplain;
    rows.push({ text: w.iterationRow(String(e.iteration), eventLabel(e)) });
    rows.push({
      key: 'formula',
      tex: right
        ? `${C.d('\\Delta\\theta')} = -${C.J('J')}^{\\mathsf T}(${C.J('J')}${C.J('J')}^{\\mathsf T})^{-1} ${C.r('r')}`
        : `${C.d('\\Delta\\theta')} = -(${C.J('J')}^{\\mathsf T}${C.J('J')})^{-1}${C.J('J')}^{\\mathsf T} ${C.r('r')}`,
    });
    rows.push({ key: 'update', tex: `${C.J('J')} = ${Jtex},\\quad ${C.r('r')} = ${rtex}` });
    rows.push({ key: 'step', tex: `${C.d('\\Delta\\theta')} = ${hl(dtex)}` });
    {
      // The J this step used (at the step's start), which is what (JᵀJ)⁻¹ amplified.
      rows.push({
        key: 'conditioning',
        tex: w.tex.thisStep(
          `${C.J('J')}:\\ \\sigma_{\\min} = ${num(e.sigmaMin)},\\ \\operatorname{cond}(${C.J('J')}) = ${num(e.cond)}${e.singular ? w.tex.singular : ''}`,
        ),
      });
    }
  } else {
    explain = w.lmExplain;
    const D = typeof trace.options.scaling === 'string' ? trace.options.scaling : 'identity';
    const Dtex = D === 'marquardt' ? 'D^2 = \\operatorname{diag}(J^{\\mathsf T}J)' : 'D = I';
    rows.push({ text: w.iterationRow(String(e.iteration), eventLabel(e)) });
    rows.push({
      key: 'formula',
      tex: `(${C.J('J')}^{\\mathsf T}${C.J('J')} + ${C.lambda('\\lambda')} D^{\\mathsf T}D)\\,${C.d('\\Delta\\theta')} = -${C.J('J')}^{\\mathsf T}${C.r('r')},\\quad ${Dtex}`,
    });
    rows.push({ key: 'update', tex: `${C.J('J')} = ${Jtex},\\quad ${C.r('r')} = ${rtex}` });
    rows.push({
      key: 'lambda',
      tex: `${C.lambda('\\lambda')} = ${hl(C.lambda(num(e.lambda)))},\\quad \\|D${C.d('\\Delta\\theta')}\\| = ${num(e.mu)}`,
    });
    rows.push({ key: 'step', tex: `${C.d('\\Delta\\theta')} = ${dtex}` });
    rows.push({
      key: 'rho',
      tex: `${C.rho('\\rho')} = \\frac{F(\\theta) - F(\\theta + ${C.d('\\Delta\\theta')})}{L(0) - L(${C.d('\\Delta\\theta')})} = \\frac{${num(e.actual)}}{${num(e.predicted)}} = ${hl(C.rho(num(e.rho)))}`,
    });
    rows.push({
      key: 'accepted',
      tex: e.accepted
        ? w.tex.accepted(`\\theta \\leftarrow \\theta + ${C.d('\\Delta\\theta')}`)
        : w.tex.rejectedGrows(C.lambda('\\lambda')),
    });
  }
  void prev;
  // J, r and Δθ above are at the iteration's start; the error is the one it leaves.
  rows.push({ ...errRow, tex: w.tex.then(errRow.tex ?? '') });
  return { explain, rows };
}

/** σ_min, σ_max and cond(J) of a pose (see playground/conditioning.ts). */
export interface ConditioningNumbers {
  readonly sigmaMin: number;
  readonly sigmaMax: number;
  readonly cond: number;
  /** Yoshikawa's w (analysis/manipulability.ts); absent where it is not known. */
  readonly manipulability?: { readonly w: number; readonly volume: number | null; readonly tall: boolean };
}

/** Above this cond(J), a pose is called nearly singular in the hint. */
const NEARLY_SINGULAR = 100;

/**
 * The conditioning of J at the pose shown, with what it means for the step: the
 * effector moves σ per radian along the ellipsoid's axes, so undoing a residual along
 * the shortest axis takes a joint step 1/σ_min times as large. Gauss–Newton takes
 * it (and overshoots); LM's λ adds to every σ² and keeps the step bounded.
 */
export function describeConditioning(c: ConditioningNumbers, solver?: SolverKind): FormulaRow[] {
  const w = t().explain;
  const rows: FormulaRow[] = [
    { text: w.conditioningRow },
    {
      key: 'pose-conditioning',
      tex: `${C.e(`\\sigma_{\\min}(${C.J('J')}) = ${num(c.sigmaMin)}`)},\\quad \\sigma_{\\max}(${C.J('J')}) = ${num(c.sigmaMax)}`,
    },
    {
      key: 'cond',
      tex: `\\operatorname{cond}(${C.J('J')}) = \\frac{\\sigma_{\\max}}{\\sigma_{\\min}} = ${C.e(num(c.cond))}`,
    },
  ];
  if (c.manipulability) rows.push(manipulabilityRow(c.manipulability));
  let hint: string;
  if (!(c.sigmaMax > 0)) hint = w.jZero;
  else if (!Number.isFinite(c.cond) || c.sigmaMin <= 1e-12 * c.sigmaMax) hint = w.jLostRank;
  else if (c.cond > NEARLY_SINGULAR) hint = w.nearlySingular(textNumber(1 / c.sigmaMin, 2));
  else hint = w.wellConditioned(solver === 'gn' || solver === 'lm');
  rows.push({ key: 'conditioning-hint', hint: true, text: hint });
  return rows;
}

/** Yoshikawa's w = √det(J Jᵀ) = Π σ_i; for a tall J (det(J Jᵀ) = 0 always) the volume √det(JᵀJ) instead. */
function manipulabilityRow(w: NonNullable<ConditioningNumbers['manipulability']>): FormulaRow {
  const J = C.J('J');
  if (w.tall && w.volume !== null) {
    return {
      key: 'manipulability',
      tex: `w = \\sqrt{\\det(${J}${J}^\\top)} = 0 ${t().explain.tex.jTall},\\quad \\sqrt{\\det(${J}^\\top${J})} = \\textstyle\\prod_i \\sigma_i = ${num(w.volume)}`,
    };
  }
  return {
    key: 'manipulability',
    tex: `w = \\sqrt{\\det(${J}${J}^\\top)} = \\textstyle\\prod_i \\sigma_i = ${num(w.w)}`,
  };
}

const _m = new Float64Array(9);
const _mp = new Float64Array(9);
const _mr = new Float64Array(9);

function texMat3(m: ArrayLike<number>): string {
  // Column-major m[c·3 + r] to a row-major 3 × 3.
  const rm = [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
  return texMatrix(rm, 3, 3, 3);
}

/**
 * FK for the active joint i with parent j:  Q_i = Q_j R_i  and  p_i = p_j + Q_j l_i,
 * with the numbers of the current pose; R_i (what the slider changes) is highlighted.
 */
export function describeFk(skeleton: Skeleton, fk: FkState, i: number, activeDof: number): FormulaRow[] {
  const joint = skeleton.joints[i];
  const par = joint.parent;
  mat3FromQuat(_m, fk.Q.subarray(4 * i, 4 * i + 4));
  mat3FromQuat(_mr, fk.R.subarray(4 * i, 4 * i + 4));
  const w = t().explain;
  const parent = par >= 0 ? String(par) : null;
  const rows: FormulaRow[] = [
    { text: w.fkJointRow(String(i), joint.name, parent, par >= 0 ? skeleton.joints[par].name : '') },
  ];
  const dofs = joint.dofs.map((d) => `\\theta_{${d.index + 1}}`).join(',');
  const sub = `{${i}}`,
    psub = `{${par}}`;
  if (par < 0) {
    rows.push({ key: 'Q', tex: `Q_${sub} = R_${sub} = ${hl(texMat3(_mr))}` });
    rows.push({ key: 'p', tex: `p_${sub} = l_${sub} = ${texVector(fk.p.subarray(3 * i, 3 * i + 3))}` });
  } else {
    mat3FromQuat(_mp, fk.Q.subarray(4 * par, 4 * par + 4));
    rows.push({ key: 'Qformula', tex: `Q_${sub} = Q_${psub}\\,R_${sub}${dofs ? `(${dofs})` : ''}` });
    rows.push({ key: 'Q', tex: `${texMat3(_m)} = ${texMat3(_mp)}\\,${hl(texMat3(_mr))}` });
    rows.push({ key: 'pformula', tex: `p_${sub} = p_${psub} + Q_${psub}\\, l_${sub}` });
    rows.push({
      key: 'p',
      tex: `${texVector(fk.p.subarray(3 * i, 3 * i + 3))} = ${texVector(fk.p.subarray(3 * par, 3 * par + 3))} + Q_${psub} ${texVector(fk.t.subarray(3 * i, 3 * i + 3))}`,
    });
  }
  if (activeDof >= 0 && skeleton.dofs[activeDof].joint === i) {
    rows.push({ hint: true, text: w.sliderChanged(skeleton.dofs[activeDof].name, String(i)) });
  } else rows.push({ hint: true, text: w.pickJoint });
  return rows;
}
