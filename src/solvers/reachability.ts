/**
 * Reachability, the lecture's figure of a chain's workspace: a chain of links with
 * lengths l_0 … l_{n−1} turning about ball joints reaches every point whose distance
 * d from its first joint satisfies
 *   r_in = max(0, l_max − Σ_{others} l)  ≤  d  ≤  r_out = Σ l.
 * Beyond r_out the target is unreachable (outside); inside r_in it is unreachable
 * (inside: the longest link cannot fold back far enough); strictly between, it is
 * reachable with two or more solutions (two elbow poses for two links in a plane,
 * a circle of them in space); on a boundary only the straight (d = r_out) or folded
 * (d = r_in) pose reaches it.
 *
 * The radii assume each pivot can point its link in any direction: ball joints. Joint
 * limits are not taken into account; the solvers report what those prevent.
 *
 * Parallel hinges: when every moving DOF that moves the effector is a rotation about one
 * world axis a (checked at the start pose; parallel axes stay parallel), the effector
 * keeps a · x and moves in the plane through its start perpendicular to a, within the
 * annulus r_in ≤ ρ ≤ r_out about the axis through p_0, the radii taken over the in-plane
 * link lengths |P l_i|, P = I − a aᵀ. The nearest point of that set is the target's
 * projection onto the plane clamped radially to the annulus (docs/solvers/outcome.md).
 *
 * Stretchable bones: a moving translation DOF along a link makes its length an
 * interval [a, b] = [L + (min − θ), L + (max − θ)] (clamped at 0) around its length L
 * at θ. The radii become r_out = Σ b and r_in = max(0, max_i (a_i − Σ_{j≠i} b_j)). A
 * moving translation that is not along its link bounds the length by L ± its range.
 */
import type { Problem, Vec3Tuple } from './problem';
import { createFkState, forwardKinematics, pointToWorld, type FkState } from '../kinematics/fk';
import { dofWorldAxis } from './joint-dofs';

export type ReachClass =
  | 'unreachable-outside'
  | 'unreachable-inside'
  | 'unreachable-off-plane'
  | 'boundary-outer'
  | 'boundary-inner'
  | 'reachable';

export interface ChainLinks {
  /** The first pivot p_0: the centre of the workspace (world). */
  readonly center: Vec3Tuple;
  /** Shortest and longest length of each link, pivot to pivot and the last pivot to the effector point. */
  readonly min: number[];
  readonly max: number[];
  /** Joint indices of the pivots (joints whose rotations move), base first. */
  readonly pivots: number[];
  /** The effector point in the world at θ (the fallback direction for a target on the centre). */
  readonly effector: Vec3Tuple;
  /** The plane of motion when every moving DOF is a hinge about one world axis (see the top), else null. */
  readonly plane: HingePlane | null;
}

/** Where a chain of parallel hinges keeps its effector: a plane and an annulus in it. */
export interface HingePlane {
  /** a: the hinges' common unit world axis. */
  readonly axis: Vec3Tuple;
  /** a · x of the effector: the plane a · x = height. */
  readonly height: number;
  /** The in-plane link lengths |P l_i|, P = I − a aᵀ. */
  readonly lengths: number[];
}

export interface Reachability {
  readonly class: ReachClass;
  /** Whether some pose puts the effector on the target (boundaries included). */
  readonly reachable: boolean;
  /** 'none' outside the workspace, 'one' on a boundary (straight or folded), 'several' strictly inside. */
  readonly solutions: 'none' | 'one' | 'several';
  readonly center: Vec3Tuple;
  /** d = ‖x̃ − p_0‖; for a hinge plane, ρ: the distance of x̃'s projection from the axis. */
  readonly distance: number;
  /** For a hinge plane: the signed distance a · x̃ − height of the target from the plane (else 0). */
  readonly offPlane: number;
  readonly inner: number;
  readonly outer: number;
  /** The reachable point nearest the target (the target itself when reachable). */
  readonly nearest: Vec3Tuple;
}

