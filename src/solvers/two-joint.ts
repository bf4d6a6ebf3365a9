/**
 * Two-joint analytic IK, in the lecture's three steps. Joint 0 is the base (A, the
 * shoulder or hip), joint 1 its descendant B that is the effector joint's parent (the
 * elbow or knee), and x the effector point (the wrist or ankle), with l₀₁ = p₁ − p₀,
 * l₁₂ = x − p₁ and l₀ₓ = x̃ − p₀:
 *
 *  1. bend: turn B so that |l₀₂| = |l₀ₓ|. For a ball joint the bend is about the
 *     normal of the arm's plane, by the interior angle the law of cosines gives,
 *       cos β = (|l₀₁|² + |l₁₂|² − |l₀ₓ|²) / (2 |l₀₁| |l₁₂|);
 *     for a hinge it is about the hinge axis a, solving  u · R_a(φ) v = |l₀₁||l₁₂| cos β
 *     for φ (u = p₀ − p₁, v = x − p₁), which has two solutions, the two elbows.
 *  2. align: turn A about l₀₂ × l₀ₓ by the angle between them, so l₀₂ points at x̃.
 *     A hinge base turns about its own axis instead, by the angle that brings l₀₂
 *     closest to l₀ₓ (exact when the target lies in its plane of motion).
 *  3. twist: turn A about l₀ₓ until the elbow lies on the side of a pole (hint)
 *     direction, or on the opposite side for the other elbow solution. A hinge base
 *     cannot twist; there the pole already chose between the two bends in step 1.
 *
 * When the hinge axes cannot realise the pose (a target out of a planar arm's plane,
 * a distance the hinge cannot make), each step does the best it can about its axis
 * and the status is 'unreachable' with the point reached. A target beyond the reach
 * is approached stretched (d clamped to |l₀₁| + |l₁₂|), one inside the inner radius
 * folded (d clamped to ||l₀₁| − |l₁₂||): status 'unreachable' with the nearest point.
 *
 * Ball joints get their Euler DOFs back from the new local rotation in the joint's
 * own order; joint limits, when on, clamp each DOF after each step. Only A's and B's
 * rotations change. As a Solver it does all three steps in one iteration and reports
 * one event per step, so record() and playback treat it like the iterative methods.
 */
import type { CommonOptions, EventSink, Solver, SolverState } from './solver';
import { assertTargets, ProblemError, type Problem, type Vec3Tuple } from './problem';
import { snapshot } from './run';
import { classifyLinks, hingePlane, type Reachability } from './reachability';
import { clampDofs, dofWorldAxis, eulerIntoTheta, jointRotationInfo, type JointRotationInfo } from './joint-dofs';
import { createFkState, forwardKinematics, pointToWorld, type FkState } from '../kinematics/fk';
import {
  angleAbout,
  anyPerpendicular,
  cross,
  dot,
  norm,
  normalize,
  perp,
  rotate,
  sub,
  tuple,
  wrap,
} from './two-joint-vectors';

export type ElbowSolution = 'toward-pole' | 'away-from-pole';

export interface TwoJointOptions extends CommonOptions {
  /**
   * A world direction the elbow should point toward (seen from the base, across
   * l₀ₓ). Default null: the elbow's direction in θ₀, so the elbow keeps its side.
   */
  readonly pole?: readonly [number, number, number] | null;
  /** Which of the two elbow solutions: on the pole's side (default) or the mirror one. */
  readonly elbow?: ElbowSolution;
}

export interface TwoJointState extends SolverState {
  readonly fk: FkState;
  readonly A: JointRotationInfo;
  readonly B: JointRotationInfo;
  readonly options: Required<TwoJointOptions>;
  /** The pole direction used (the default resolved at init or reset). */
  readonly pole: Vec3Tuple;
  /** Classification of the target against |l₀₁|, |l₁₂| after the solve (null before). */
  reach: Reachability | null;
  /** After an unreachable solve: the reachable point nearest the target (null otherwise). */
  nearest: Vec3Tuple | null;
}

