/**
 * Ready-made skeletons for lessons, tests and the playground: planar arms, serial
 * chains of hinges or ball joints, and chains that mix every joint type of the
 * lecture (fixed, hinge, ball, free root, stretchable bone), described as plain data
 * so that a lesson's YAML can spell one out.
 */
import {
  ballJoint,
  createSkeleton,
  fixedJoint,
  freeJoint,
  hingeJoint,
  SkeletonError,
  stretchDof,
  type AxisName,
  type DofSpec,
  type JointSpec,
  type Limits,
  type Skeleton,
} from './skeleton';
import type { EulerOrder } from './rotation';

export interface ChainOptions {
  /** Bone lengths l_0 … l_{n−1}; the chain has one joint per bone plus an end joint. */
  readonly lengths: readonly number[];
  /** 'hinge' (planar, about z) or 'ball' (three rotations in `order`). */
  readonly joint?: 'hinge' | 'ball';
  readonly order?: EulerOrder;
  /** Direction the bones point at rest, in each joint's frame. */
  readonly direction?: 'X' | 'Y';
  /** Limits of every hinge, or of every axis of every ball. */
  readonly limits?: Limits;
  /** Joint names, the end joint last; default joint0 … joint{n−1}, end. */
  readonly names?: readonly string[];
}

/**
 * A serial chain: joint 0 at the origin, joint i+1 at offset l_i along the bone
 * direction from joint i, and an end joint with no DOFs at the tip (the effector).
 */
export function serialChain(options: ChainOptions): Skeleton {
  const { lengths, joint = 'hinge', order = 'ZXY', direction = 'X', limits = {} } = options;
  return mixedChain(
    lengths.map((l, i) => ({
      name: options.names?.[i],
      bone: l,
      ...(joint === 'hinge'
        ? { type: 'hinge' as const, axis: 'Z' as const, limits }
        : { type: 'ball' as const, order, limits: [limits, limits, limits] as const }),
    })),
    { direction, endName: options.names?.[lengths.length] },
  );
}

/** A planar arm of hinges about z with the given bone lengths, bones along x at rest. */
export function planarArm(lengths: readonly number[], limits: Limits = {}): Skeleton {
  return serialChain({ lengths, joint: 'hinge', limits });
}

/** The joint at the start of a link, by type. */
export type LinkJoint =
  | { readonly type: 'fixed' }
  | { readonly type: 'hinge'; readonly axis?: AxisName | readonly [number, number, number]; readonly limits?: Limits }
  | { readonly type: 'ball'; readonly order?: EulerOrder; readonly limits?: readonly [Limits?, Limits?, Limits?] }
  | { readonly type: 'free'; readonly order?: EulerOrder };

/** One link of a chain: a joint, then the bone from it to the next joint. */
export type LinkSpec = LinkJoint & {
  readonly name?: string;
  /** The bone: a length along the chain's direction, or a vector in this joint's frame. */
  readonly bone: number | readonly [number, number, number];
  /**
   * Make this link's bone stretchable: a translation along it, which is the first
   * DOF of the next joint (named "<next>.stretch"). `true` or limits in metres
   * (by default the bone may shrink to zero length, not below).
   */
  readonly stretch?: boolean | Limits;
};

export interface MixedChainOptions {
  /** Direction of bones given as a length (default 'X'). */
  readonly direction?: AxisName;
  /** Name of the end joint at the tip of the last bone (default 'end'). */
  readonly endName?: string;
  /** Offset of joint 0 from the world origin (default 0). */
  readonly base?: readonly [number, number, number];
}

/**
 * A serial chain of mixed joint types, e.g. a free root, a ball shoulder, a hinge
 * elbow with a stretchable forearm:
 *   mixedChain([{ type: 'free', bone: 0.2 }, { type: 'ball', bone: 0.3 },
 *               { type: 'hinge', axis: 'Z', bone: 0.25, stretch: true }])
 * Joint i sits at the tip of bone i − 1; the end joint (no DOFs of its own) at the
 * tip of the last bone is the natural effector.
 */
export function mixedChain(links: readonly LinkSpec[], options: MixedChainOptions = {}): Skeleton {
  const { direction = 'X', endName = 'end', base = [0, 0, 0] } = options;
  if (!Array.isArray(links) || links.length === 0) throw new SkeletonError('a chain needs at least one link');
  const axisIndex = { X: 0, Y: 1, Z: 2 }[direction];
  if (axisIndex === undefined)
    throw new SkeletonError(`chain direction must be X, Y or Z, got ${JSON.stringify(direction)}`);
  const bones = links.map((link, i): [number, number, number] => {
    const b = link.bone;
    if (typeof b === 'number') {
      if (!Number.isFinite(b)) throw new SkeletonError(`link ${i}: bone length must be a finite number, got ${b}`);
      const v: [number, number, number] = [0, 0, 0];
      v[axisIndex] = b;
      return v;
    }
    if (!Array.isArray(b) || b.length !== 3 || !b.every(Number.isFinite))
      throw new SkeletonError(`link ${i}: bone must be a length or three finite numbers`);
    return [b[0], b[1], b[2]];
  });
  const specs: JointSpec[] = [];
  for (let i = 0; i <= links.length; i++) {
    const own = i < links.length ? linkDofs(links[i], i) : fixedJoint();
    const prev = i > 0 ? links[i - 1] : undefined;
    const offset = i === 0 ? ([base[0], base[1], base[2]] as [number, number, number]) : bones[i - 1];
    let dofs: DofSpec[] = own;
    if (prev?.stretch) {
      if (Math.hypot(...offset) === 0)
        throw new SkeletonError(`link ${i - 1}: a stretchable bone needs a non-zero length`);
      dofs = [stretchDof(offset, prev.stretch === true ? {} : prev.stretch), ...own];
    }
    const name = i < links.length ? (links[i].name ?? `joint${i}`) : endName;
    specs.push({ name, parent: i - 1, offset, dofs });
  }
  return createSkeleton(specs);
}

function linkDofs(link: LinkSpec, i: number): DofSpec[] {
  switch (link.type) {
    case 'fixed':
      return fixedJoint();
    case 'hinge':
      return hingeJoint(link.axis ?? 'Z', link.limits ?? {});
    case 'ball':
      return ballJoint(link.order ?? 'ZXY', link.limits ?? []);
    case 'free':
      return freeJoint(link.order ?? 'ZXY');
    default:
      throw new SkeletonError(
        `link ${i}: unknown joint type ${JSON.stringify((link as { type?: unknown }).type)} (expected fixed, hinge, ball or free)`,
      );
  }
}
