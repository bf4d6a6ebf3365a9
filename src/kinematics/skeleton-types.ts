/** The skeleton's data: joint and DOF specs as given, and the validated joints and DOFs built from them. */
export type DofKind = 'rotation' | 'translation';
export type AxisName = 'X' | 'Y' | 'Z';
export type JointKind = 'fixed' | 'hinge' | 'ball' | 'free' | 'stretch' | 'custom';

export interface DofSpec {
  readonly kind: DofKind;
  /** A principal axis of the joint's frame, or any non-zero vector in it. */
  readonly axis: AxisName | readonly [number, number, number];
  /** Limits in radians (rotation) or metres (translation); unlimited if omitted. */
  readonly min?: number;
  readonly max?: number;
  /** Overrides the DOF's name suffix, e.g. "stretch" gives "Forearm.stretch". */
  readonly label?: string;
}

export interface JointSpec {
  readonly name: string;
  /** Index of the parent among the joints before this one, or its name; null or −1 for a root. */
  readonly parent: number | string | null;
  readonly offset: readonly [number, number, number];
  readonly dofs?: readonly DofSpec[];
  readonly kind?: JointKind;
  /** A BVH End Site: a named point with no DOFs. */
  readonly endSite?: boolean;
}

export interface Dof {
  readonly kind: DofKind;
  /** Unit axis in the joint's local frame. */
  readonly axis: readonly [number, number, number];
  /** 0, 1 or 2 for the x, y or z axis; −1 for any other axis. */
  readonly principal: -1 | 0 | 1 | 2;
  readonly min: number;
  readonly max: number;
  /** Unique name in the pose vector, e.g. "RightArm.Zrotation". */
  readonly name: string;
  readonly joint: number;
  /** Index of this DOF in the pose vector θ. */
  readonly index: number;
}

export interface Joint {
  readonly name: string;
  readonly index: number;
  readonly parent: number;
  readonly offset: readonly [number, number, number];
  readonly dofs: readonly Dof[];
  /** Index of the joint's first DOF in θ. */
  readonly dofStart: number;
  readonly kind: JointKind;
  readonly endSite: boolean;
  readonly children: readonly number[];
}

/**
 * An immutable skeleton. Besides the joint objects it keeps flat typed arrays of
 * the same data, which the hot loops (FK, Jacobians) read without chasing objects.
 */
export interface Skeleton {
  readonly joints: readonly Joint[];
  readonly dofs: readonly Dof[];
  readonly jointCount: number;
  readonly dofCount: number;
  readonly parents: Int32Array;
  /** l_i for every joint, 3 per joint. */
  readonly offsets: Float64Array;
  /** dofStart[i] … dofStart[i+1] − 1 are joint i's DOFs; length jointCount + 1. */
  readonly dofStart: Int32Array;
  /** The joint each DOF belongs to. */
  readonly dofJoint: Int32Array;
  /** 0 for rotation, 1 for translation. */
  readonly dofKind: Uint8Array;
  /** Unit axes, 3 per DOF. */
  readonly dofAxis: Float64Array;
  /** 0/1/2 for a principal axis, −1 otherwise. */
  readonly dofPrincipal: Int8Array;
  readonly dofMin: Float64Array;
  readonly dofMax: Float64Array;
  readonly roots: readonly number[];
}

export class SkeletonError extends Error {
  override name = 'SkeletonError';
}
