/**
 * The formula panel for one Levenberg–Marquardt trial in the trust-region form, with its
 * numbers: the constrained model the lesson writes,
 *   min_Δθ L(Δθ) = ½‖r + JΔθ‖²  subject to  ‖DΔθ‖ ≤ μ,
 * beside the damped normal equations the lecture writes,
 *   (JᵀJ + λDᵀD) Δθ = −Jᵀr,
 * which give the same step when λ is the constraint's Lagrange multiplier: λ = 0 when the
 * Gauss–Newton step fits inside μ, else the λ of the secular equation ‖DΔθ(λ)‖ = μ, solved
 * to the relative tolerance σ (so ‖DΔθ‖ ≤ (1 + σ)μ). Then the gain ratio
 *   ρ = (F(θ) − F(θ + Δθ)) / (L(0) − L(Δθ))
 * and the radius rule: ρ < ρ_low: μ ← μ_shrink · min(μ, ‖DΔθ‖); ρ > ρ_high: μ ← max(μ, μ_grow ‖DΔθ‖).
 */
import type { LmTrialEvent } from '../trace/trace';
import { palette } from './palette';
import { colored, texNumber, texVector, type FormulaRow } from './tex';
import { t } from '../i18n';

const J = (s: string) => colored(palette.jacobian, s);
const r = (s: string) => colored(palette.residual, s);
const d = (s: string) => colored(palette.step, s);
const lam = (s: string) => colored(palette.lambda, s);
const rho = (s: string) => colored(palette.rho, s);
const num = (v: unknown, digits = 4) => (typeof v === 'number' ? texNumber(v, digits) : '\\text{--}');
const opt = (o: Readonly<Record<string, unknown>>, key: string, fallback: number) =>
  typeof o[key] === 'number' ? o[key] : fallback;

/** How ‖DΔθ‖ stands to μ: inside, on it to rounding, or over it within the secular tolerance σ. */
export function radiusRelation(
  stepNorm: number,
  radius: number,
  sigma: number,
): 'inside' | 'within-tolerance' | 'over' {
  if (stepNorm <= radius * (1 + 1e-12)) return 'inside';
  return stepNorm <= (1 + sigma) * radius * (1 + 1e-12) ? 'within-tolerance' : 'over';
}

/** The rows for trial `e` of a trust-region solve run with `options` (the trace's, after defaults). */
export function trustRegionRows(
  e: LmTrialEvent,
  options: Readonly<Record<string, unknown>>,
  mark: (key: string, tex: string) => string,
): FormulaRow[] {
  const sigma = opt(options, 'secularTolerance', 0.1);
  const mu = e.radius;
  const yn = e.mu;
  const DDt = e.scaling === 'marquardt' ? 'D^2 = \\operatorname{diag}(J^{\\mathsf T}J)' : 'D = I';
  const Dd = `\\|D${d('\\Delta\\theta')}\\|`;
  const rows: FormulaRow[] = [
    { text: t().explain.trustRegionRow(String(e.iteration), e.accepted) },
    {
      key: 'constrained',
      tex: t().explain.tex.lessonForm(
        `\\min_{${d('\\Delta\\theta')}} L(${d('\\Delta\\theta')}) = \\tfrac12\\|${r('r')} + ${J('J')}${d('\\Delta\\theta')}\\|^2`,
        mark('\\|D\\Delta\\theta\\| \\le \\mu', `${Dd} \\le ${mark('\\mu', '\\mu')}`),
      ),
    },
    {
      key: 'damped',
      tex: t().explain.tex.lectureForm(
        `(${J('J')}^{\\mathsf T}${J('J')} + ${mark('\\lambda', lam('\\lambda'))} D^{\\mathsf T}D)\\,${d('\\Delta\\theta')} = -${J('J')}^{\\mathsf T}${r('r')},\\quad ${DDt}`,
      ),
    },
  ];
  const relation = radiusRelation(yn, mu, sigma);
  const bound =
    relation === 'inside'
      ? `\\le ${mark('\\mu', '\\mu')} = ${num(mu)}`
      : relation === 'within-tolerance'
        ? `\\le (1 + \\sigma)\\,${mark('\\mu', '\\mu')} = ${num((1 + sigma) * mu)}\\quad (${mark('\\mu', '\\mu')} = ${num(mu)},\\ \\sigma = ${num(sigma)})`
        : `> (1 + \\sigma)\\,${mark('\\mu', '\\mu')} = ${num((1 + sigma) * mu)}`;
  rows.push({ key: 'radius', tex: `${Dd} = ${num(yn)} ${bound}` });
  rows.push({
    key: 'lambda',
    tex:
      e.lambda === 0
        ? `${lam('\\lambda')} = 0:\\ ${t().explain.tex.gnFits('\\mu')}`
        : `${lam('\\lambda')} = ${lam(num(e.lambda, 3))}:\\ ${t().explain.tex.toTolerance(`\\|D${d('\\Delta\\theta')}(${lam('\\lambda')})\\| = \\mu`, '\\sigma')}`,
  });
  rows.push({
    key: 'step',
    tex: `${d('\\Delta\\theta')} = ${d(texVector(e.dTheta))},\\quad D = \\operatorname{diag}${texVector(e.D)}`,
  });
  rows.push({
    key: 'rho',
    tex: `${mark('\\rho', rho('\\rho'))} = \\frac{F(\\theta) - F(\\theta + ${d('\\Delta\\theta')})}{L(0) - L(${d('\\Delta\\theta')})} = \\frac{${num(e.actual, 3)}}{${num(e.predicted, 3)}} = ${rho(num(e.rho, 3))}`,
  });
  if (!e.clipped) {
    // For a step of (JᵀJ + λDᵀD)Δθ = −g:  L(0) − L(Δθ) = −gᵀΔθ − ½‖JΔθ‖² = ½(λ‖DΔθ‖² − gᵀΔθ)
    let gd = 0;
    for (let c = 0; c < e.dTheta.length; c++) gd += (e.g[c] ?? 0) * e.dTheta[c];
    rows.push({
      key: 'predicted',
      tex: `L(0) - L(${d('\\Delta\\theta')}) = \\tfrac12\\big(${lam('\\lambda')}\\,${Dd}^2 - (${J('J')}^{\\mathsf T}${r('r')})^{\\mathsf T}${d('\\Delta\\theta')}\\big) = ${num(0.5 * (e.lambda * yn * yn - gd), 3)}`,
    });
  }
  const lo = opt(options, 'rhoLow', 0.25),
    hi = opt(options, 'rhoHigh', 0.75);
  const grow = opt(options, 'muGrow', 2),
    shrink = opt(options, 'muShrink', 0.25);
  const next = num(e.radiusNext);
  const rule =
    e.rho < lo
      ? `${rho('\\rho')} < ${num(lo)}:\\ \\mu \\leftarrow ${num(shrink)} \\min(\\mu, ${Dd}) = ${next}`
      : e.rho > hi
        ? `${rho('\\rho')} > ${num(hi)}:\\ \\mu \\leftarrow \\max(\\mu, ${num(grow)}\\,${Dd}) = ${next}`
        : `${num(lo)} \\le ${rho('\\rho')} \\le ${num(hi)}:\\ ${t().explain.tex.muStays('\\mu', next)}`;
  rows.push({ key: 'radius-next', tex: rule });
  rows.push({
    key: 'accepted',
    tex: e.accepted
      ? t().explain.tex.accepted(`\\theta \\leftarrow \\theta + ${d('\\Delta\\theta')}`)
      : t().explain.tex.rejected,
  });
  return rows;
}
