/**
 * The project's own humanoid: 22 joints and 5 End Sites (27 nodes), metres, Y up,
 * facing +Z with its left side on +X (the GAMES-105 lab's convention), in a T-pose
 * at θ = 0. Names follow the common mocap naming (Hips, Spine, Chest, …, LeftUpLeg,
 * LeftLeg, LeftFoot, LeftToe), End Sites are named after their joint with "_end".
 *
 * The root has Xposition Yposition Zposition Zrotation Xrotation Yrotation, every
 * other joint Zrotation Xrotation Yrotation (R = R_Z R_X R_Y), as many mocap files do;
 * the lab's files use XYZ, so the two together exercise both orders.
 */
import { ballJoint, createSkeleton, freeJoint, type JointSpec, type Skeleton } from '../kinematics/skeleton';
import type { EulerOrder } from '../kinematics/rotation';

export const HUMANOID_ORDER: EulerOrder = 'ZXY';

/** Bone lengths of the humanoid (metres); the clips are built on these. */
export const HUMANOID_SIZES = {
  /** Hip joint below and beside the Hips joint. */
  hipSide: 0.09,
  hipDrop: 0.05,
  thigh: 0.42,
  shank: 0.41,
  /** Ankle to toe joint: down and forward. */
  ankleDrop: 0.06,
  footLength: 0.12,
  toeLength: 0.06,
  /** Arm bones along ±X in the T-pose. */
  upperArm: 0.28,
  foreArm: 0.25,
  hand: 0.18,
  /** Hips height that puts the toe joints on the floor with straight legs. */
  standingHeight: 0.05 + 0.42 + 0.41 + 0.06,
} as const;

function limbs(prefix: 'Left' | 'Right', s: number): { arm: JointSpec[]; leg: JointSpec[] } {
  const z = HUMANOID_SIZES;
  const ball = ballJoint(HUMANOID_ORDER);
  const arm: JointSpec[] = [
    { name: `${prefix}Shoulder`, parent: 'UpperChest', offset: [s * 0.03, 0.12, 0], dofs: ball },
    { name: `${prefix}Arm`, parent: `${prefix}Shoulder`, offset: [s * 0.15, 0, 0], dofs: ball },
    { name: `${prefix}ForeArm`, parent: `${prefix}Arm`, offset: [s * z.upperArm, 0, 0], dofs: ball },
    { name: `${prefix}Hand`, parent: `${prefix}ForeArm`, offset: [s * z.foreArm, 0, 0], dofs: ball },
    { name: `${prefix}Hand_end`, parent: `${prefix}Hand`, offset: [s * z.hand, 0, 0], endSite: true },
  ];
  const leg: JointSpec[] = [
    { name: `${prefix}UpLeg`, parent: 'Hips', offset: [s * z.hipSide, -z.hipDrop, 0], dofs: ball },
    { name: `${prefix}Leg`, parent: `${prefix}UpLeg`, offset: [0, -z.thigh, 0], dofs: ball },
    { name: `${prefix}Foot`, parent: `${prefix}Leg`, offset: [0, -z.shank, 0], dofs: ball },
    { name: `${prefix}Toe`, parent: `${prefix}Foot`, offset: [0, -z.ankleDrop, z.footLength], dofs: ball },
    { name: `${prefix}Toe_end`, parent: `${prefix}Toe`, offset: [0, 0, z.toeLength], endSite: true },
  ];
  return { arm, leg };
}

/** The joint specs in topological order (file order when written as BVH). */
export function humanoidSpecs(): JointSpec[] {
  const ball = ballJoint(HUMANOID_ORDER);
  const torso: JointSpec[] = [
    { name: 'Hips', parent: null, offset: [0, 0, 0], dofs: freeJoint(HUMANOID_ORDER) },
    { name: 'Spine', parent: 'Hips', offset: [0, 0.1, 0], dofs: ball },
    { name: 'Chest', parent: 'Spine', offset: [0, 0.12, 0], dofs: ball },
    { name: 'UpperChest', parent: 'Chest', offset: [0, 0.12, 0], dofs: ball },
    { name: 'Neck', parent: 'UpperChest', offset: [0, 0.16, 0], dofs: ball },
    { name: 'Head', parent: 'Neck', offset: [0, 0.1, 0.01], dofs: ball },
    { name: 'Head_end', parent: 'Head', offset: [0, 0.2, 0], endSite: true },
  ];
  const left = limbs('Left', 1),
    right = limbs('Right', -1);
  // Depth-first, as a BVH file lists them: the arms while UpperChest is open, then the legs.
  return [...torso, ...left.arm, ...right.arm, ...left.leg, ...right.leg];
}

let cached: Skeleton | undefined;

/** The humanoid skeleton (one shared immutable instance). */
export function humanoidSkeleton(): Skeleton {
  cached ??= createSkeleton(humanoidSpecs());
  return cached;
}
