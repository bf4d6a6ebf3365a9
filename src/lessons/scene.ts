/**
 * A step's scene to a skeleton, and its pose (degrees at this edge) to θ (radians).
 * Faults are thrown as StateError with the field's path, which the runner turns
 * into `file:line: field: message`.
 */
import {
  ballJoint,
  createSkeleton,
  hingeJoint,
  stretchDof,
  type DofSpec,
  type JointSpec,
  type Skeleton,
} from '../kinematics/skeleton';
import { toRadians } from '../kinematics/units';
import type { EulerOrder } from '../kinematics/rotation';
import type { Chain, Pose, Scene } from './schema';
import { listNames, type Path } from './issues';
import { builtInClip, builtInCharacter } from './builtins';
import type { BvhLoader, BvhScene } from './bvh-scene';

export type { BvhLoader, BvhScene } from './bvh-scene';

export class StateError extends Error {
  override name = 'StateError';
  constructor(
    readonly path: Path,
    message: string,
  ) {
    super(message);
  }
}

export interface BuiltScene {
  readonly skeleton: Skeleton;
  /** The default effector joint: the chain's end, or undefined for a BVH character. */
  readonly end?: number;
  /** θ from the scene itself (a BVH frame), before `pose` is applied. */
  readonly theta: Float64Array;
  /** The clip of a BVH scene, and the frame θ came from. */
  readonly clip?: BvhScene;
  readonly frame?: number;
}

export function buildScene(scene: Scene | undefined, loadBvh?: BvhLoader): BuiltScene {
  const kinds = scene ? (['chain', 'bvh', 'character'] as const).filter((k) => scene[k] !== undefined) : [];
  if (!scene || kinds.length === 0)
    throw new StateError(
      ['scene'],
      'missing: set scene.chain (bones inline), scene.bvh (a clip) or scene.character (a built-in character)',
    );
  if (kinds.length > 1)
    throw new StateError(
      ['scene'],
      `set one of chain, bvh and character, not ${kinds.join(' and ')} (set the others to null)`,
    );
  if (scene.character) {
    const skeleton = builtInCharacter(scene.character);
    return { skeleton, theta: new Float64Array(skeleton.dofCount) };
  }
  if (scene.bvh) {
    const { file, builtin, frame } = scene.bvh;
    if (file !== undefined && builtin !== undefined)
      throw new StateError(['scene', 'bvh'], 'set either file or builtin, not both (set the other to null)');
    if (file === undefined && builtin === undefined)
      throw new StateError(
        ['scene', 'bvh'],
        "missing: file (a BVH file next to the lesson) or builtin (one of the project's own clips)",
      );
    let clip: BvhScene;
    if (builtin !== undefined) clip = builtInClip(builtin);
    else {
      if (!loadBvh)
        throw new StateError(['scene', 'bvh'], 'BVH scenes cannot be loaded here (no BVH loader was given)');
      try {
        clip = loadBvh(file!);
      } catch (err) {
        throw new StateError(['scene', 'bvh', 'file'], (err as Error).message);
      }
    }
    if (frame >= clip.frameCount)
      throw new StateError(
        ['scene', 'bvh', 'frame'],
        `frame ${frame} is past the clip's last frame, ${clip.frameCount - 1}`,
      );
    return { skeleton: clip.skeleton, theta: Float64Array.from(clip.pose(frame)), clip, frame };
  }
  const skeleton = buildChain(scene.chain!);
  return { skeleton, end: skeleton.jointCount - 1, theta: new Float64Array(skeleton.dofCount) };
}

const DEG = (d: number) => toRadians(d) as number;

