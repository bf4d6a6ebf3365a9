/**
 * Ready-made skeletons for lessons, tests and the playground: planar arms and
 * serial chains of hinges or ball joints.
 */
import { ballJoint, createSkeleton, hingeJoint, type JointSpec, type Limits, type Skeleton } from './skeleton';
import type { EulerOrder } from './rotation';

export interface ChainOptions {
  /** Bone lengths l_0 … l_{n−1}; the chain has one joint per bone plus an end joint. */
  readonly lengths: readonly number[];
  /** 'hinge' (planar, about z) or 'ball' (three rotations in `order`). */
  readonly joint?: 'hinge' | 'ball';
  readonly order?: EulerOrder;
  /** Direction the bones point at rest, in each joint's frame. */
  readonly direction?: 'X' | 'Y';
  readonly limits?: Limits;
  readonly names?: readonly string[];
}

/**
 * A serial chain: joint 0 at the origin, joint i+1 at offset l_i along the bone
 * direction from joint i, and an end joint with no DOFs at the tip (the effector).
 */
export function serialChain(options: ChainOptions): Skeleton {
  const { lengths, joint = 'hinge', order = 'ZXY', direction = 'X', limits = {} } = options;
  const specs: JointSpec[] = [];
  const dir = (l: number): [number, number, number] => (direction === 'X' ? [l, 0, 0] : [0, l, 0]);
  for (let i = 0; i <= lengths.length; i++) {
    const name = options.names?.[i] ?? (i === lengths.length ? 'end' : `joint${i}`);
    const dofs = i === lengths.length ? [] : joint === 'hinge' ? hingeJoint('Z', limits) : ballJoint(order);
    specs.push({ name, parent: i - 1, offset: i === 0 ? [0, 0, 0] : dir(lengths[i - 1]), dofs });
  }
  return createSkeleton(specs);
}

/** A planar arm of hinges about z with the given bone lengths, bones along x at rest. */
export function planarArm(lengths: readonly number[], limits: Limits = {}): Skeleton {
  return serialChain({ lengths, joint: 'hinge', limits });
}
