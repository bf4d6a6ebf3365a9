/**
 * The skeleton: joints in topological order (a parent before its children), each
 * with a name, a parent index, an offset (the lecture's l: the joint's origin in its
 * parent's frame) and an ordered list of degrees of freedom.
 *
 * A joint's local transform is its offset followed by its DOFs in the listed order:
 *   T_i = Trans(l_i) · D_1(θ_1) · D_2(θ_2) · …
 * where a rotation DOF is R_axis(θ) and a translation DOF is Trans(axis · θ). So a
 * BVH joint with "Zrotation Xrotation Yrotation" is R = R_Z R_X R_Y, and a root with
 * three positions then three rotations translates in its parent's frame first.
 */
import { EULER_ORDERS, isEulerOrder, type EulerOrder } from './rotation';
import {
  SkeletonError,
  type AxisName,
  type JointKind,
  type DofSpec,
  type JointSpec,
  type Dof,
  type Joint,
  type Skeleton,
} from './skeleton-types';

export * from './skeleton-types';

const PRINCIPAL: Record<AxisName, [number, number, number]> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
const JOINT_KINDS: readonly JointKind[] = ['fixed', 'hinge', 'ball', 'free', 'stretch', 'custom'];

function isVec3(v: unknown): v is readonly [number, number, number] {
  return (
    (Array.isArray(v) || ArrayBuffer.isView(v)) &&
    (v as ArrayLike<unknown>).length === 3 &&
    Array.from(v as ArrayLike<unknown>).every((x) => typeof x === 'number' && Number.isFinite(x))
  );
}

/**
 * Validates joint specs and builds the skeleton with its flat arrays. Every error is
 * a SkeletonError naming the joint (index and name) and what is wrong with it.
 */
