/**
 * The query of the analysis routes (#/race, #/theta-space, #/basin), shared so a link
 * reads the same on each: chain=<preset id>, target=x,y,z (metres), theta0=a,b,…
 * (degrees, one per DOF), and the view's own keys. Bad values throw an error naming
 * the key and what was expected; the route shows it in the page.
 */
import { chainPreset, DEFAULT_CHAIN, type ChainPreset } from '../explain/chains';
import { toRadians } from '../kinematics/units';
import { createProblem, type Problem } from '../solvers/problem';
import { t } from '../i18n';

export interface AnalysisRouteState {
  readonly preset: ChainPreset;
  readonly problem: Problem;
  readonly target: [number, number, number];
  /** θ₀ in radians, one per DOF of the skeleton. */
  readonly theta0: Float64Array;
  readonly theta0Deg: number[];
}

function numbers(q: URLSearchParams, key: string, count?: number): number[] | null {
  const raw = q.get(key);
  if (raw === null || raw === '') return null;
  const parts = raw.split(',');
  const vals = parts.map((s) => Number(s));
  if (parts.some((s) => s.trim() === '') || !vals.every(Number.isFinite))
    throw new Error(t().analysis.notNumbers(key, raw));
  if (count !== undefined && vals.length !== count)
    throw new Error(t().analysis.countNumbers(key, raw, String(count), String(vals.length)));
  return vals;
}

export function readAnalysisState(q: URLSearchParams, defaultChain = DEFAULT_CHAIN): AnalysisRouteState {
  const preset = chainPreset(q.get('chain') ?? defaultChain);
  const t = numbers(q, 'target', 3) ?? [...preset.target];
  const target: [number, number, number] = [t[0], t[1], t[2]];
  const theta0Deg = numbers(q, 'theta0', preset.skeleton.dofCount) ?? [...preset.theta0Deg];
  const theta0 = Float64Array.from(theta0Deg, (d, k) =>
    preset.skeleton.dofs[k].kind === 'rotation' ? toRadians(d) : d,
  );
  const problem = createProblem({
    skeleton: preset.skeleton,
    effectors: [{ joint: preset.effector, target }],
    base: preset.base,
  });
  return { preset, problem, target, theta0, theta0Deg };
}

/** 4 decimals for metres, 2 for degrees: readable in a slide, stable when re-read. */
export const fmtMetres = (v: number) => String(Math.round(v * 1e4) / 1e4 + 0);
export const fmtDegrees = (v: number) => String(Math.round(v * 100) / 100 + 0);

/** θ (radians, metres) as a link's theta0: degrees for a rotation DOF, metres for a translation. */
export function theta0Text(preset: ChainPreset, theta: ArrayLike<number>): string {
  return preset.skeleton.dofs
    .map((d, k) => (d.kind === 'rotation' ? fmtDegrees((theta[k] * 180) / Math.PI) : fmtMetres(theta[k])))
    .join(',');
}