const EPS = 1e-12;
const _p0 = new Float64Array(3),
  _p1 = new Float64Array(3),
  _x = new Float64Array(3);
const _u = new Float64Array(3),
  _v = new Float64Array(3),
  _w = new Float64Array(3);
const _a = new Float64Array(3),
  _n = new Float64Array(3),
  _t = new Float64Array(3);
const _q = new Float64Array(4),
  _r = new Float64Array(4);
// Private to chooseBend, which runs while the temporaries above hold values.
const _ax = new Float64Array(3),
  _lx = new Float64Array(3),
  _cv = new Float64Array(3),
  _ce = new Float64Array(3);

function isAncestor(parents: Int32Array, a: number, b: number): boolean {
  for (let j = parents[b]; j >= 0; j = parents[j]) if (j === a) return true;
  return false;
}

function effectorError(s: TwoJointState): number {
  const e = s.problem.effectors[0];
  pointToWorld(s.fk, e.joint, e.point, s.f);
  return e.weight * Math.hypot(s.f[0] - e.target[0], s.f[1] - e.target[1], s.f[2] - e.target[2]);
}

function refresh(s: TwoJointState): void {
  forwardKinematics(s.problem.skeleton, s.theta, s.fk);
  s.error = effectorError(s);
}

/**
 * Turns joint `info` by φ about the unit world axis n, keeping its parent still:
 * a hinge adds φ to its angle (n must be its axis); a ball gets R' = Q_parentᵀ R_n(φ) Q
 * written back as Euler angles in its order. Limits (when on) clamp the DOFs.
 * Returns whether a limit clamped a value.
 */
function turnJoint(s: TwoJointState, info: JointRotationInfo, n: ArrayLike<number>, phi: number): boolean {
  const { skeleton } = s.problem;
  if (info.kind === 'hinge') {
    s.theta[info.dofs[0]] += phi;
  } else {
    const { Q } = s.fk;
    const j = info.joint,
      par = skeleton.parents[j];
    const h = Math.sin(0.5 * phi);
    // Δ = (sin(φ/2) n, cos(φ/2));  _r = Δ Q_j
    const dx = n[0] * h,
      dy = n[1] * h,
      dz = n[2] * h,
      dw = Math.cos(0.5 * phi);
    const bx = Q[4 * j],
      by = Q[4 * j + 1],
      bz = Q[4 * j + 2],
      bw = Q[4 * j + 3];
    _r[0] = dx * bw + dw * bx + dy * bz - dz * by;
    _r[1] = dy * bw + dw * by + dz * bx - dx * bz;
    _r[2] = dz * bw + dw * bz + dx * by - dy * bx;
    _r[3] = dw * bw - dx * bx - dy * by - dz * bz;
    // R' = Q_parentᵀ (Δ Q_j); a root's parent is the world.
    if (par >= 0) {
      const ax = -Q[4 * par],
        ay = -Q[4 * par + 1],
        az = -Q[4 * par + 2],
        aw = Q[4 * par + 3];
      const x = _r[0],
        y = _r[1],
        z = _r[2],
        w = _r[3];
      _q[0] = ax * w + aw * x + ay * z - az * y;
      _q[1] = ay * w + aw * y + az * x - ax * z;
      _q[2] = az * w + aw * z + ax * y - ay * x;
      _q[3] = aw * w - ax * x - ay * y - az * z;
    } else {
      _q.set(_r);
    }
    eulerIntoTheta(_q, 0, info.order as Exclude<typeof info.order, ''>, s.theta, info.dofs);
  }
  const clamped = s.problem.limits ? clampDofs(skeleton, s.theta, info.dofs) : false;
  refresh(s);
  return clamped;
}

/** World axis of a hinge joint's DOF: Q_parent a (its own rotation leaves a fixed). */
function hingeAxis(s: TwoJointState, info: JointRotationInfo, out: Float64Array): Float64Array {
  const { skeleton } = s.problem;
  const par = skeleton.parents[info.joint];
  if (par >= 0) dofWorldAxis(skeleton, s.theta, info.dofs[0], s.fk.Q, 4 * par, out, 0);
  else dofWorldAxis(skeleton, s.theta, info.dofs[0], [0, 0, 0, 1], 0, out, 0);
  return out;
}