export function createSkeleton(specs: readonly JointSpec[]): Skeleton {
  if (!Array.isArray(specs) || specs.length === 0) throw new SkeletonError('a skeleton needs at least one joint');
  const byName = new Map<string, number>();
  const joints: Joint[] = [];
  const dofs: Dof[] = [];
  const children: number[][] = [];
  const roots: number[] = [];
  const dofNames = new Set<string>();

  specs.forEach((spec, index) => {
    if (spec === null || typeof spec !== 'object')
      throw new SkeletonError(`joint ${index}: expected a joint description, got ${String(spec)}`);
    if (typeof spec.name !== 'string' || spec.name.length === 0)
      throw new SkeletonError(`joint ${index}: a joint needs a name`);
    const where = `joint ${index} ("${spec.name}")`;
    let parent: number;
    if (spec.parent === null || spec.parent === -1) parent = -1;
    else if (typeof spec.parent === 'string') {
      const p = byName.get(spec.parent);
      if (p === undefined) throw new SkeletonError(`${where}: parent "${spec.parent}" is not a joint listed before it`);
      parent = p;
    } else if (typeof spec.parent === 'number') {
      parent = spec.parent;
      if (!Number.isInteger(parent) || parent < 0 || parent >= index) {
        throw new SkeletonError(`${where}: parent ${parent} must be the index of a joint listed before it`);
      }
    } else {
      throw new SkeletonError(`${where}: parent must be a joint index, a joint name, or null for a root`);
    }
    const offset = spec.offset;
    if (!isVec3(offset)) throw new SkeletonError(`${where}: offset must be three finite numbers`);
    if (spec.dofs !== undefined && !Array.isArray(spec.dofs)) throw new SkeletonError(`${where}: dofs must be a list`);

    const dofStart = dofs.length;
    const jointDofs: Dof[] = [];
    const counts = new Map<string, number>();
    (spec.dofs ?? []).forEach((d: DofSpec, n: number) => {
      const at = `${where}, DOF ${n}`;
      if (d === null || typeof d !== 'object') throw new SkeletonError(`${at}: expected a DOF description`);
      if (d.kind !== 'rotation' && d.kind !== 'translation') {
        throw new SkeletonError(`${at}: kind must be "rotation" or "translation", got ${JSON.stringify(d.kind)}`);
      }
      let axis: [number, number, number];
      let principal: -1 | 0 | 1 | 2 = -1;
      let suffix: string;
      if (typeof d.axis === 'string') {
        const a = PRINCIPAL[d.axis];
        if (!a) throw new SkeletonError(`${at}: unknown axis "${String(d.axis)}" (expected X, Y, Z or a vector)`);
        axis = [a[0], a[1], a[2]];
        principal = ({ X: 0, Y: 1, Z: 2 } as const)[d.axis];
        suffix = `${d.axis}${d.kind === 'rotation' ? 'rotation' : 'position'}`;
      } else {
        if (!isVec3(d.axis)) throw new SkeletonError(`${at}: axis must be X, Y, Z or three finite numbers`);
        const [x, y, z] = d.axis;
        const len = Math.hypot(x, y, z);
        if (!(len > 0)) throw new SkeletonError(`${at}: a DOF axis must be a non-zero vector`);
        axis = [x / len, y / len, z / len];
        // A general axis that is exactly +x, +y or +z keeps the fast path (a negative
        // one must not: the fast path rotates about the positive axis).
        const unit = axis.indexOf(1);
        if (unit >= 0 && axis[(unit + 1) % 3] === 0 && axis[(unit + 2) % 3] === 0) principal = unit as 0 | 1 | 2;
        // Named like a BVH channel when the vector is a principal axis, else by kind.
        suffix = principal >= 0 ? `${'XYZ'[principal]}${d.kind === 'rotation' ? 'rotation' : 'position'}` : d.kind;
      }
      if (d.label !== undefined) {
        if (typeof d.label !== 'string' || d.label.length === 0)
          throw new SkeletonError(`${at}: label must be a non-empty string`);
        suffix = d.label;
      }
      const seen = counts.get(suffix) ?? 0;
      counts.set(suffix, seen + 1);
      const name = `${spec.name}.${seen === 0 ? suffix : suffix + (seen + 1)}`;
      if (dofNames.has(name))
        throw new SkeletonError(
          `${at}: DOF name "${name}" is used twice (joint names must be unique among joints with DOFs)`,
        );
      dofNames.add(name);
      const min = d.min ?? -Infinity;
      const max = d.max ?? Infinity;
      if (typeof min !== 'number' || typeof max !== 'number' || Number.isNaN(min) || Number.isNaN(max) || min > max) {
        throw new SkeletonError(`${at} ("${name}"): limits [${String(min)}, ${String(max)}] are not an interval`);
      }
      const dof: Dof = { kind: d.kind, axis, principal, min, max, name, joint: index, index: dofs.length };
      dofs.push(dof);
      jointDofs.push(dof);
    });
    if (spec.kind !== undefined && !JOINT_KINDS.includes(spec.kind)) {
      throw new SkeletonError(
        `${where}: unknown joint kind ${JSON.stringify(spec.kind)} (expected ${JOINT_KINDS.join(', ')})`,
      );
    }
    const kind: JointKind = spec.kind ?? inferKind(jointDofs, offset);
    checkKind(where, kind, jointDofs);
    const joint: Joint = {
      name: spec.name,
      index,
      parent,
      offset: [offset[0], offset[1], offset[2]],
      dofs: jointDofs,
      dofStart,
      kind,
      endSite: spec.endSite ?? false,
      children: [],
    };
    if (joint.endSite && jointDofs.length > 0) throw new SkeletonError(`${where}: an End Site has no DOFs`);
    children.push([]);
    if (parent >= 0) children[parent].push(index);
    else roots.push(index);
    if (!byName.has(spec.name)) byName.set(spec.name, index);
    joints.push(joint);
  });
  joints.forEach((j, i) => ((j as { children: readonly number[] }).children = children[i]));

  const n = joints.length;
  const m = dofs.length;
  const parents = new Int32Array(n);
  const offsets = new Float64Array(3 * n);
  const dofStart = new Int32Array(n + 1);
  joints.forEach((j, i) => {
    parents[i] = j.parent;
    offsets.set(j.offset, 3 * i);
    dofStart[i] = j.dofStart;
  });
  dofStart[n] = m;
  const dofJoint = new Int32Array(m);
  const dofKind = new Uint8Array(m);
  const dofAxis = new Float64Array(3 * m);
  const dofPrincipal = new Int8Array(m);
  const dofMin = new Float64Array(m);
  const dofMax = new Float64Array(m);
  dofs.forEach((d, k) => {
    dofJoint[k] = d.joint;
    dofKind[k] = d.kind === 'rotation' ? 0 : 1;
    dofAxis.set(d.axis, 3 * k);
    dofPrincipal[k] = d.principal;
    dofMin[k] = d.min;
    dofMax[k] = d.max;
  });
  return {
    joints,
    dofs,
    jointCount: n,
    dofCount: m,
    parents,
    offsets,
    dofStart,
    dofJoint,
    dofKind,
    dofAxis,
    dofPrincipal,
    dofMin,
    dofMax,
    roots,
  };
}

