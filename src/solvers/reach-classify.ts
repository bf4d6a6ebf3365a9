/**
 * The reach decision for a chain's links (see reachability.ts for the maths): the
 * distance test against the radii r_in ≤ d ≤ r_out about the first pivot, and for
 * parallel hinges the plane test with the annulus about the axis through p_0.
 */
import type { Vec3Tuple } from './problem';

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