/** r_out = Σ b_i and r_in = max(0, max_i (a_i − Σ_{j≠i} b_j)) for link lengths in [a_i, b_i]. */
export function reachRadii(min: readonly number[], max: readonly number[] = min): { inner: number; outer: number } {
  // r_out = Σ l
  let outer = 0;
  for (const b of max) outer += b;
  // r_in = max(0, l_max − Σ others): with intervals, the worst case is the longest a_i against the others' b_j.
  let inner = 0;
  for (let i = 0; i < min.length; i++) {
    const others = outer - max[i];
    const r = Number.isFinite(others) ? min[i] - others : 0;
    if (r > inner) inner = r;
  }
  return { inner, outer };
}

/**
 * Classifies a distance d against radii [r_in, r_out]; `tol` is the boundary
 * tolerance (absolute, in the chain's units).
 */
export function classifyDistance(d: number, inner: number, outer: number, tol: number): ReachClass {
  if (d > outer + tol) return 'unreachable-outside';
  if (Math.abs(d - outer) <= tol) return 'boundary-outer';
  if (d < inner - tol) return 'unreachable-inside';
  if (Math.abs(d - inner) <= tol) return 'boundary-inner';
  return 'reachable';
}

/**
 * Classifies target x̃ against a chain with centre p_0 and link lengths, and gives
 * the nearest reachable point: p_0 + clamp(d, r_in, r_out) (x̃ − p_0)/d. A target on
 * the centre with r_in > 0 has no direction of its own; `fallback` (a world point,
 * e.g. the current effector) gives it, then +x.
 */
export function classifyTarget(
  center: ArrayLike<number>,
  min: readonly number[],
  max: readonly number[],
  target: ArrayLike<number>,
  options: { tolerance?: number; fallback?: ArrayLike<number> } = {},
): Reachability {
  const { inner, outer } = reachRadii(min, max);
  const tol = options.tolerance ?? 1e-9 * Math.max(1, Number.isFinite(outer) ? outer : 1);
  let dx = target[0] - center[0],
    dy = target[1] - center[1],
    dz = target[2] - center[2];
  const d = Math.hypot(dx, dy, dz);
  const cls = classifyDistance(d, inner, outer, tol);
  const reachable = cls !== 'unreachable-outside' && cls !== 'unreachable-inside';
  let nearest: Vec3Tuple = [target[0], target[1], target[2]];
  if (!reachable) {
    const r = cls === 'unreachable-outside' ? outer : inner;
    if (!(d > 0)) {
      const f = options.fallback;
      if (f) {
        dx = f[0] - center[0];
        dy = f[1] - center[1];
        dz = f[2] - center[2];
      }
      if (!(Math.hypot(dx, dy, dz) > 0)) {
        dx = 1;
        dy = 0;
        dz = 0;
      }
    }
    // x_near = p_0 + r (x̃ − p_0) / d
    // Scale by the largest component first: a tiny (subnormal) d has too few bits for a direction.
    const big = Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz));
    dx /= big;
    dy /= big;
    dz /= big;
    const unit = Math.hypot(dx, dy, dz);
    nearest = [center[0] + r * (dx / unit), center[1] + r * (dy / unit), center[2] + r * (dz / unit)];
  }
  const solutions = !reachable ? 'none' : cls === 'reachable' ? 'several' : 'one';
  const c: Vec3Tuple = [center[0], center[1], center[2]];
  return { class: cls, reachable, solutions, center: c, distance: d, offPlane: 0, inner, outer, nearest };
}

/** Unit vectors closer than this to parallel (|a × b| ≤ ε) count as one hinge axis. */
export const PARALLEL_TOLERANCE = 1e-9;

/**
 * The plane of motion of pivots `points` (then the effector point, last) turning about
 * world `axes`, one per moving DOF; null unless every axis is parallel to the first.
 */
