/**
 * The formula panel of a lesson step: the step's formula with the numbers of the event
 * at the cursor, and the terms the step highlights (`highlight.terms`, written as in
 * the lesson: Q_0, R_1, Q_0^T, p_{i+1}) on a pale background.
 *
 *  - FK root to leaf, per joint j with parent k:  p_j = p_k + Q_k l_k,  Q_j = Q_k R_j;
 *  - FK leaf to root, per joint j:               x ← l_k + R_j x;
 *  - rotations:  R_j = Q_kᵀ Q_j  and, relative to a joint m,  R_j^m = Q_mᵀ Q_j;
 *  - reachability: r_min ≤ ‖x̃ − p_base‖ ≤ r_max;  the Jacobian: J = ∂f/∂θ, column by column;
 *  - the solvers' update formulas come from the playground's describeEvent, so the
 *    page says the same thing in both places.
 */
import { mat3FromQuat } from '../../kinematics/rotation';
import type { Skeleton } from '../../kinematics/skeleton';
import type { LessonTrace, StepState } from '../../lessons';
import type {
  BatchLessonTrace,
  ClipLessonTrace,
  FkJointRecord,
  FkLeafLessonTrace,
  FkLeafStartRecord,
  FkLeafStepRecord,
  FkStartRecord,
  BatchStartRecord,
  BatchTargetRecord,
  ClipFrameRecord,
  RaceLessonTrace,
  RaceRecord,
} from '../../lessons/trace';
import type { Problem } from '../../solvers/problem';
import type { TraceEvent } from '../../trace/trace';
import { conditioningAt } from '../../analysis/conditioning';
import { chainReach } from '../../explain/chains';
import { describeEvent } from '../../explain/describe';
import { matrixOf } from '../../explain/event-overlay';
import { eulerAxesRows } from '../../explain/euler-rows';
import { palette } from '../../explain/palette';
import type { FormulaRow } from '../../explain/tex';
import { colored, texMatrix, texNumber, texVector } from '../../explain/tex';
import { isNums } from '../../trace/fields';
import { batchStanding, raceOver, raceStanding } from './standings';
import { solverFormula } from './solver-formulas';
import { t } from '../../i18n';
import { jointName, statusWord, valueWord } from '../../explain/words';

export interface FormulaContext {
  readonly state: StepState;
  readonly trace: LessonTrace;
  readonly cursor: number;
  readonly skeleton: Skeleton;
  readonly problem?: Problem;
  readonly terms: readonly string[];
}

export interface FormulaContent {
  /** A sentence on what the method does at this event (plain text). */
  readonly explain: string;
  readonly rows: FormulaRow[];
}

/** "Q_{0}^{\mathsf T}", "Q_0^T" and "Q_{0}^T" all name the same term. */
export function termKey(t: string): string {
  return t.replace(/\\mathsf\s*/g, '').replace(/[{}\s\\]/g, '');
}

const _m = new Float64Array(9);
/** Entries below 1e-12 of the largest are rounding noise: R_y(90°) l gives (0, 0, −1), not (2.2×10⁻¹⁶, 0, −1). */
function snapNoise(v: readonly number[]): number[] {
  let max = 0;
  for (const x of v) if (Number.isFinite(x)) max = Math.max(max, Math.abs(x));
  return v.map((x) => (Math.abs(x) < 1e-12 * max ? 0 : x));
}
const vec = (v: unknown) => (isNums(v) ? texVector(snapNoise(v)) : '\\text{--}');
/** A rotation that is written as a matrix (not I or R_x(…)), which needs a row of its own. */
const isMatrixTex = (tex: string) => tex.startsWith('\\begin');
const deg = (rad: number) => `${texNumber((rad * 180) / Math.PI, 4)}^\\circ`;

/**
 * A rotation as the reader would write it: I, R_z(45°) for a turn about one world
 * axis, otherwise its 3 × 3 matrix.
 */
