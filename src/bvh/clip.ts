/**
 * A BVH clip: a skeleton and its motion, the way a BVH file holds them.
 *
 * Every joint's CHANNELS become its DOFs: a position channel a translation DOF along
 * that principal axis, a rotation channel a rotation DOF about it. The motion keeps
 * the file's numbers in file units (degrees for rotations; positions in whatever
 * length unit the file uses), one row per frame and one column per channel in file
 * order. θ for a frame is that row with each value moved to its DOF and rotations
 * converted to radians:  θ[channelToDof[c]] = motion[f·C + c] · channelScale[c].
 *
 * Position channels follow the common convention (three.js's BVHLoader, Blender):
 * they translate the joint in its parent's frame, added to its OFFSET, so
 *   t_i = l_i + (x, y, z)  and  R_i = the rotation channels composed in file order,
 * whatever the order of position and rotation channels in the CHANNELS line. In the
 * skeleton's DOF list a joint's translations therefore come first, then its rotations
 * in file order; for the usual "Xposition Yposition Zposition Zrotation …" this is
 * exactly the file order and channelToDof is the identity.
 *
 * End Sites are joints with `endSite: true` and no DOFs, named after their parent
 * with "_end" (the GAMES-105 lab's convention, e.g. "lWrist_end"), made unique with
 * "_end2", "_end3", … if the file already uses the name. BVH does not store End Site
 * names, so they are always derived.
 */
import { createSkeleton, type AxisName, type DofKind, type JointSpec, type Skeleton } from '../kinematics/skeleton';
import { isEulerOrder, type EulerOrder } from '../kinematics/rotation';
import { isCoordinate } from '../kinematics/magnitudes';
import { coordinateProblem, frameTimeProblem } from './limits';

export type ChannelName = 'Xposition' | 'Yposition' | 'Zposition' | 'Xrotation' | 'Yrotation' | 'Zrotation';
export const CHANNEL_NAMES: readonly ChannelName[] = [
  'Xposition',
  'Yposition',
  'Zposition',
  'Xrotation',
  'Yrotation',
  'Zrotation',
];

export interface BvhChannel {
  readonly name: ChannelName;
  /** The joint the channel belongs to. */
  readonly joint: number;
  /** Index of its DOF in θ. */
  readonly dof: number;
  readonly kind: DofKind;
  readonly axis: AxisName;
}

/** One node of a BVH hierarchy, as written in the file (depth-first order). */
export interface BvhJointSpec {
  /** Ignored for End Sites, whose names are derived from the parent. */
  readonly name?: string;
  /** Index of the parent among the nodes before this one, or −1 for a ROOT. */
  readonly parent: number;
  readonly offset: readonly [number, number, number];
  /** The CHANNELS line, in file order; End Sites have none. */
  readonly channels?: readonly ChannelName[];
  readonly endSite?: boolean;
}

export interface BvhClip {
  readonly skeleton: Skeleton;
  /** Every channel in file order (joint by joint, each joint's CHANNELS in order). */
  readonly channels: readonly BvhChannel[];
  readonly channelCount: number;
  /** θ index of channel c. A permutation of 0 … channelCount − 1. */
  readonly channelToDof: Int32Array;
  /** π/180 for a rotation channel (degrees to radians), 1 for a position channel. */
  readonly channelScale: Float64Array;
  /** frameCount × channelCount values in file units, frame-major. */
  readonly motion: Float64Array;
  readonly frameCount: number;
  /** Seconds per frame, > 0. */
  readonly frameTime: number;
  /**
   * Per joint, the Euler order of its rotation channels when they are three distinct
   * axes (e.g. "ZXY"), else null (no rotations, one, two, or a repeated axis).
   */
  readonly rotationOrder: readonly (EulerOrder | null)[];
}

export class BvhClipError extends Error {
  override name = 'BvhClipError';
}