export function hingePlane(
  axes: readonly ArrayLike<number>[],
  points: readonly ArrayLike<number>[],
): HingePlane | null {
  if (axes.length === 0) return null;
  const a0 = axes[0];
  const n0 = Math.hypot(a0[0], a0[1], a0[2]);
  if (!(n0 > 0)) return null;
  const ax = a0[0] / n0,
    ay = a0[1] / n0,
    az = a0[2] / n0;
  for (const b of axes) {
    const nb = Math.hypot(b[0], b[1], b[2]);
    // |a × b̂| ≤ ε
    const cx = ay * b[2] - az * b[1],
      cy = az * b[0] - ax * b[2],
      cz = ax * b[1] - ay * b[0];
    if (!(nb > 0) || Math.hypot(cx, cy, cz) > PARALLEL_TOLERANCE * nb) return null;
  }
  const lengths: number[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const p = points[i],
      q = points[i + 1];
    const vx = q[0] - p[0],
      vy = q[1] - p[1],
      vz = q[2] - p[2];
    // |P v| = |v − (a · v) a|
    const h = ax * vx + ay * vy + az * vz;
    lengths.push(Math.hypot(vx - h * ax, vy - h * ay, vz - h * az));
  }
  const x = points[points.length - 1];
  return { axis: [ax, ay, az], height: ax * x[0] + ay * x[1] + az * x[2], lengths };
}

/**
 * Classifies target x̃ against a hinge plane about the axis through p_0. With o the
 * axis's point in the plane and w = P(x̃ − o) the target's in-plane offset, ρ = ‖w‖,
 * h = a · x̃ − height: reachable when |h| ≤ tol and ρ is in [r_in, r_out]; the nearest
 * point is o + clamp(ρ, r_in, r_out) w/ρ (docs/solvers/outcome.md derives it).
 */
export function classifyPlanar(
  center: ArrayLike<number>,
  plane: HingePlane,
  target: ArrayLike<number>,
  options: { tolerance?: number; fallback?: ArrayLike<number> } = {},
): Reachability {
  const { inner, outer } = reachRadii(plane.lengths);
  const tol = options.tolerance ?? 1e-9 * Math.max(1, Number.isFinite(outer) ? outer : 1);
  const [ax, ay, az] = plane.axis;
  // o = p_0 + (height − a · p_0) a
  const lift = plane.height - (ax * center[0] + ay * center[1] + az * center[2]);
  const ox = center[0] + lift * ax,
    oy = center[1] + lift * ay,
    oz = center[2] + lift * az;
  const h = ax * target[0] + ay * target[1] + az * target[2] - plane.height;
  // w = (x̃ − o) − h a
  let wx = target[0] - ox - h * ax,
    wy = target[1] - oy - h * ay,
    wz = target[2] - oz - h * az;
  const rho = Math.hypot(wx, wy, wz);
  const radial = classifyDistance(rho, inner, outer, tol);
  const inAnnulus = radial !== 'unreachable-outside' && radial !== 'unreachable-inside';
  const reachable = inAnnulus && Math.abs(h) <= tol;
  const cls: ReachClass = reachable || !inAnnulus ? radial : 'unreachable-off-plane';
  let nearest: Vec3Tuple = [target[0], target[1], target[2]];
  if (!reachable) {
    const r = radial === 'unreachable-outside' ? outer : radial === 'unreachable-inside' ? inner : rho;
    if (!(rho > 0)) {
      const f = options.fallback;
      if (f) {
        const fh = ax * (f[0] - ox) + ay * (f[1] - oy) + az * (f[2] - oz);
        wx = f[0] - ox - fh * ax;
        wy = f[1] - oy - fh * ay;
        wz = f[2] - oz - fh * az;
      }
      if (!(Math.hypot(wx, wy, wz) > 0)) {
        const u = anyPerpendicular(ax, ay, az);
        wx = u[0];
        wy = u[1];
        wz = u[2];
      }
    }
    // x_near = o + clamp(ρ, r_in, r_out) w / ρ; scaled by the largest component first, as in classifyTarget.
    const big = Math.max(Math.abs(wx), Math.abs(wy), Math.abs(wz));
    wx /= big;
    wy /= big;
    wz /= big;
    const unit = Math.hypot(wx, wy, wz);
    nearest = [ox + r * (wx / unit), oy + r * (wy / unit), oz + r * (wz / unit)];
  }
  const solutions = !reachable ? 'none' : radial === 'reachable' ? 'several' : 'one';
  const c: Vec3Tuple = [center[0], center[1], center[2]];
  return { class: cls, reachable, solutions, center: c, distance: rho, offPlane: h, inner, outer, nearest };
}

