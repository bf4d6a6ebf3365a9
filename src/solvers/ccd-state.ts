/**
 * CCD's options and state, and the scratch vectors its steps share (one solve runs at a
 * time; nothing here is re-entrant).
 */
import type { CommonOptions, SolverState } from './solver';
import { type Vec3Tuple } from './problem';
import { type ChainLinks, type Reachability } from './reachability';
import { type RotationKind } from './joint-dofs';
import { type FkState } from '../kinematics/fk';
import { type Pin } from './reroot';
import { StallWatch } from './outcome';
import type { EulerOrder } from '../kinematics/rotation';

export type CcdOrder = 'leaf-to-root' | 'root-to-leaf';

export interface CcdOptions extends CommonOptions {
  /** Sweep order (default 'leaf-to-root'). */
  readonly order?: CcdOrder;
  /** Ball joints: the lecture's whole rotation (default) or one Euler DOF at a time. */
  readonly ball?: 'axis-angle' | 'per-dof';
  /** Stalled when a sweep lowers the error by less than this fraction of it (default 1e-12). */
  readonly minImprovement?: number;
}

export interface CcdState extends SolverState {
  readonly fk: FkState;
  readonly options: Required<CcdOptions>;
  /** Joints on the paths from the base to the effectors, in skeleton (topological) order. */
  readonly path: Int32Array;
  /** 1 for a path joint that is a pivot (has moving rotation DOFs). */
  readonly pivot: Uint8Array;
  /** Per joint: how it turns ('ball' whole, or per DOF) and its moving rotation DOFs. */
  readonly kind: (RotationKind | null)[];
  readonly order: (EulerOrder | '')[];
  /** A ball joint's Euler axes (0 = x, 1 = y, 2 = z), three per joint. */
  readonly axes: Int8Array;
  readonly rotDofs: (Int32Array | null)[];
  /** affects[j · m + k] = 1 when joint j moves effector k. */
  readonly affects: Uint8Array;
  /** Per joint: +1 when turning it turns the effectors it moves with it, −1 when the other way (on the way up from a pinned base). */
  readonly sense: Int8Array;
  /** Per path entry: 1 for a joint below the common ancestor on an effector's side (a pinned base's path), else 0. */
  readonly down: Uint8Array;
  /** The pinned base's world transform and the root that follows it (null when the base is an ancestor). */
  readonly pin: Pin | null;
  /** The stall test shared by the solvers (outcome.ts). */
  readonly stall: StallWatch;
  /** Why the solve ended, when the stall test ended it ('' otherwise). */
  reason: string;
  /** Per effector: classification of its target, made when a solve ends short of it (null before). */
  reach: Reachability[] | null;
  /** After an unreachable solve: the reachable point nearest each target (null otherwise). */
  nearest: Vec3Tuple[] | null;
  /** θ₀ of the last init/reset and the FK it gave, so that reset() from the same θ₀ only copies. */
  readonly theta0: Float64Array;
  readonly fk0: FkState;
  /** θ₀ clamped into the limits: the start point, where the reach test measures the paths. */
  readonly start: Float64Array;
  /** The chains' links for reachability at θ₀ (CCD never changes a link's length), made when first needed. */
  links: ChainLinks[] | null;
}

export const EPS = 1e-14;
// Workspace shared by the steps (one solve runs at a time; nothing here is re-entrant).
export const _a = new Float64Array(3);
export const _q = new Float64Array(4),
  _d = new Float64Array(4),
  _old = new Float64Array(4);
export const _save = new Float64Array(3);
export const IDENTITY = new Float64Array([0, 0, 0, 1]);