export function texRotation(q: unknown): string {
  if (!isNums(q) || q.length !== 4) return '\\text{--}';
  const [x, y, z, w] = q;
  const s = Math.hypot(x, y, z);
  if (s < 1e-12) return 'I';
  // angle = 2 atan2(|v|, w); a single-axis turn names that axis.
  const angle = 2 * Math.atan2(s, w);
  const axes: [number, string][] = [
    [x, 'x'],
    [y, 'y'],
    [z, 'z'],
  ];
  const only = axes.filter(([c]) => Math.abs(c) > 1e-12);
  if (only.length === 1) return `R_${only[0][1]}(${deg(Math.sign(only[0][0]) * angle)})`;
  mat3FromQuat(_m, q);
  // Column-major m[c·3 + r] to row-major.
  const rm = [_m[0], _m[3], _m[6], _m[1], _m[4], _m[7], _m[2], _m[5], _m[8]];
  return texMatrix(snapNoise(rm), 3, 3, 3);
}

export function lessonFormula(ctx: FormulaContext): FormulaContent | null {
  const { state, trace } = ctx;
  const formula = state.view.formula;
  // A race or batch has no formula of its own: its rows are the contestants' numbers.
  if (formula === 'none' && trace.kind !== 'race' && trace.kind !== 'batch') return null;
  const marked = new Set(ctx.terms.map(termKey));
  /** A term, highlighted when the step names it. */
  const T = (key: string, tex: string) =>
    marked.has(termKey(key)) ? `\\colorbox{#fff0c2}{$\\displaystyle ${tex}$}` : tex;
  const e = trace.events[ctx.cursor];
  if (!e) return null;
  if (trace.kind === 'race') return raceRows(trace, trace.events[ctx.cursor]);
  if (trace.kind === 'batch') return batchRows(trace, trace.events[ctx.cursor]);
  if (trace.kind === 'clip') return clipRows(trace, trace.events[ctx.cursor]);
  if (trace.kind === 'fk') return fkRows(ctx, trace.events[ctx.cursor], T);
  if (trace.kind === 'fk-leaf-to-root') return leafRows(ctx, trace, trace.events[ctx.cursor], T);
  const solve = trace.solve;
  if (!solve || !ctx.problem) return null;
  const ev = solve.events[ctx.cursor];
  if (!ev) return null;
  const prev = ctx.cursor > 0 ? solve.events[ctx.cursor - 1] : null;
  const base = describeEvent(solve, ev, prev, ctx.problem);
  const rows: FormulaRow[] = [];
  let explain = base.explain;
  const own = solverFormula(formula, solve, ev, ctx.problem, T);
  if (own) {
    // The method's own rows, then the error the event leaves.
    rows.push(...own.rows, ...base.rows.filter((row) => row.key === 'error'));
    explain = own.explain;
  } else if (formula === 'jacobian') {
    const j = jacobianRows(ctx, ev, T);
    rows.push(...j.rows);
    explain = j.explain;
  } else {
    if (formula === 'reachability') rows.push(...reachRows(ctx, T));
    rows.push(...base.rows);
  }
  if (state.view.overlays.includes('manipulability')) {
    const c = conditioningAt(ctx.problem, ev.theta);
    // At the pose shown (after the step), which is not the J the step used: say so.
    rows.push({
      key: 'conditioning',
      tex: t().explain.tex.atPoseShown(
        `\\sigma_{\\min}(J) = ${texNumber(c.sigmaMin)},\\quad \\operatorname{cond}(J) = ${texNumber(c.cond)}`,
      ),
    });
  }
  return { explain, rows };
}

type Mark = (key: string, tex: string) => string;

