/**
 * The pose vector θ and its layout: one entry per DOF in skeleton order, radians for
 * rotations and metres for translations. These functions describe the layout (for
 * panels, the CLI, trace files) and move between θ and named values such as
 * { "RightArm.Zrotation": 0.3 } (for lessons). They allocate; they are not hot.
 */
import { SkeletonError, type DofKind, type Skeleton } from './skeleton';

export interface PoseEntry {
  /** Index in θ. */
  readonly index: number;
  /** Unique name, e.g. "RightArm.Zrotation". */
  readonly name: string;
  readonly joint: string;
  readonly jointIndex: number;
  readonly kind: DofKind;
  /** Unit axis in the joint's frame. */
  readonly axis: readonly [number, number, number];
  readonly min: number;
  readonly max: number;
  readonly unit: 'rad' | 'm';
}

/** Every entry of θ with its joint, kind, axis, limits and unit, in order. */
export function poseLayout(skeleton: Skeleton): PoseEntry[] {
  return skeleton.dofs.map((d) => ({
    index: d.index,
    name: d.name,
    joint: skeleton.joints[d.joint].name,
    jointIndex: d.joint,
    kind: d.kind,
    axis: d.axis,
    min: d.min,
    max: d.max,
    unit: d.kind === 'rotation' ? 'rad' : 'm',
  }));
}

/**
 * The layout as a plain-text table, one line per entry of θ:
 *   "  3  joint1.Zrotation  rotation  (0, 0, 1)  [-1.5708, 1.5708] rad"
 */
export function describePoseLayout(skeleton: Skeleton): string {
  const rows = poseLayout(skeleton);
  const fmt = (v: number) => (Number.isFinite(v) ? String(Number(v.toPrecision(6))) : v > 0 ? '∞' : '−∞');
  const nameWidth = Math.max(4, ...rows.map((r) => r.name.length));
  const idxWidth = String(Math.max(0, rows.length - 1)).length;
  const lines = rows.map((r) =>
    [
      String(r.index).padStart(idxWidth),
      r.name.padEnd(nameWidth),
      r.kind.padEnd(11),
      `(${r.axis.map(fmt).join(', ')})`,
      `[${fmt(r.min)}, ${fmt(r.max)}] ${r.unit}`,
    ].join('  '),
  );
  return `${skeleton.dofCount} DOF${skeleton.dofCount === 1 ? '' : 's'} in ${skeleton.jointCount} joints\n${lines.join('\n')}`;
}

/**
 * θ from named values: every DOF listed by name gets its value, the others keep the
 * value in `base` (θ = 0 if no base is given). Unknown names and non-finite values
 * are errors that say which name.
 */
export function poseFromNamed(
  skeleton: Skeleton,
  values: Readonly<Record<string, number>>,
  base?: ArrayLike<number>,
): Float64Array {
  const theta = new Float64Array(skeleton.dofCount);
  if (base) {
    if (base.length !== skeleton.dofCount)
      throw new SkeletonError(`base pose has ${base.length} values, the skeleton has ${skeleton.dofCount} DOFs`);
    for (let k = 0; k < theta.length; k++) theta[k] = base[k];
  }
  const index = new Map(skeleton.dofs.map((d) => [d.name, d.index]));
  for (const [name, value] of Object.entries(values)) {
    const k = index.get(name);
    if (k === undefined)
      throw new SkeletonError(
        `unknown DOF "${name}" (the skeleton's DOFs are ${skeleton.dofs.map((d) => d.name).join(', ') || 'none'})`,
      );
    if (typeof value !== 'number' || !Number.isFinite(value))
      throw new SkeletonError(`DOF "${name}": value must be a finite number, got ${String(value)}`);
    theta[k] = value;
  }
  return theta;
}

/** θ as named values, { "joint0.Zrotation": θ_0, … }, in layout order. */
export function namedPose(skeleton: Skeleton, theta: ArrayLike<number>): Record<string, number> {
  if (theta.length !== skeleton.dofCount)
    throw new SkeletonError(`pose has ${theta.length} values, the skeleton has ${skeleton.dofCount} DOFs`);
  const out: Record<string, number> = {};
  for (const d of skeleton.dofs) out[d.name] = theta[d.index];
  return out;
}
