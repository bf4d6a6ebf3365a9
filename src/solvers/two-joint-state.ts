/** The two-joint solver's options and state (the solver itself: two-joint.ts). */
import type { CommonOptions, SolverState } from './solver';
import type { Vec3Tuple } from './problem';
import type { Reachability } from './reachability';
import type { JointRotationInfo } from './joint-dofs';
import type { FkState } from '../kinematics/fk';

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
