/**
 * CCD's layout of a problem, worked out once per problem: the path joints in sweep order,
 * which are pivots, how each turns, and which effectors each moves and in which sense.
 */
import { ProblemError, type Problem } from './problem';
import { pathJoints } from './reachability';
import { orderAxes, type RotationKind } from './joint-dofs';
import type { EulerOrder } from '../kinematics/rotation';

export interface CcdLayout {
  readonly path: Int32Array;
  readonly pivot: Uint8Array;
  readonly kind: (RotationKind | null)[];
  readonly order: (EulerOrder | '')[];
  readonly rotDofs: (Int32Array | null)[];
  readonly affects: Uint8Array;
  readonly sense: Int8Array;
  readonly down: Uint8Array;
  readonly axes: Int8Array;
}

// A problem's joints and DOFs never change (only its targets do), so the layout is
// worked out once per problem: re-solving for a new target then costs only the FK.
const layouts = new WeakMap<Problem, CcdLayout>();

export function layoutOf(problem: Problem): CcdLayout {
  const cached = layouts.get(problem);
  if (cached) return cached;
  const { skeleton } = problem;
  const n = skeleton.jointCount,
    m = problem.effectors.length;
  const onPath = new Uint8Array(n);
  const affects = new Uint8Array(n * m);
  const sense = new Int8Array(n).fill(1);
  // A joint's place on its path, base first (the same on every path it is on).
  const place = new Int32Array(n);
  const baseSide = new Uint8Array(n);
  if (problem.pinnedBase) for (let j = problem.base; j >= 0; j = skeleton.parents[j]) baseSide[j] = 1;
  problem.effectors.forEach((e, k) => {
    const path = pathJoints(problem, e.joint);
    const effectorSide = new Uint8Array(n);
    for (let j = e.joint; j >= 0; j = skeleton.parents[j]) effectorSide[j] = 1;
    path.forEach((j, i) => {
      onPath[j] = 1;
      place[j] = i;
      // sign = [j above the effector] − [j above a pinned base] (problem.ts): 0 moves nothing.
      const sign = effectorSide[j] - baseSide[j];
      if (sign !== 0) affects[j * m + k] = 1;
      if (sign < 0) sense[j] = -1;
    });
  });
  const moving = new Uint8Array(skeleton.dofCount);
  for (const k of problem.dofs) moving[k] = 1;
  const list: number[] = [];
  for (let j = 0; j < n; j++) if (onPath[j]) list.push(j);
  // A pinned base's sweep follows the path (base first), not the skeleton's order.
  if (problem.pinnedBase) list.sort((a, b) => place[a] - place[b]);
  const down = Uint8Array.from(list, (j) => (baseSide[j] ? 0 : 1));
  const kind: (RotationKind | null)[] = new Array(n).fill(null);
  const order: (EulerOrder | '')[] = new Array(n).fill('');
  const rotDofs: (Int32Array | null)[] = new Array(n).fill(null);
  const pivot = new Uint8Array(list.length);
  list.forEach((j, i) => {
    const joint = skeleton.joints[j];
    const rot = joint.dofs.filter((d) => d.kind === 'rotation' && moving[d.index]);
    let moves = false;
    for (let k = 0; k < m; k++) if (affects[j * m + k]) moves = true;
    if (rot.length === 0 || !moves) return;
    let seenRotation = false;
    for (const d of joint.dofs) {
      if (d.kind === 'rotation') seenRotation = true;
      else if (seenRotation)
        throw new ProblemError(
          `joint "${joint.name}": translation DOF ${d.name} follows a rotation, so turning the joint would move its own origin; CCD needs translations first`,
        );
    }
    pivot[i] = 1;
    rotDofs[j] = Int32Array.from(rot, (d) => d.index);
    const allRot = joint.dofs.filter((d) => d.kind === 'rotation');
    const axes = rot.map((d) => d.principal);
    const isBall = rot.length === 3 && allRot.length === 3 && axes.every((a) => a >= 0) && new Set(axes).size === 3;
    kind[j] = isBall ? 'ball' : rot.length === 1 ? 'hinge' : 'dofs';
    order[j] = isBall ? (axes.map((a) => 'XYZ'[a]).join('') as EulerOrder) : '';
  });
  const axes = new Int8Array(3 * n);
  for (let j = 0; j < n; j++) if (order[j]) axes.set(orderAxes(order[j] as EulerOrder), 3 * j);
  const layout: CcdLayout = { path: Int32Array.from(list), pivot, kind, order, rotDofs, affects, sense, down, axes };
  layouts.set(problem, layout);
  return layout;
}