const CHANNEL_INFO: Record<ChannelName, { kind: DofKind; axis: AxisName }> = {
  Xposition: { kind: 'translation', axis: 'X' },
  Yposition: { kind: 'translation', axis: 'Y' },
  Zposition: { kind: 'translation', axis: 'Z' },
  Xrotation: { kind: 'rotation', axis: 'X' },
  Yrotation: { kind: 'rotation', axis: 'Y' },
  Zrotation: { kind: 'rotation', axis: 'Z' },
};

/** The canonical channel name for a spelling in any letter case, or undefined. */
export function channelFromName(name: string): ChannelName | undefined {
  if (name.length !== 9) return undefined;
  const axis = name[0].toUpperCase();
  const rest = name.slice(1).toLowerCase();
  if ((axis !== 'X' && axis !== 'Y' && axis !== 'Z') || (rest !== 'position' && rest !== 'rotation')) return undefined;
  return `${axis}${rest}` as ChannelName;
}

/**
 * Checks that a name can be written to a BVH file and read back unchanged: not
 * empty, no line break, no brace, no surrounding spaces. Returns the problem or null.
 */
export function jointNameProblem(name: string): string | null {
  if (name.length === 0) return 'a joint needs a name';
  if (/[\r\n]/.test(name)) return 'a joint name cannot contain a line break';
  if (/[{}]/.test(name)) return 'a joint name cannot contain a brace';
  if (name.trim() !== name) return 'a joint name cannot start or end with whitespace';
  return null;
}

/** The End Site names: parent + "_end", unique among every name in the hierarchy. */
export function endSiteNames(specs: readonly BvhJointSpec[]): string[] {
  const used = new Set<string>();
  for (const s of specs) if (!s.endSite && s.name !== undefined) used.add(s.name);
  const names: string[] = [];
  specs.forEach((s, i) => {
    if (!s.endSite) {
      names.push(s.name ?? '');
      return;
    }
    const base = `${s.parent >= 0 ? names[s.parent] : `node${i}`}_end`;
    let name = base;
    for (let k = 2; used.has(name); k++) name = `${base}${k}`;
    used.add(name);
    names.push(name);
  });
  return names;
}

/**
 * Builds a clip from a depth-first hierarchy and its motion (file units,
 * frame-major, one column per channel in file order). Throws BvhClipError on a
 * hierarchy that a BVH file cannot express.
 */