function buildChain(chain: Chain): Skeleton {
  const at = (i: number, ...rest: (string | number)[]): Path => ['scene', 'chain', 'bones', i, ...rest];
  const dir = (l: number): [number, number, number] => (chain.direction === 'X' ? [l, 0, 0] : [0, l, 0]);
  const specs: JointSpec[] = [];
  const names = new Set<string>();
  chain.bones.forEach((bone, i) => {
    const name = bone.name ?? `joint${i}`;
    if (names.has(name)) throw new StateError(at(i, 'name'), `joint name "${name}" is used twice`);
    names.add(name);
    let dofs: DofSpec[];
    if (bone.joint === 'hinge') {
      if (bone.order !== undefined) throw new StateError(at(i, 'order'), 'a hinge has one axis: use axis, not order');
      const lim = bone.limits;
      if (lim !== undefined && !isRange(lim))
        throw new StateError(at(i, 'limits'), 'a hinge takes one [min, max] pair in degrees');
      if (lim && lim[0] > lim[1])
        throw new StateError(at(i, 'limits'), `[${lim[0]}, ${lim[1]}] is not an interval (min > max)`);
      dofs = hingeJoint(bone.axis ?? 'Z', lim ? { min: DEG(lim[0]), max: DEG(lim[1]) } : {});
      if (typeof bone.axis === 'object' && Math.hypot(...bone.axis) === 0)
        throw new StateError(at(i, 'axis'), 'a hinge axis cannot be the zero vector');
    } else if (bone.joint === 'ball') {
      if (bone.axis !== undefined)
        throw new StateError(at(i, 'axis'), 'a ball joint turns about three axes: use order, not axis');
      const order = (bone.order ?? 'ZXY') as EulerOrder;
      const lim = bone.limits;
      if (lim !== undefined && isRange(lim))
        throw new StateError(at(i, 'limits'), `a ball joint takes three [min, max] pairs, one per axis of ${order}`);
      const pairs = lim as [number, number][] | undefined;
      pairs?.forEach((p, k) => {
        if (p[0] > p[1]) throw new StateError(at(i, 'limits', k), `[${p[0]}, ${p[1]}] is not an interval (min > max)`);
      });
      const L = (k: number) => (pairs ? { min: DEG(pairs[k][0]), max: DEG(pairs[k][1]) } : undefined);
      dofs = ballJoint(order, [L(0), L(1), L(2)]);
    } else {
      if (bone.axis !== undefined || bone.order !== undefined || bone.limits !== undefined) {
        throw new StateError(
          at(i, bone.axis !== undefined ? 'axis' : bone.order !== undefined ? 'order' : 'limits'),
          'a fixed joint has no DOFs, so no axis, order or limits',
        );
      }
      dofs = [];
    }
    const offset: [number, number, number] = i === 0 ? [0, 0, 0] : dir(chain.bones[i - 1].length);
    // A stretchable bone i lengthens l_{i}, the offset of joint i+1: its DOF sits on the next joint.
    specs.push({ name, parent: i - 1, offset, dofs });
  });
  if (names.has(chain.end))
    throw new StateError(['scene', 'chain', 'end'], `"${chain.end}" is already the name of a bone's joint`);
  specs.push({
    name: chain.end,
    parent: chain.bones.length - 1,
    offset: dir(chain.bones[chain.bones.length - 1].length),
    dofs: [],
  });
  chain.bones.forEach((bone, i) => {
    if (!bone.stretch) return;
    if (bone.length === 0)
      throw new StateError(at(i, 'stretch'), 'a bone of length 0 has no direction to stretch along');
    const lim = bone.stretch === true ? {} : { min: bone.stretch[0], max: bone.stretch[1] };
    const next = specs[i + 1];
    specs[i + 1] = { ...next, dofs: [stretchDof(next.offset, lim), ...(next.dofs ?? [])] };
  });
  try {
    return createSkeleton(specs);
  } catch (err) {
    throw new StateError(['scene', 'chain'], (err as Error).message);
  }
}

function isRange(v: unknown): v is [number, number] {
  return Array.isArray(v) && v.length === 2 && typeof v[0] === 'number';
}

/**
 * θ from a pose in degrees (rotations) and metres (translations): a list in DOF
 * order (shorter lists leave the rest at the scene's values), or DOF name → value.
 */
export function poseToTheta(skeleton: Skeleton, base: Float64Array, pose: Pose | undefined): Float64Array {
  const theta = Float64Array.from(base);
  if (pose === undefined) return theta;
  const set = (k: number, v: number, path: Path) => {
    const d = skeleton.dofs[k];
    const value = d.kind === 'rotation' ? DEG(v) : v;
    if (value < d.min - 1e-12 || value > d.max + 1e-12) {
      const unit = d.kind === 'rotation' ? '°' : ' m';
      const show = (x: number) => (d.kind === 'rotation' ? fmt((x * 180) / Math.PI) : fmt(x));
      throw new StateError(path, `${v}${unit} is outside ${d.name}'s limits [${show(d.min)}, ${show(d.max)}]${unit}`);
    }
    theta[k] = value;
  };
  if (Array.isArray(pose)) {
    if (pose.length > skeleton.dofCount) {
      throw new StateError(
        ['pose'],
        `${pose.length} values for ${skeleton.dofCount} DOFs (${listNames(skeleton.dofs.map((d) => d.name))})`,
      );
    }
    pose.forEach((v, k) => set(k, v, ['pose', k]));
  } else {
    for (const [name, v] of Object.entries(pose)) {
      const k = skeleton.dofs.findIndex((d) => d.name === name);
      if (k < 0)
        throw new StateError(
          ['pose', name],
          `unknown DOF "${name}" (expected one of ${listNames(skeleton.dofs.map((d) => d.name))})`,
        );
      set(k, v, ['pose', name]);
    }
  }
  return theta;
}

function fmt(x: number): string {
  return Number.isFinite(x) ? String(Math.round(x * 1e6) / 1e6) : x > 0 ? '∞' : '−∞';
}

/** A joint by name, or a StateError at `path` listing the names there are. */
export function jointByName(skeleton: Skeleton, name: string, path: Path): number {
  const k = skeleton.joints.findIndex((j) => j.name === name);
  if (k < 0)
    throw new StateError(
      path,
      `unknown joint "${name}" (expected one of ${listNames(skeleton.joints.map((j) => j.name))})`,
    );
  return k;
}
