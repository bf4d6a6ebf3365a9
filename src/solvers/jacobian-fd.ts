/**
 * The Jacobian by finite differences of f(θ) itself (pin included), column c:
 *   forward:  J_c ≈ (r(θ + h e_c) − r(θ)) / h            error O(h) + O(ε/h)
 *   central:  J_c ≈ (r(θ + h e_c) − r(θ − h e_c)) / 2h   error O(h²) + O(ε/h)
 * Same layout as jacobian.ts: 3m × n, row-major, rows weighted. The step h is a
 * parameter, and `fdErrorCurve` gives the error against h for a lesson's plot (the
 * V shape of truncation against rounding error).
 */
import { createEvaluator, evaluate, evaluateFk, effectorPositions, type Evaluator } from './kinematics';
import { createGeometricJacobian, geometricJacobian } from './jacobian';
import type { Problem } from './problem';
import type { Pin } from './reroot';

export type FdMode = 'forward' | 'central';

export interface FdJacobian {
  readonly problem: Problem;
  /** Its own evaluator (sharing the pin), so the caller's FK state is untouched. */
  readonly ev: Evaluator;
  readonly theta: Float64Array;
  readonly f: Float64Array;
  readonly rPlus: Float64Array;
  readonly rMinus: Float64Array;
}

export function createFdJacobian(problem: Problem, theta0: ArrayLike<number>, pin?: Pin | null): FdJacobian {
  const m = problem.m;
  return {
    problem,
    ev: createEvaluator(problem, theta0, pin),
    theta: new Float64Array(problem.skeleton.dofCount),
    f: new Float64Array(m),
    rPlus: new Float64Array(m),
    rMinus: new Float64Array(m),
  };
}

/** J at θ by finite differences with step h (default 1e-6, central). Never allocates. */
export function fdJacobian(
  fd: FdJacobian,
  theta: ArrayLike<number>,
  J: Float64Array,
  h = 1e-6,
  mode: FdMode = 'central',
): Float64Array {
  const { problem, ev, f, rPlus, rMinus } = fd;
  const { m, n, dofs } = problem;
  const th = fd.theta;
  for (let k = 0; k < th.length; k++) th[k] = theta[k];
  if (mode === 'forward') evaluate(ev, th, f, rMinus);
  for (let c = 0; c < n; c++) {
    const k = dofs[c];
    const t0 = th[k];
    th[k] = t0 + h;
    evaluate(ev, th, f, rPlus);
    let denom = h;
    if (mode === 'central') {
      th[k] = t0 - h;
      evaluate(ev, th, f, rMinus);
      denom = 2 * h;
    }
    th[k] = t0;
    for (let i = 0; i < m; i++) J[i * n + c] = (rPlus[i] - rMinus[i]) / denom;
  }
  return J;
}

export interface FdErrorPoint {
  readonly h: number;
  /** max |J_fd − J_geometric| over all entries. */
  readonly error: number;
}

/**
 * The finite-difference error against h, measured against the geometric Jacobian,
 * for each step in `hs` (a lesson helper; allocates).
 */
export function fdErrorCurve(
  problem: Problem,
  theta: ArrayLike<number>,
  hs: readonly number[],
  mode: FdMode = 'central',
): FdErrorPoint[] {
  const fd = createFdJacobian(problem, theta);
  const ev = createEvaluator(problem, theta, fd.ev.pin);
  const size = problem.m * problem.n;
  const Jg = new Float64Array(size),
    Jf = new Float64Array(size);
  const f = new Float64Array(problem.m);
  evaluateFk(ev, theta);
  effectorPositions(ev, f);
  geometricJacobian(createGeometricJacobian(problem), ev, theta, f, Jg);
  return hs.map((h) => {
    fdJacobian(fd, theta, Jf, h, mode);
    let error = 0;
    for (let i = 0; i < size; i++) error = Math.max(error, Math.abs(Jf[i] - Jg[i]));
    return { h, error };
  });
}