function fkRows(ctx: FormulaContext, e: FkStartRecord | FkJointRecord, T: Mark): FormulaContent {
  const { skeleton, state } = ctx;
  const rows: FormulaRow[] = [];
  const relTo = state.run.relativeTo;
  const rotations = state.view.formula === 'rotations' || state.view.formula === 'relative-rotation';
  if (e.type === 'start') {
    const theta = isNums(e.theta) ? e.theta : [];
    const shown = theta.map((v, k) =>
      skeleton.dofs[k]?.kind === 'translation' ? `${texNumber(v)}\\,\\text{m}` : deg(v),
    );
    rows.push({ text: t().lesson.formulas.rootToLeaf });
    rows.push({
      key: 'formula',
      tex: rotations
        ? `${T('Q_i', 'Q_i')} = ${T('Q_{i-1}', 'Q_{i-1}')}\\,${T('R_i', 'R_i')} \\iff ${T('R_i', 'R_i')} = ${T('Q_{i-1}^T', 'Q_{i-1}^{\\mathsf T}')}\\,${T('Q_i', 'Q_i')}`
        : `${T('Q_i', 'Q_i')} = ${T('Q_{i-1}', 'Q_{i-1}')}\\,${T('R_i', 'R_i')},\\qquad ${T('p_{i+1}', 'p_{i+1}')} = ${T('p_i', 'p_i')} + ${T('Q_i', 'Q_i')}\\,${T('l_i', 'l_i')}`,
    });
    if (shown.length) rows.push({ key: 'theta', tex: `\\theta = (${shown.join(',\\ ')})` });
    return {
      explain: t().lesson.formulas.fkStartExplain,
      rows,
    };
  }
  const j = e.joint;
  const k = e.parent;
  const name = e.name;
  const w = t().lesson.formulas;
  rows.push({
    text:
      k < 0
        ? w.fkRoot(String(j), jointName(name))
        : w.fkJoint(String(j), jointName(name), String(k), jointName(skeleton.joints[k]?.name ?? '?')),
  });
  const J = `{${j}}`,
    K = `{${k}}`;
  if (k < 0) {
    rows.push({ key: 'Q', tex: `${T(`Q_${j}`, `Q_${J}`)} = ${T(`R_${j}`, `R_${J}`)} = ${texRotation(e.Q)}` });
    rows.push({ key: 'p', tex: `${T(`p_${j}`, `p_${J}`)} = ${vec(e.p)}` });
  } else {
    rows.push({
      key: 'pformula',
      tex: `${T(`p_${j}`, `p_${J}`)} = ${T(`p_${k}`, `p_${K}`)} + ${T(`Q_${k}`, `Q_${K}`)}\\,${T(`l_${k}`, `l_${K}`)}`,
    });
    // A parent orientation that is a 3 × 3 matrix stays a symbol here (its matrix is in the Q row), so the row fits.
    const Qk = texRotation(e.Qparent);
    rows.push({ key: 'p', tex: `${vec(e.p)} = ${vec(e.pParent)} + ${isMatrixTex(Qk) ? `Q_${K}` : Qk}\\,${vec(e.l)}` });
    const Q = texRotation(e.Q);
    const product = `${T(`Q_${j}`, `Q_${J}`)} = ${T(`Q_${k}`, `Q_${K}`)}\\,${T(`R_${j}`, `R_${J}`)} = ${texRotation(e.Qparent)}\\,${texRotation(e.R)}`;
    // A 3 × 3 result on the same line overflows the panel: it gets a line of its own.
    if (isMatrixTex(Q)) {
      rows.push({ key: 'Qformula', tex: product });
      rows.push({ key: 'Q', tex: `${T(`Q_${j}`, `Q_${J}`)} = ${Q}` });
    } else rows.push({ key: 'Qformula', tex: `${product} = ${Q}` });
  }
  if (rotations && k >= 0) {
    rows.push({
      key: 'recovered',
      tex: `${T(`R_${j}`, `R_${J}`)} = ${T(`Q_${k}^T`, `Q_${K}^{\\mathsf T}`)}\\,${T(`Q_${j}`, `Q_${J}`)} = ${texRotation(e.Rrecovered)}`,
    });
  }
  if (relTo !== undefined && e.Rrel !== undefined) {
    const m = skeleton.joints.findIndex((x) => x.name === relTo);
    const M = `{${m}}`;
    // The step is about this row: it goes first, under the joint's title, where a
    // short panel still shows it (the FK rows below are the context).
    rows.splice(1, 0, {
      key: 'relative',
      tex: `${T(`R_${j}^${m}`, `R_${J}^${M}`)} = ${T(`Q_${m}^T`, `Q_${M}^{\\mathsf T}`)}\\,${T(`Q_${j}`, `Q_${J}`)} = ${texRotation(e.Rrel)}\\quad${t().explain.tex.relativeTo(relTo.replace(/[^A-Za-z0-9 _-]/g, ''))}`,
    });
  }
  return {
    explain: k < 0 ? w.fkRootExplain : w.fkJointExplain,
    rows,
  };
}

