/**
 * Shared fixtures for the solver tests: random skeletons (trees of hinges, balls in
 * any Euler order, stretchable bones, a free root), 3-DOF ball chains of unit bones,
 * planar arms, and seeded random targets.
 */
import {
  ballJoint,
  createSkeleton,
  EULER_ORDERS,
  freeJoint,
  hingeJoint,
  serialChain,
  planarArm,
  stretchDof,
  type DofSpec,
  type JointSpec,
  type Skeleton,
} from '../../src/kinematics';
import { createProblem, type Problem } from '../../src/solvers/problem';
import { seededRandom } from '../test-utils';

export { seededRandom, planarArm };

export type Vec3 = [number, number, number];

/** A chain of `bones` unit bones along x with a 3-DOF ball (order ZXY by default) at each joint; the effector is "end". */
export function ballChain(bones: number, order: (typeof EULER_ORDERS)[number] = 'ZXY'): Skeleton {
  return serialChain({ lengths: Array.from({ length: bones }, () => 1), joint: 'ball', order });
}

/** ballChain(bones, order) with its tip "end" as the one effector, aimed at `target`. */
export function chainProblem(
  bones: number,
  target: readonly [number, number, number],
  order?: (typeof EULER_ORDERS)[number],
): Problem {
  return createProblem({ skeleton: ballChain(bones, order), effectors: [{ joint: 'end', target }] });
}

/**
 * chainProblem with far limits (±1e9 rad, never reached) on every DOF: the same problem,
 * but LM takes its general path (n × 1 steps, ‖DΔθ‖ summed over the columns), not the
 * one-effector fast path that an unlimited chain gets.
 */
export function generalPathChainProblem(bones: number, target: readonly [number, number, number]): Problem {
  const problem = chainProblem(bones, target);
  problem.skeleton.dofMin.fill(-1e9);
  problem.skeleton.dofMax.fill(1e9);
  return problem;
}

/** A random unit vector. */
export function randomDirection(rand: () => number): Vec3 {
  // Uniform on the sphere: z uniform in [−1, 1], azimuth uniform.
  const z = 2 * rand() - 1,
    phi = 2 * Math.PI * rand(),
    s = Math.sqrt(1 - z * z);
  return [s * Math.cos(phi), s * Math.sin(phi), z];
}

/** A point uniform in the ball of radius R about `centre`. */
export function randomPointInBall(rand: () => number, R: number, centre: Vec3 = [0, 0, 0]): Vec3 {
  const d = randomDirection(rand),
    r = R * Math.cbrt(rand());
  return [centre[0] + r * d[0], centre[1] + r * d[1], centre[2] + r * d[2]];
}

/** `count` seeded targets uniform in the ball of radius fraction · reach about the origin. */
export function targetsInReach(seed: number, count: number, reach: number, fraction = 0.7): Vec3[] {
  const rand = seededRandom(seed);
  return Array.from({ length: count }, () => randomPointInBall(rand, fraction * reach));
}

export interface RandomSkeletonOptions {
  readonly joints: number;
  /** Give joint 0 a free 6-DOF joint (needed for a pinned base). Default true. */
  readonly freeRoot?: boolean;
}

/**
 * A random tree: joint 0 is the root, each later joint hangs off a random earlier
 * one at a random offset, with a random joint type (hinge about a random axis, ball
 * in a random order, a hinge plus a stretchable bone, or fixed).
 */
export function randomSkeleton(rand: () => number, options: RandomSkeletonOptions): Skeleton {
  const specs: JointSpec[] = [];
  const rnd = (a: number, b: number) => a + (b - a) * rand();
  for (let i = 0; i < options.joints; i++) {
    const offset: Vec3 = i === 0 ? [rnd(-1, 1), rnd(-1, 1), rnd(-1, 1)] : [rnd(-1, 1), rnd(-1, 1), rnd(-1, 1)];
    let dofs: DofSpec[];
    if (i === 0)
      dofs =
        options.freeRoot === false
          ? ballJoint(EULER_ORDERS[Math.floor(rand() * 6)])
          : freeJoint(EULER_ORDERS[Math.floor(rand() * 6)]);
    else {
      const kind = rand();
      if (kind < 0.3) dofs = hingeJoint(randomDirection(rand));
      else if (kind < 0.8) dofs = ballJoint(EULER_ORDERS[Math.floor(rand() * 6)]);
      else if (kind < 0.92) dofs = [...hingeJoint(['X', 'Y', 'Z'][Math.floor(rand() * 3)] as 'X'), stretchDof(offset)];
      else dofs = [];
    }
    specs.push({ name: `j${i}`, parent: i === 0 ? null : Math.floor(rand() * i), offset, dofs });
  }
  return createSkeleton(specs);
}

/** Random θ with every entry uniform in [−span, span]. */
export function randomTheta(rand: () => number, skeleton: Skeleton, span = Math.PI): Float64Array {
  return Float64Array.from({ length: skeleton.dofCount }, () => span * (2 * rand() - 1));
}