function readPoints(s: TwoJointState): void {
  const { p } = s.fk;
  const A = s.A.joint,
    B = s.B.joint;
  _p0[0] = p[3 * A];
  _p0[1] = p[3 * A + 1];
  _p0[2] = p[3 * A + 2];
  _p1[0] = p[3 * B];
  _p1[1] = p[3 * B + 1];
  _p1[2] = p[3 * B + 2];
  _x[0] = s.f[0];
  _x[1] = s.f[1];
  _x[2] = s.f[2];
}

/** Step 1: bend B so that |l₀₂| = clamp(|l₀ₓ|, ||l₀₁| − |l₁₂||, |l₀₁| + |l₁₂|). */
function bend(s: TwoJointState, sink?: EventSink): void {
  readPoints(s);
  const target = s.problem.effectors[0].target;
  sub(_u, _p0, _p1); // u = p₀ − p₁ = −l₀₁
  sub(_v, _x, _p1); // v = x − p₁ = l₁₂
  const l01 = norm(_u),
    l12 = norm(_v);
  sub(_t, target, _p0); // l₀ₓ
  let d = norm(_t);
  // A hinge base can only swing l₀₂ about its axis a, keeping l₀₂·a: the nearest it can
  // come is at the distance d² = |l₀ₓ − (l₀ₓ·a) a|² + (l₀₂·a)², which is |l₀ₓ| for a target
  // in its plane of motion (exact for a planar arm, whose axes are parallel).
  if (s.A.kind === 'hinge') {
    hingeAxis(s, s.A, _a);
    const xa = dot(_t, _a),
      l02a = (_x[0] - _p0[0]) * _a[0] + (_x[1] - _p0[1]) * _a[1] + (_x[2] - _p0[2]) * _a[2];
    d = Math.sqrt(Math.max(0, d * d - xa * xa + l02a * l02a));
  }
  // The distance the arm can make: d_c = clamp(d, |l₀₁ − l₁₂|, l₀₁ + l₁₂).
  const dc = Math.min(l01 + l12, Math.max(Math.abs(l01 - l12), d));
  // Law of cosines: d_c² = l₀₁² + l₁₂² − 2 l₀₁ l₁₂ cos β, β the interior angle at B.
  const cosBeta = l01 * l12 > 0 ? Math.max(-1, Math.min(1, (l01 * l01 + l12 * l12 - dc * dc) / (2 * l01 * l12))) : 1;
  const interiorBefore = l01 * l12 > 0 ? Math.acos(Math.max(-1, Math.min(1, dot(_u, _v) / (l01 * l12)))) : 0;
  // Axis: a hinge's own; for a ball the normal of the arm's plane, or of the plane
  // with the pole when the arm is straight.
  if (s.B.kind === 'hinge') hingeAxis(s, s.B, _a);
  else {
    cross(_a, _u, _v);
    if (!(normalize(_a) > EPS * Math.max(1, l01 * l12))) {
      cross(_a, _u, s.pole);
      if (!(normalize(_a) > EPS)) anyPerpendicular(_a, _u);
    }
  }
  // u · R_a(φ) v = α + β cos φ + γ sin φ with α = (u·a)(v·a), β = u⊥·v⊥, γ = a·(v⊥ × u⊥);
  // it must equal c = l₀₁ l₁₂ cos β_interior (= (l₀₁² + l₁₂² − d_c²)/2).
  const c = l01 * l12 * cosBeta;
  const alpha = dot(_u, _a) * dot(_v, _a);
  perp(_n, _u, _a);
  perp(_w, _v, _a);
  const beta = dot(_n, _w);
  cross(_t, _w, _n);
  const gamma = dot(_a, _t);
  const Rc = Math.hypot(beta, gamma);
  let phi = 0;
  let realisable = true;
  let candidates: [number, number] = [0, 0];
  if (Rc > EPS * Math.max(1, l01 * l12)) {
    const ratio = (c - alpha) / Rc;
    if (Math.abs(ratio) > 1 + 1e-12) realisable = false;
    const base = Math.atan2(gamma, beta);
    const delta = Math.acos(Math.max(-1, Math.min(1, ratio)));
    candidates = [wrap(base + delta), wrap(base - delta)];
    phi = chooseBend(s, candidates);
  } else if (Math.abs(c - alpha) > 1e-9 * Math.max(1, l01 * l12)) {
    realisable = false;
  }
  const clamped = turnJoint(s, s.B, _a, phi);
  if (sink) {
    const interiorAfter =
      l01 * l12 > 0 ? Math.acos(Math.max(-1, Math.min(1, dot(sub(_u, _p0, _p1), sub(_v, s.f, _p1)) / (l01 * l12)))) : 0;
    sink(
      snapshot(s, 'two-joint-phase', {
        endsIteration: false,
        phase: 'bend',
        joint: s.problem.skeleton.joints[s.B.joint].name,
        jointKind: s.B.kind,
        l01,
        l12,
        l0x: d,
        reach: dc,
        cosBeta,
        interiorBefore,
        interiorAfter,
        axis: tuple(_a),
        angle: phi,
        candidates,
        realisable,
        clamped,
      }),
    );
  }
}

