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
import { classifyLinks, hingePlane, type ChainLinks, type HingePlane, type Reachability } from './reach-classify';

export * from './reach-classify';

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