function leafRows(
  ctx: FormulaContext,
  trace: FkLeafLessonTrace,
  e: FkLeafStartRecord | FkLeafStepRecord,
  T: Mark,
): FormulaContent {
  const { skeleton } = ctx;
  const rows: FormulaRow[] = [];
  if (e.type === 'start') {
    rows.push({ text: t().lesson.formulas.leafStart(jointName(String(e.name))) });
    rows.push({
      key: 'formula',
      tex: `${T('x', 'x')} \\leftarrow ${T('l_{i-1}', 'l_{i-1}')} + ${T('R_i', 'R_i')}\\,${T('x', 'x')}`,
    });
    rows.push({ key: 'x', tex: `${T('x_0', 'x_0')} = ${vec(e.x)}` });
    return {
      explain: t().lesson.formulas.leafStartExplain,
      rows,
    };
  }
  const j = e.joint;
  const k = skeleton.parents[j];
  const J = `{${j}}`,
    K = `{${k}}`;
  rows.push({
    text: t().lesson.formulas.leafStep(
      String(j),
      jointName(String(e.name)),
      k >= 0 ? jointName(skeleton.joints[k].name) : null,
    ),
  });
  // The root has no parent bone: its own position p_0 takes the place of l_{k} (not "l_{-1}").
  const L = k >= 0 ? T(`l_${k}`, `l_${K}`) : T(`p_${j}`, `p_${J}`);
  rows.push({ key: 'formula', tex: `${T('x', 'x')} \\leftarrow ${L} + ${T(`R_${j}`, `R_${J}`)}\\,${T('x', 'x')}` });
  rows.push({ key: 'x', tex: `${vec(e.x)} = ${vec(e.l)} + ${texRotation(e.R)}\\,${vec(e.xBefore)}` });
  if (ctx.cursor === trace.events.length - 1) {
    rows.push({ key: 'check', tex: t().explain.tex.rootToLeaf(`p_k + Q_k x_0 = ${vec(trace.summary.xRootToLeaf)}`) });
  }
  return {
    explain: t().lesson.formulas.leafStepExplain,
    rows,
  };
}

function reachRows(ctx: FormulaContext, T: Mark): FormulaRow[] {
  const { problem, state } = ctx;
  if (!problem || !state.target) return [];
  const eff = problem.effectors[0].joint;
  const { rMin, rMax } = chainReach(problem.skeleton, problem.base, eff);
  const d = Math.hypot(state.target[0], state.target[1], state.target[2]);
  const w = t().lesson.formulas;
  const where = d > rMax ? w.outsideReach : d < rMin ? w.insideHole : w.inBand;
  return [
    {
      key: 'reach',
      tex: `${T('r_{min}', 'r_{\\min}')} = ${texNumber(rMin)} \\le ${T('\\|\\tilde x - p_0\\|', '\\|\\tilde x - p_0\\|')} = ${texNumber(d)} \\le ${T('r_{max}', 'r_{\\max}')} = ${texNumber(rMax)}`,
    },
    { hint: true, text: where },
  ];
}

