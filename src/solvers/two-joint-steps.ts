/**
 * The two-joint solver's three steps (bend, align, twist; see two-joint.ts) and the
 * classification of the pose they reach.
 */
import type { EventSink } from './solver';
import type { TwoJointState } from './two-joint-state';
import { snapshot } from './run';
import { classifyLinks, hingePlane } from './reachability';
import { hingeAxis, turnJoint } from './two-joint-turn';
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
// Private to chooseBend, which runs while the temporaries above hold values.
const _ax = new Float64Array(3),
  _lx = new Float64Array(3),
  _cv = new Float64Array(3),
  _ce = new Float64Array(3);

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
export function bend(s: TwoJointState, sink?: EventSink): void {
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
export function align(s: TwoJointState, sink?: EventSink): void {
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
export function twist(s: TwoJointState, sink?: EventSink): void {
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

export function finish(s: TwoJointState): void {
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