/**
 * Picks one of the two bend angles. With a ball base the twist (step 3) will place
 * the elbow, so the smaller turn wins. With a hinge base the elbow's side is fixed by
 * the bend: simulate steps 1–2 for each and keep the elbow on the pole's side.
 */
function chooseBend(s: TwoJointState, candidates: [number, number]): number {
  const [c0, c1] = candidates;
  const smaller = Math.abs(c0) <= Math.abs(c1) ? c0 : c1;
  if (s.A.kind !== 'hinge') return smaller;
  const target = s.problem.effectors[0].target;
  hingeAxis(s, s.A, _ax);
  sub(_lx, target, _p0); // l₀ₓ, normalised below
  if (!(normalize(_lx) > 0)) return smaller;
  const sign = s.options.elbow === 'away-from-pole' ? -1 : 1;
  // h⊥ = sign (h − (h·x̂) x̂): the pole across l₀ₓ.
  perp(_ce, s.pole, _lx);
  const hx = sign * _ce[0],
    hy = sign * _ce[1],
    hz = sign * _ce[2];
  const score = (phi: number) => {
    // x' = p₁ + R_a(φ) v;  l₀₂ = x' − p₀;  ψ aligns l₀₂ with l₀ₓ about A's axis.
    rotate(_cv, _a, phi, _v);
    _cv[0] += _p1[0] - _p0[0];
    _cv[1] += _p1[1] - _p0[1];
    _cv[2] += _p1[2] - _p0[2];
    const psi = angleAbout(_ax, _cv, _lx);
    // The elbow after the alignment, e = R_a(ψ)(p₁ − p₀), across l₀ₓ, against h⊥.
    rotate(_cv, _ax, psi, sub(_cv, _p1, _p0));
    perp(_cv, _cv, _lx);
    return _cv[0] * hx + _cv[1] * hy + _cv[2] * hz;
  };
  const s0 = score(c0),
    s1 = score(c1);
  if (Math.abs(s0 - s1) <= 1e-12 * Math.max(1, Math.abs(s0), Math.abs(s1))) return smaller;
  return s0 > s1 ? c0 : c1;
}