/** A unit vector perpendicular to unit a: a × e for the basis vector e least aligned with a. */
function anyPerpendicular(ax: number, ay: number, az: number): Vec3Tuple {
  const e = Math.abs(ax) <= Math.abs(ay) && Math.abs(ax) <= Math.abs(az) ? 0 : Math.abs(ay) <= Math.abs(az) ? 1 : 2;
  const ex = e === 0 ? 1 : 0,
    ey = e === 1 ? 1 : 0,
    ez = e === 2 ? 1 : 0;
  const cx = ay * ez - az * ey,
    cy = az * ex - ax * ez,
    cz = ax * ey - ay * ex;
  const n = Math.hypot(cx, cy, cz);
  return [cx / n, cy / n, cz / n];
}

/**
 * The one reach decision for a path: the hinge plane's when the path has one, else the
 * distance test about p_0. `tolerance` is the boundary tolerance (default relative to the reach).
 */
export function classifyLinks(links: ChainLinks, target: ArrayLike<number>, tolerance?: number): Reachability {
  const options = { tolerance, fallback: links.effector };
  return links.plane
    ? classifyPlanar(links.center, links.plane, target, options)
    : classifyTarget(links.center, links.min, links.max, target, options);
}

const _x = new Float64Array(3);
const _y = new Float64Array(3);

/**
 * The links of effector e's chain at pose θ (default: the rest pose θ = 0). The path
 * runs from the base to the effector (through the common ancestor when the base is
 * pinned, see problem.ts); its pivots are the joints whose rotation DOFs move. The
 * distance between consecutive pivots does not depend on the rotations, so FK at any
 * θ gives the same lengths; only moving translation DOFs change them (see the top).
 */
export function chainLinks(problem: Problem, theta?: ArrayLike<number>, e = 0, fk?: FkState): ChainLinks {
  const { skeleton } = problem;
  const th = theta ?? new Float64Array(skeleton.dofCount);
  const state = forwardKinematics(skeleton, th, fk ?? createFkState(skeleton));
  const eff = problem.effectors[e];
  const path = pathJoints(problem, eff.joint);
  const moving = new Uint8Array(skeleton.dofCount);
  for (const k of problem.dofs) moving[k] = 1;
  const rotates = (j: number) => skeleton.joints[j].dofs.some((d) => d.kind === 'rotation' && moving[d.index]);
  pointToWorld(state, eff.joint, eff.point, _x);
  const effector: Vec3Tuple = [_x[0], _x[1], _x[2]];
  const pivots = path.filter(rotates);
  if (pivots.length === 0) return { center: effector, min: [], max: [], pivots, effector, plane: null };
  const pos = (j: number): Vec3Tuple => [state.p[3 * j], state.p[3 * j + 1], state.p[3 * j + 2]];
  const points = pivots.map(pos);
  points.push(effector);
  const min: number[] = [];
  const max: number[] = [];
  for (let i = 0; i + 1 < points.length; i++) {
    const a = points[i],
      b = points[i + 1];
    const vx = b[0] - a[0],
      vy = b[1] - a[1],
      vz = b[2] - a[2];
    const L = Math.hypot(vx, vy, vz);
    let lo = L,
      hi = L;
    // Moving translation DOFs on the link's segments: a segment between consecutive path
    // joints has the child's translations (the child is below the parent in the skeleton,
    // whichever way the path runs through it).
    const from = path.indexOf(pivots[i]);
    const to = i + 1 < pivots.length ? path.indexOf(pivots[i + 1]) : path.length - 1;
    for (let q = from; q < to; q++) {
      const j = skeleton.parents[path[q + 1]] === path[q] ? path[q + 1] : path[q];
      for (const d of skeleton.joints[j].dofs) {
        if (d.kind !== 'translation' || !moving[d.index]) continue;
        const dmin = skeleton.dofMin[d.index] - th[d.index],
          dmax = skeleton.dofMax[d.index] - th[d.index];
        // The DOF's axis in the world: Q_parent a (translations come before the joint's rotations).
        axisToWorld(state, skeleton.parents[j], d.axis, _y);
        const along = L > 0 ? (_y[0] * vx + _y[1] * vy + _y[2] * vz) / L : 0;
        if (Math.abs(along) > 1 - 1e-9) {
          // Along the link: L + s·Δ for Δ ∈ [dmin, dmax], s = ±1 the axis's sense.
          lo += along > 0 ? dmin : -dmax;
          hi += along > 0 ? dmax : -dmin;
        } else {
          const D = Math.max(Math.abs(dmin), Math.abs(dmax));
          lo -= D;
          hi += D;
        }
      }
    }
    min.push(Math.max(0, lo));
    max.push(Math.max(0, hi));
  }
  return { center: points[0], min, max, pivots, effector, plane: pathPlane(problem, state, th, e, path, points) };
}

