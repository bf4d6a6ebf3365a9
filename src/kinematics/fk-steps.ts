/**
 * FK that shows its work: the same formulas as fk.ts, emitting every intermediate
 * value as plain data so that a lesson can play forward kinematics back joint by
 * joint. These allocate (one record per joint); the hot paths are in fk.ts.
 */
import { createFkState, fkLeafToRoot, forwardKinematics, localFromTheta } from './fk';
import { quatRotateVec3 } from './quat';
import { pathFromRoot, type Skeleton } from './skeleton';

export type Vec3Tuple = [number, number, number];
export type QuatTuple = [number, number, number, number];

/** One joint of root-to-leaf FK: Q_i = Q_parent R_i, p_i = p_parent + Q_parent t_i. */
export interface RootToLeafStep {
  readonly joint: number;
  readonly name: string;
  readonly parent: number;
  /** Local rotation R_i and translation t_i (offset plus translation DOFs). */
  readonly R: QuatTuple;
  readonly t: Vec3Tuple;
  /** The parent's Q and p (identity and origin for a root). */
  readonly Qparent: QuatTuple;
  readonly pParent: Vec3Tuple;
  /** The bone in world axes, Q_parent t_i, so that p = pParent + QparentT. */
  readonly QparentT: Vec3Tuple;
  readonly Q: QuatTuple;
  readonly p: Vec3Tuple;
}

/** One joint of leaf-to-root FK: x ← t_i + R_i x. */
export interface LeafToRootStep {
  readonly joint: number;
  readonly name: string;
  readonly R: QuatTuple;
  readonly t: Vec3Tuple;
  /** x before this joint's step, the rotated R_i x, and x = t_i + R_i x after it. */
  readonly xBefore: Vec3Tuple;
  readonly Rx: Vec3Tuple;
  readonly x: Vec3Tuple;
}

const q4 = (a: ArrayLike<number>, i: number): QuatTuple => [a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]];
const v3 = (a: ArrayLike<number>, i: number): Vec3Tuple => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];

/**
 * Every joint's Q_i and p_i in topological order, with the values each was made from.
 * With `k`, only the joints on the path from the root down to joint k (root first),
 * which is the chain a lesson about one effector plays back.
 */
export function fkRootToLeafSteps(skeleton: Skeleton, theta: ArrayLike<number>, k?: number): RootToLeafStep[] {
  const s = forwardKinematics(skeleton, theta, createFkState(skeleton));
  const joints = k === undefined ? skeleton.joints.map((_, i) => i) : pathFromRoot(skeleton, checkJoint(skeleton, k));
  const Qt: Vec3Tuple = [0, 0, 0];
  return joints.map((i) => {
    const j = skeleton.joints[i];
    const Qparent: QuatTuple = j.parent < 0 ? [0, 0, 0, 1] : q4(s.Q, j.parent);
    quatRotateVec3(Qt, Qparent, v3(s.t, i));
    return {
      joint: i,
      name: j.name,
      parent: j.parent,
      R: q4(s.R, i),
      t: v3(s.t, i),
      Qparent,
      pParent: j.parent < 0 ? [0, 0, 0] : v3(s.p, j.parent),
      QparentT: [Qt[0], Qt[1], Qt[2]],
      Q: q4(s.Q, i),
      p: v3(s.p, i),
    };
  });
}

/** x after each step of x ← t_i + R_i x from joint k up to the root, starting at x₀ in k's frame. */
export function fkLeafToRootSteps(
  skeleton: Skeleton,
  theta: ArrayLike<number>,
  k: number,
  x0: ArrayLike<number>,
): LeafToRootStep[] {
  checkJoint(skeleton, k);
  const s = createFkState(skeleton);
  localFromTheta(skeleton, theta, s);
  const steps: LeafToRootStep[] = [];
  let before: Vec3Tuple = [x0[0], x0[1], x0[2]];
  const Rx: Vec3Tuple = [0, 0, 0];
  fkLeafToRoot(skeleton, s, k, x0, [0, 0, 0], (i, x) => {
    const R = q4(s.R, i);
    quatRotateVec3(Rx, R, before);
    const after: Vec3Tuple = [x[0], x[1], x[2]];
    steps.push({
      joint: i,
      name: skeleton.joints[i].name,
      R,
      t: v3(s.t, i),
      xBefore: before,
      Rx: [Rx[0], Rx[1], Rx[2]],
      x: after,
    });
    before = after;
  });
  return steps;
}

function checkJoint(skeleton: Skeleton, k: number): number {
  if (!Number.isInteger(k) || k < 0 || k >= skeleton.jointCount)
    throw new RangeError(`no joint ${k}: the skeleton has ${skeleton.jointCount} joints`);
  return k;
}