/**
 * The kind a joint's DOFs describe: none is fixed, one rotation a hinge, three
 * rotations a ball, three translations and three rotations a free joint, and a first
 * DOF that translates along the offset (the bone) a stretchable bone.
 */
function inferKind(dofs: readonly Dof[], offset: readonly [number, number, number]): JointKind {
  const rot = dofs.filter((d) => d.kind === 'rotation').length;
  const tr = dofs.length - rot;
  if (dofs.length === 0) return 'fixed';
  if (tr === 0 && rot === 1) return 'hinge';
  if (tr === 0 && rot === 3) return 'ball';
  if (tr === 3 && rot === 3) return 'free';
  const len = Math.hypot(offset[0], offset[1], offset[2]);
  const d0 = dofs[0];
  if (tr === 1 && d0.kind === 'translation' && len > 0) {
    const cos = (d0.axis[0] * offset[0] + d0.axis[1] * offset[1] + d0.axis[2] * offset[2]) / len;
    if (cos > 1 - 1e-12) return 'stretch';
  }
  return 'custom';
}

/** A kind given explicitly must match the DOFs. */
function checkKind(where: string, kind: JointKind, dofs: readonly Dof[]): void {
  const rot = dofs.filter((d) => d.kind === 'rotation').length;
  const tr = dofs.length - rot;
  const has = `${rot} rotation${rot === 1 ? '' : 's'} and ${tr} translation${tr === 1 ? '' : 's'}`;
  const need: Partial<Record<JointKind, [boolean, string]>> = {
    fixed: [dofs.length === 0, 'no DOFs'],
    hinge: [rot === 1 && tr === 0, 'exactly one rotation'],
    ball: [rot === 3 && tr === 0, 'exactly three rotations'],
    free: [rot === 3 && tr === 3, 'three translations and three rotations'],
    stretch: [tr >= 1, 'a translation along the bone'],
  };
  const rule = need[kind];
  if (rule && !rule[0]) throw new SkeletonError(`${where}: a ${kind} joint needs ${rule[1]}, but it has ${has}`);
}

/** Index of the first joint with this name, or −1. */
export function findJoint(skeleton: Skeleton, name: string): number {
  return skeleton.joints.findIndex((j) => j.name === name);
}

/** Index of the DOF with this name (e.g. "RightArm.Zrotation"), or −1. */
export function findDof(skeleton: Skeleton, name: string): number {
  return skeleton.dofs.findIndex((d) => d.name === name);
}

/** The pose-vector layout: the name of every entry of θ, in order. */
export function dofNames(skeleton: Skeleton): string[] {
  return skeleton.dofs.map((d) => d.name);
}