export function makeClip(
  specs: readonly BvhJointSpec[],
  motion: Float64Array,
  frameCount: number,
  frameTime: number,
): BvhClip {
  if (specs.length === 0) throw new BvhClipError('a clip needs at least one joint');
  if (!(frameTime > 0) || !Number.isFinite(frameTime))
    throw new BvhClipError(`frame time must be a positive number of seconds, got ${frameTime}`);
  const timeProblem = frameTimeProblem(frameTime);
  if (timeProblem) throw new BvhClipError(timeProblem);
  if (!Number.isSafeInteger(frameCount) || frameCount < 0)
    throw new BvhClipError(`frame count must be a whole number ≥ 0, got ${frameCount}`);
  const names = endSiteNames(specs);
  const seen = new Map<string, number>();
  // Depth-first (pre-order) check: a node's parent must be on the path of open nodes.
  const open: number[] = [];
  const jointSpecs: JointSpec[] = [];
  const channels: BvhChannel[] = [];
  const channelToDof: number[] = [];
  const rotationOrder: (EulerOrder | null)[] = [];
  let dof = 0;
  specs.forEach((s, i) => {
    const name = names[i];
    if (!s.endSite) {
      const problem = jointNameProblem(name);
      if (problem) throw new BvhClipError(`node ${i}: ${problem}`);
      if (seen.has(name))
        throw new BvhClipError(`node ${i}: joint name "${name}" is already used by node ${seen.get(name)}`);
      seen.set(name, i);
    }
    while (open.length > 0 && open[open.length - 1] !== s.parent) open.pop();
    if (s.parent >= 0 && open.length === 0)
      throw new BvhClipError(
        `node ${i} ("${name}"): nodes must be listed depth-first, each right after its parent's subtree began`,
      );
    if (s.parent >= 0 && specs[s.parent].endSite)
      throw new BvhClipError(`node ${i} ("${name}"): an End Site cannot have children`);
    open.push(i);
    const bad = s.offset.findIndex((v) => !isCoordinate(v));
    if (bad >= 0) {
      const problem = coordinateProblem(String(s.offset[bad]));
      throw new BvhClipError(`node ${i} ("${name}"): OFFSET ${'xyz'[bad]}: ${problem}`);
    }
    const list = s.channels ?? [];
    if (s.endSite && list.length > 0) throw new BvhClipError(`node ${i}: an End Site has no channels`);
    for (const c of list)
      if (!Object.hasOwn(CHANNEL_INFO, c)) throw new BvhClipError(`node ${i}: unknown channel "${String(c)}"`);
    // Translations first (they act in the parent's frame), then rotations in file order.
    const translations = list.filter((c) => CHANNEL_INFO[c].kind === 'translation');
    const rotations = list.filter((c) => CHANNEL_INFO[c].kind === 'rotation');
    const dofOf = new Map<number, number>();
    let k = dof;
    list.forEach((c, j) => {
      if (CHANNEL_INFO[c].kind === 'translation') dofOf.set(j, k++);
    });
    list.forEach((c, j) => {
      if (CHANNEL_INFO[c].kind === 'rotation') dofOf.set(j, k++);
    });
    list.forEach((c, j) => {
      const info = CHANNEL_INFO[c];
      channels.push({ name: c, joint: i, dof: dofOf.get(j)!, kind: info.kind, axis: info.axis });
      channelToDof.push(dofOf.get(j)!);
    });
    dof = k;
    const order = rotations.map((c) => CHANNEL_INFO[c].axis).join('');
    rotationOrder.push(isEulerOrder(order) ? order : null);
    jointSpecs.push({
      name,
      parent: s.parent,
      offset: s.offset,
      endSite: s.endSite ?? false,
      dofs: [...translations, ...rotations].map((c) => ({ kind: CHANNEL_INFO[c].kind, axis: CHANNEL_INFO[c].axis })),
    });
  });
  const channelCount = channels.length;
  if (motion.length !== frameCount * channelCount) {
    throw new BvhClipError(
      `motion has ${motion.length} values, expected ${frameCount} frames × ${channelCount} channels = ${frameCount * channelCount}`,
    );
  }
  const skeleton = createSkeleton(jointSpecs);
  const channelScale = new Float64Array(channelCount);
  channels.forEach((c, j) => (channelScale[j] = c.kind === 'rotation' ? Math.PI / 180 : 1));
  return {
    skeleton,
    channels,
    channelCount,
    channelToDof: Int32Array.from(channelToDof),
    channelScale,
    motion,
    frameCount,
    frameTime,
    rotationOrder,
  };
}

/** The hierarchy of a clip as specs, ready for makeClip (the inverse of makeClip's first argument). */
export function clipSpecs(clip: BvhClip): BvhJointSpec[] {
  const perJoint: ChannelName[][] = clip.skeleton.joints.map(() => []);
  for (const c of clip.channels) perJoint[c.joint].push(c.name);
  return clip.skeleton.joints.map((j, i) =>
    j.endSite
      ? { parent: j.parent, offset: j.offset, endSite: true }
      : { name: j.name, parent: j.parent, offset: j.offset, channels: perJoint[i] },
  );
}

/** Duration of the clip in seconds, from the first frame to the last: (frameCount − 1) · frameTime. */
export function clipDuration(clip: BvhClip): number {
  return clip.frameCount > 0 ? (clip.frameCount - 1) * clip.frameTime : 0;
}