/** Step 2: turn A so that l₀₂ points along l₀ₓ. */
function align(s: TwoJointState, sink?: EventSink): void {
  readPoints(s);
  const target = s.problem.effectors[0].target;
  const l02 = tuple(sub(_u, _x, _p0));
  const l0x = tuple(sub(_v, target, _p0));
  let phi = 0;
  if (s.A.kind === 'hinge') {
    hingeAxis(s, s.A, _a);
    phi = angleAbout(_a, _u, _v);
  } else {
    const a = norm(_u),
      b = norm(_v);
    cross(_a, _u, _v);
    const sn = normalize(_a);
    if (a > EPS && b > EPS) {
      // The angle between l₀₂ and l₀ₓ: atan2(|l₀₂ × l₀ₓ|, l₀₂ · l₀ₓ).
      phi = Math.atan2(sn, dot(_u, _v));
      // Antiparallel: any axis perpendicular to l₀₂ turns it by π onto l₀ₓ.
      if (!(sn > EPS * a * b)) {
        if (phi > 1) anyPerpendicular(_a, _u);
        else phi = 0;
      }
    } else {
      _a[0] = 1;
      _a[1] = 0;
      _a[2] = 0;
    }
  }
  const clamped = turnJoint(s, s.A, _a, phi);
  sink?.(
    snapshot(s, 'two-joint-phase', {
      endsIteration: false,
      phase: 'align',
      joint: s.problem.skeleton.joints[s.A.joint].name,
      jointKind: s.A.kind,
      l02,
      l0x,
      axis: tuple(_a),
      angle: phi,
      clamped,
    }),
  );
}

/** Step 3: twist A about l₀ₓ so that the elbow lies toward (or away from) the pole. */
function twist(s: TwoJointState, sink?: EventSink): void {
  readPoints(s);
  const target = s.problem.effectors[0].target;
  sub(_a, target, _p0);
  const lx = normalize(_a);
  const sign = s.options.elbow === 'away-from-pole' ? -1 : 1;
  let phi = 0;
  let applied = false;
  let clamped = false;
  if (s.A.kind !== 'hinge' && lx > EPS) {
    sub(_u, _p1, _p0); // the elbow seen from the base
    _v[0] = sign * s.pole[0];
    _v[1] = sign * s.pole[1];
    _v[2] = sign * s.pole[2];
    perp(_n, _u, _a);
    perp(_w, _v, _a);
    // ψ = atan2(x̂ · (e⊥ × h⊥), e⊥ · h⊥): zero when the elbow or the pole lies on l₀ₓ.
    if (norm(_n) > EPS * Math.max(1, norm(_u)) && norm(_w) > EPS) phi = angleAbout(_a, _u, _v);
    clamped = turnJoint(s, s.A, _a, phi);
    applied = true;
  }
  sink?.(
    snapshot(s, 'two-joint-phase', {
      endsIteration: true,
      phase: 'twist',
      joint: s.problem.skeleton.joints[s.A.joint].name,
      jointKind: s.A.kind,
      axis: tuple(_a),
      pole: tuple(s.pole),
      elbow: s.options.elbow,
      angle: phi,
      applied,
      clamped,
      elbowPosition: [s.fk.p[3 * s.B.joint], s.fk.p[3 * s.B.joint + 1], s.fk.p[3 * s.B.joint + 2]],
    }),
  );
}

function finish(s: TwoJointState): void {
  readPoints(s);
  const { p } = s.fk;
  const A = s.A.joint,
    B = s.B.joint;
  // |l₀₁| and |l₁₂| do not change with the rotations, so the final pose gives them.
  const l01 = Math.hypot(p[3 * B] - p[3 * A], p[3 * B + 1] - p[3 * A + 1], p[3 * B + 2] - p[3 * A + 2]);
  const l12 = Math.hypot(s.f[0] - p[3 * B], s.f[1] - p[3 * B + 1], s.f[2] - p[3 * B + 2]);
  const target = s.problem.effectors[0].target;
  // Two parallel hinges keep x in a plane (reachability.ts): the same decision as the iterative solvers'.
  const plane =
    s.A.kind === 'hinge' && s.B.kind === 'hinge'
      ? hingePlane([hingeAxis(s, s.A, _ax).slice(), hingeAxis(s, s.B, _a).slice()], [_p0, _p1, _x])
      : null;
  const links = { center: tuple(_p0), min: [l01, l12], max: [l01, l12], pivots: [A, B], effector: tuple(s.f), plane };
  s.reach = classifyLinks(links, target);
  if (s.error <= s.options.tolerance) {
    s.status = 'converged';
    s.nearest = null;
  } else {
    s.status = 'unreachable';
    s.nearest = s.reach.reachable ? tuple(s.f) : s.reach.nearest;
  }
}