/** A pose at rest: θ = 0, clamped into each DOF's limits. */
export function restPose(skeleton: Skeleton): Float64Array {
  const theta = new Float64Array(skeleton.dofCount);
  clampToLimits(skeleton, theta);
  return theta;
}

/** θ_k ← clamp(θ_k, θmin_k, θmax_k) in place; returns θ. */
export function clampToLimits(skeleton: Skeleton, theta: Float64Array): Float64Array {
  const { dofMin, dofMax } = skeleton;
  for (let k = 0, m = Math.min(theta.length, skeleton.dofCount); k < m; k++) {
    const v = theta[k];
    theta[k] = v < dofMin[k] ? dofMin[k] : v > dofMax[k] ? dofMax[k] : v;
  }
  return theta;
}

/** The joints from the root down to joint k, root first. */
export function pathFromRoot(skeleton: Skeleton, k: number): number[] {
  if (!Number.isInteger(k) || k < 0 || k >= skeleton.jointCount)
    throw new RangeError(`no joint ${k}: the skeleton has ${skeleton.jointCount} joints`);
  const path: number[] = [];
  for (let j = k; j >= 0; j = skeleton.parents[j]) path.push(j);
  return path.reverse();
}

// ---- Joint types built from DOFs -----------------------------------------------

export interface Limits {
  readonly min?: number;
  readonly max?: number;
}

/** No DOFs: the joint is rigidly attached to its parent. */
export function fixedJoint(): DofSpec[] {
  return [];
}

/** One rotation about any axis, with limits [θmin, θmax] in radians. */
export function hingeJoint(axis: AxisName | readonly [number, number, number] = 'Z', limits: Limits = {}): DofSpec[] {
  return [{ kind: 'rotation', axis, min: limits.min, max: limits.max }];
}

/**
 * Three rotations composed intrinsically in the given Euler order (R = R_A R_B R_C
 * for order "ABC"), with optional limits per axis in the same order.
 */
export function ballJoint(order: EulerOrder = 'ZXY', limits: readonly [Limits?, Limits?, Limits?] = []): DofSpec[] {
  if (!isEulerOrder(order))
    throw new SkeletonError(
      `a ball joint needs an Euler order (one of ${EULER_ORDERS.join(', ')}), got ${JSON.stringify(order)}`,
    );
  return [...order].map((axis, k) => ({
    kind: 'rotation' as const,
    axis: axis as AxisName,
    min: limits[k]?.min,
    max: limits[k]?.max,
  }));
}

/** The 6-DOF root: three translations in the parent (world) frame, then a ball. */
export function freeJoint(order: EulerOrder = 'ZXY', limits: readonly [Limits?, Limits?, Limits?] = []): DofSpec[] {
  return [
    { kind: 'translation', axis: 'X' },
    { kind: 'translation', axis: 'Y' },
    { kind: 'translation', axis: 'Z' },
    ...ballJoint(order, limits),
  ];
}

/**
 * A stretchable bone: a translation along the bone (the joint's offset direction in
 * its parent's frame), so |l| becomes |l| + θ. Limits default to keeping the bone's
 * length non-negative.
 */
export function stretchDof(offset: readonly [number, number, number], limits: Limits = {}): DofSpec {
  const len = Math.hypot(offset[0], offset[1], offset[2]);
  if (!(len > 0)) throw new SkeletonError('a stretchable bone needs a non-zero offset to stretch along');
  return { kind: 'translation', axis: offset, min: limits.min ?? -len, max: limits.max, label: 'stretch' };
}

/**
 * The DOFs of a joint at the end of a stretchable bone: the stretch first (so that it
 * moves along the bone in the parent's frame, before the joint's own rotations turn
 * anything), then the joint's other DOFs, e.g. stretchJoint(l, hingeJoint('Z')).
 */
export function stretchJoint(
  offset: readonly [number, number, number],
  rest: readonly DofSpec[] = [],
  limits: Limits = {},
): DofSpec[] {
  return [stretchDof(offset, limits), ...rest];
}
