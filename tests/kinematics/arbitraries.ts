/**
 * fast-check arbitraries for the kinematics core: unit quaternions, Euler orders,
 * and random small skeletons with every joint type (fixed, hinge about any axis,
 * ball in any order, free root, stretchable bone, and custom mixes where a
 * translation follows a rotation), together with a pose θ.
 */
import fc from 'fast-check';
import {
  ballJoint,
  createSkeleton,
  EULER_ORDERS,
  fixedJoint,
  freeJoint,
  hingeJoint,
  stretchDof,
  type DofSpec,
  type EulerOrder,
  type JointSpec,
  type Skeleton,
} from '../../src/kinematics';

export const angle = (max = Math.PI) => fc.double({ min: -max, max, noNaN: true, noDefaultInfinity: true });
export const coord = (max = 1) => fc.double({ min: -max, max, noNaN: true, noDefaultInfinity: true });
export const vec3 = (max = 1) => fc.tuple(coord(max), coord(max), coord(max));
export const eulerOrder = fc.constantFrom<EulerOrder>(...EULER_ORDERS);

/** A unit quaternion, uniformly enough over rotations for property tests. */
export const unitQuat = fc
  .tuple(coord(), coord(), coord(), coord())
  .filter(([x, y, z, w]) => Math.hypot(x, y, z, w) > 0.1)
  .map(([x, y, z, w]) => {
    const n = Math.hypot(x, y, z, w);
    return [x / n, y / n, z / n, w / n] as [number, number, number, number];
  });

/** A non-zero axis (not normalised, possibly negative, sometimes exactly principal). */
export const axis = fc.oneof(
  fc.constantFrom<'X' | 'Y' | 'Z'>('X', 'Y', 'Z'),
  fc.constantFrom<[number, number, number]>([-1, 0, 0], [0, -1, 0], [0, 0, -1], [0, 0, 2]),
  vec3().filter((v) => Math.hypot(...v) > 0.1),
);

type JointType = 'fixed' | 'hinge' | 'ball' | 'free' | 'stretch' | 'custom';

interface JointDraw {
  readonly type: JointType;
  readonly parentPick: number;
  readonly offset: [number, number, number];
  readonly axis: 'X' | 'Y' | 'Z' | [number, number, number];
  readonly axis2: 'X' | 'Y' | 'Z' | [number, number, number];
  readonly order: EulerOrder;
}

const jointDraw: fc.Arbitrary<JointDraw> = fc.record({
  type: fc.constantFrom<JointType>('fixed', 'hinge', 'ball', 'free', 'stretch', 'custom'),
  parentPick: fc.double({ min: 0, max: 1, noNaN: true, maxExcluded: true }),
  offset: vec3().filter((v) => Math.hypot(...v) > 0.05),
  axis,
  axis2: axis,
  order: eulerOrder,
});

function dofsFor(d: JointDraw): DofSpec[] {
  switch (d.type) {
    case 'fixed':
      return fixedJoint();
    case 'hinge':
      return hingeJoint(d.axis);
    case 'ball':
      return ballJoint(d.order);
    case 'free':
      return freeJoint(d.order);
    case 'stretch':
      return [stretchDof(d.offset), ...hingeJoint(d.axis)];
    // A rotation then a translation along a (rotated) axis, then another rotation.
    case 'custom':
      return [
        { kind: 'rotation', axis: d.axis },
        { kind: 'translation', axis: d.axis2 },
        { kind: 'rotation', axis: d.axis2 },
      ];
  }
}

/** Joint specs for a random tree of 1 … maxJoints joints (sometimes with a second root). */
export const skeletonSpecs = (maxJoints = 8) =>
  fc.array(jointDraw, { minLength: 1, maxLength: maxJoints }).map((draws) =>
    draws.map((d, i): JointSpec => ({
      name: `j${i}`,
      // Joint 0 is a root; a later joint is a second root with small probability.
      parent: i === 0 || d.parentPick > 0.95 ? null : Math.floor(d.parentPick * i),
      offset: d.offset,
      dofs: dofsFor(d),
    })),
  );

export const skeleton = (maxJoints = 8) => skeletonSpecs(maxJoints).map(createSkeleton);

/** θ for a skeleton: angles in [−π, π], translations in [−0.5, 0.5]. */
export function thetaFor(sk: Skeleton): fc.Arbitrary<Float64Array> {
  return fc
    .tuple(...sk.dofs.map((d) => (d.kind === 'rotation' ? angle() : coord(0.5))))
    .map((v) => Float64Array.from(v));
}

/** A random skeleton with a pose for it. */
export const posedSkeleton = (maxJoints = 8) =>
  skeleton(maxJoints).chain((sk) => fc.tuple(fc.constant(sk), thetaFor(sk)));