function jacobianRows(ctx: FormulaContext, e: TraceEvent, T: Mark): FormulaContent {
  const problem = ctx.problem!;
  const { n, m } = problem;
  const J = 'J' in e ? matrixOf(e.J, m, n) : null;
  const o = ctx.trace.solve?.options ?? {};
  const method = String(o.jacobian ?? 'geometric');
  const w = t().lesson.formulas;
  const methodText =
    method === 'fd'
      ? w.finiteDifferences(String(o.fdMode ?? 'central'), String(o.fdStep ?? 1e-6))
      : method === 'ad' || method === 'autodiff'
        ? w.autodiff
        : w.geometric;
  const rows: FormulaRow[] = [{ text: w.jacobianAt(String(e.iteration), methodText) }];
  const col = (k: number) => colored(palette.jacobian, `\\frac{\\partial f}{\\partial \\theta_{${k + 1}}}`);
  rows.push({
    key: 'formula',
    tex: `${T('J', colored(palette.jacobian, 'J'))} = \\begin{bmatrix}${Array.from({ length: Math.min(n, 6) }, (_, k) => col(k)).join('&')}${n > 6 ? '&\\cdots' : ''}\\end{bmatrix}`,
  });
  rows.push({
    key: 'column',
    tex: t().explain.tex.hinge(`${T('J_i', 'J_i')} = ${T('a_i', 'a_i')} \\times (${T('x', 'x')} - ${T('p_i', 'p_i')})`),
  });
  // The pose J was taken at: the start of its iteration.
  const at = ctx.trace.solve?.events[ctx.cursor - 1]?.theta ?? e.theta;
  rows.push(...eulerAxesRows(ctx.skeleton, at, T));
  if (J)
    rows.push({
      key: 'J',
      tex: `${T('J', colored(palette.jacobian, 'J'))} = ${colored(palette.jacobian, texMatrix(snapNoise(Array.from(J.slice(0, 3 * n))), 3, n, 4))}`,
    });
  const explain = method === 'geometric' ? w.geometricExplain : method === 'fd' ? w.fdExplain : w.adExplain;
  return { explain, rows };
}

const pct = (v: unknown) => (typeof v === 'number' ? `${Math.round(v * 100)}\\%` : '--');

/** A race: one row per contestant, at the shared position of the cursor. */
function raceRows(trace: RaceLessonTrace, e: RaceRecord): FormulaContent {
  const rows: FormulaRow[] = [];
  const w = t().lesson.formulas;
  const align = String(trace.summary.align);
  rows.push({ text: w.raceAfter(String(e.x), align) });
  for (const n of trace.summary.contestants) {
    const c = raceStanding(e, n);
    if (!c) continue;
    const how = c.done
      ? t().explain.tex.raceDone(statusWord(String(c.status)), Number(c.iterations))
      : t().explain.tex.raceRunning(String(c.iteration));
    rows.push({
      key: `race-${n}`,
      tex: `\\text{${n.replace(/_/g, '-')}}:\\ \\|r\\| = ${texNumber(c.error, 3)}\\quad ${how}`,
    });
  }
  const ranking = trace.summary.ranking;
  if (ranking && raceOver(e, trace.summary.contestants)) {
    rows.push({ hint: true, text: w.raceRanking(ranking.map(valueWord).join(', '), align) });
  }
  return {
    explain: w.raceExplain,
    rows,
  };
}

/** A batch: one row per contestant, the running totals after the cursor's target. */
function batchRows(trace: BatchLessonTrace, e: BatchStartRecord | BatchTargetRecord): FormulaContent {
  const rows: FormulaRow[] = [];
  const count = trace.summary.count;
  const k = e.type === 'batch-target' ? e.index : 0;
  const w = t().lesson.formulas;
  rows.push({ text: k === 0 ? w.batchStart(String(count)) : w.batchAfter(String(k), String(count)) });
  if (e.type === 'batch-target' && k > 0) {
    for (const n of trace.summary.contestants) {
      const c = batchStanding(e, n);
      if (!c) continue;
      const mean = texNumber(c.meanIterations, 3);
      rows.push({
        key: `batch-${n}`,
        tex: `\\text{${n.replace(/_/g, '-')}}:\\ ${t().explain.tex.batch(pct(c.successRate), mean)}`,
      });
    }
  }
  const explain = w.batchExplain;
  return { explain, rows };
}

function clipRows(trace: ClipLessonTrace, e: ClipFrameRecord): FormulaContent {
  const n = trace.summary.frameCount;
  const time = typeof e.time === 'number' ? `, t = ${texNumber(e.time, 3)}\\,\\text{s}` : '';
  return {
    explain: t().lesson.formulas.clipExplain,
    rows: [{ key: 'frame', tex: `${t().explain.tex.frameOf(String(e.frame), String(n - 1))}${time}` }],
  };
}