/** The default pole: the elbow's direction from the base, p₁ − p₀, in the current FK. */
function defaultPole(s: TwoJointState): void {
  const { p } = s.fk;
  const A = s.A.joint,
    B = s.B.joint;
  const o = s.options.pole;
  for (let i = 0; i < 3; i++) s.pole[i] = o ? o[i] : p[3 * B + i] - p[3 * A + i];
}

/** Makes a used state start again from θ₀ (same problem, its target as it is now), allocating nothing. */
function reset(s: TwoJointState, theta0: ArrayLike<number>): TwoJointState {
  if (theta0.length !== s.theta.length)
    throw new ProblemError(`θ₀ has ${theta0.length} values; the skeleton has ${s.theta.length} DOFs`);
  assertTargets(s.problem);
  for (let k = 0; k < theta0.length; k++) s.theta[k] = theta0[k];
  refresh(s);
  defaultPole(s);
  s.iteration = 0;
  s.status = 'running';
  s.reach = null;
  s.nearest = null;
  return s;
}

export const twoJoint: Solver<TwoJointOptions, TwoJointState> & { reset: typeof reset } = {
  kind: 'two-joint',
  defaults(options = {}) {
    return {
      maxIterations: 1,
      tolerance: options.tolerance ?? 1e-6,
      pole: options.pole ?? null,
      elbow: options.elbow ?? 'toward-pole',
    };
  },
  init(problem: Problem, theta0, options = {}) {
    const { skeleton } = problem;
    if (problem.effectors.length !== 1)
      throw new ProblemError(`two-joint IK solves one effector, not ${problem.effectors.length}`);
    if (problem.pinnedBase)
      throw new ProblemError('two-joint IK needs the base to be an ancestor of the effector (its grandparent)');
    const eff = problem.effectors[0];
    const B = skeleton.parents[eff.joint];
    const A = problem.base;
    if (B < 0 || B === A || !isAncestor(skeleton.parents, A, B)) {
      throw new ProblemError(
        `two-joint IK needs the base to be an ancestor of "${eff.name}"'s parent (e.g. its grandparent); "${skeleton.joints[A].name}" is not`,
      );
    }
    const infoA = jointRotationInfo(skeleton, A),
      infoB = jointRotationInfo(skeleton, B);
    for (const info of [infoA, infoB]) {
      if (info.kind === 'dofs') {
        throw new ProblemError(
          `two-joint IK needs ball joints (three Euler rotations) or hinges; "${skeleton.joints[info.joint].name}" has ${info.dofs.length} rotation DOF(s) of another kind`,
        );
      }
    }
    if (theta0.length !== skeleton.dofCount)
      throw new ProblemError(`θ₀ has ${theta0.length} values; the skeleton has ${skeleton.dofCount} DOFs`);
    for (let k = 0; k < theta0.length; k++) {
      if (!Number.isFinite(theta0[k]))
        throw new ProblemError(`θ₀[${k}] (${skeleton.dofs[k].name}) is not a finite number`);
    }
    const opts = this.defaults(options);
    if (opts.pole && !opts.pole.every(Number.isFinite)) throw new ProblemError('pole must be three finite numbers');
    if (!(opts.tolerance >= 0)) throw new ProblemError('tolerance must be a non-negative number');
    assertTargets(problem);
    const fk = createFkState(skeleton);
    const theta = Float64Array.from(theta0);
    forwardKinematics(skeleton, theta, fk);
    const s: TwoJointState = {
      problem,
      theta,
      f: new Float64Array(3),
      iteration: 0,
      error: 0,
      status: 'running',
      fk,
      A: infoA,
      B: infoB,
      options: opts,
      pole: [0, 0, 0],
      reach: null,
      nearest: null,
    };
    s.error = effectorError(s);
    // Default pole: the elbow's direction from the base at θ₀.
    defaultPole(s);
    return s;
  },
  reset,
  step(s, sink) {
    if (s.status !== 'running') return;
    s.iteration++;
    bend(s, sink);
    align(s, sink);
    twist(s, sink);
    finish(s);
  },
};