const IDENTITY_Q = Float64Array.of(0, 0, 0, 1);

/**
 * The hinge plane of effector e's path at θ, or null: every column that moves the
 * effector (a non-zero sign) must be a rotation of a joint on the path.
 */
function pathPlane(
  problem: Problem,
  state: FkState,
  th: ArrayLike<number>,
  e: number,
  path: readonly number[],
  points: Vec3Tuple[],
): HingePlane | null {
  const { skeleton, n } = problem;
  const onPath = new Set(path);
  const axes: Float64Array[] = [];
  for (let c = 0; c < n; c++) {
    if (problem.signs[e * n + c] === 0) continue;
    const k = problem.dofs[c];
    const dof = skeleton.dofs[k];
    if (dof.kind !== 'rotation' || !onPath.has(dof.joint)) return null;
    const parent = skeleton.parents[dof.joint];
    const axis = new Float64Array(3);
    dofWorldAxis(skeleton, th, k, parent < 0 ? IDENTITY_Q : state.Q, parent < 0 ? 0 : 4 * parent, axis, 0);
    axes.push(axis);
  }
  return hingePlane(axes, points);
}

/** Reachability of effector e's target for the problem at θ (default: rest). */
export function reachability(
  problem: Problem,
  theta?: ArrayLike<number>,
  e = 0,
  options: { tolerance?: number } = {},
): Reachability {
  return classifyLinks(chainLinks(problem, theta, e), problem.effectors[e].target, options.tolerance);
}

/**
 * The joints from the base to effector joint k, base first: the sub-chain below the
 * base when it is an ancestor, otherwise base → … → common ancestor → … → k.
 */
export function pathJoints(problem: Problem, k: number): number[] {
  const { parents } = problem.skeleton;
  const up: number[] = [];
  for (let j = k; j >= 0; j = parents[j]) up.push(j);
  const at = up.indexOf(problem.base);
  if (at >= 0) return up.slice(0, at + 1).reverse();
  const baseUp: number[] = [];
  for (let j = problem.base; j >= 0; j = parents[j]) baseUp.push(j);
  const lca = up.find((j) => baseUp.includes(j));
  if (lca === undefined) return up.reverse();
  const down = up.slice(0, up.indexOf(lca) + 1).reverse();
  return [...baseUp.slice(0, baseUp.indexOf(lca)), ...down];
}

function axisToWorld(state: FkState, j: number, v: readonly number[], out: Float64Array): void {
  if (j < 0) {
    out[0] = v[0];
    out[1] = v[1];
    out[2] = v[2];
    return;
  }
  const { Q } = state;
  const qx = Q[4 * j],
    qy = Q[4 * j + 1],
    qz = Q[4 * j + 2],
    qw = Q[4 * j + 3];
  // out = q v q̄
  const ux = 2 * (qy * v[2] - qz * v[1]),
    uy = 2 * (qz * v[0] - qx * v[2]),
    uz = 2 * (qx * v[1] - qy * v[0]);
  out[0] = v[0] + qw * ux + (qy * uz - qz * uy);
  out[1] = v[1] + qw * uy + (qz * ux - qx * uz);
  out[2] = v[2] + qw * uz + (qx * uy - qy * ux);
}
