/**
 * The playground's chain from a link: a preset by name (`chain=arm3`), or a chain
 * built by hand (`chain=custom&bones=…`, chain-spec.ts) made into a preset with a
 * start pose and a target of its own.
 */
import { mixedChain, type LinkSpec } from '../kinematics/chains';
import { toRadians } from '../kinematics/units';
import { t } from '../i18n';
import { chainPreset, chainReach, DEFAULT_CHAIN, type ChainPreset } from './chains';
import { isEulerOrder } from '../kinematics/rotation';
import type { Skeleton } from '../kinematics/skeleton';
import { formatChainSpec, parseChainSpec, type BoneJoint, type BoneSpec } from './chain-spec';

export const CUSTOM_CHAIN = 'custom';

const AXES = { x: 'X', y: 'Y', z: 'Z' } as const;

function linkOf(b: BoneSpec): LinkSpec {
  const j = b.joint;
  const limits =
    j.type !== 'fixed' && j.limitsDeg ? { min: toRadians(j.limitsDeg[0]), max: toRadians(j.limitsDeg[1]) } : {};
  switch (j.type) {
    case 'fixed':
      return { type: 'fixed', bone: b.bone };
    case 'hinge':
      return { type: 'hinge', bone: b.bone, axis: typeof j.axis === 'string' ? AXES[j.axis] : j.axis, limits };
    case 'ball':
      return { type: 'ball', bone: b.bone, order: j.order, limits: [limits, limits, limits] };
  }
}

/** Inside a joint's limits (degrees): a start angle that is not on a limit. */
const within = (deg: number, lim: readonly [number, number] | null): number =>
  lim ? Math.min(Math.max(deg, lim[0] + 0.25 * (lim[1] - lim[0])), lim[1] - 0.25 * (lim[1] - lim[0])) : deg;

/** A chain of hand-built bones as a playground preset; its start pose bends every joint a little (a straight chain is singular). */
export function customChainPreset(bones: readonly BoneSpec[]): ChainPreset {
  const skeleton = mixedChain(bones.map(linkOf));
  const planar = bones.every(
    (b) =>
      (typeof b.bone === 'number' || b.bone[2] === 0) &&
      (b.joint.type === 'fixed' || (b.joint.type === 'hinge' && b.joint.axis === 'z')),
  );
  const theta0Deg = bones.flatMap((b) =>
    b.joint.type === 'hinge'
      ? [within(15, b.joint.limitsDeg)]
      : b.joint.type === 'ball'
        ? [within(10, b.joint.limitsDeg), within(10, b.joint.limitsDeg), within(0, b.joint.limitsDeg)]
        : [],
  );
  const effector = skeleton.jointCount - 1;
  const { rMax } = chainReach(skeleton, 0, effector);
  // A first target at 0.7 of the reach, up and to the side (out of the plane for a spatial chain).
  const d: [number, number, number] = planar ? [0.77, 0.64, 0] : [0.6, 0.7, 0.38];
  const target = d.map((c) => Math.round(c * 0.7 * rMax * 1e4) / 1e4 + 0) as [number, number, number];
  const spec = formatChainSpec(bones);
  return {
    id: CUSTOM_CHAIN,
    get title() {
      return t().playground.customChain(String(bones.length));
    },
    planar,
    skeleton,
    effector,
    base: 0,
    theta0Deg,
    target,
    bones: spec,
  };
}

/** What a link's page is built for: the same key means the same skeleton and effectors (the rest applies in place). */
export function chainKeyOf(query: URLSearchParams): string {
  const chain = query.get('chain') ?? DEFAULT_CHAIN;
  const eff = query.get('eff') ?? '';
  return `${chain === CUSTOM_CHAIN ? `${chain}:${query.get('bones') ?? ''}` : chain}|${eff}`;
}

/** The chain a link asks for; throws an error that says where (chain or bones) and what. */
export function chainOfLink(query: URLSearchParams): ChainPreset {
  const chain = query.get('chain') ?? DEFAULT_CHAIN;
  if (chain !== CUSTOM_CHAIN) {
    try {
      return chainPreset(chain);
    } catch (e) {
      throw new Error(t().playground.links.chainField(e instanceof Error ? e.message : String(e)), { cause: e });
    }
  }
  const bones = query.get('bones');
  if (bones === null) throw new Error(t().playground.links.bonesMissing);
  try {
    return customChainPreset(parseChainSpec(bones));
  } catch (e) {
    throw new Error(t().playground.links.bonesField(e instanceof Error ? e.message : String(e)), { cause: e });
  }
}

const LETTERS: readonly ('x' | 'y' | 'z')[] = ['x', 'y', 'z'];
const deg = (r: number): number => Math.round(((r * 180) / Math.PI) * 100) / 100 + 0;

/**
 * A serial chain's bones in the link's form, so that a preset can be edited as a custom
 * chain; null for a chain the form cannot say (branches, translations, two-axis joints).
 */
export function bonesOfSkeleton(skeleton: Skeleton): BoneSpec[] | null {
  const { joints } = skeleton;
  const bones: BoneSpec[] = [];
  for (let i = 0; i + 1 < joints.length; i++) {
    if (joints[i + 1].parent !== i) return null;
    const dofs = joints[i].dofs;
    if (dofs.some((d) => d.kind !== 'rotation')) return null;
    const lim = dofs[0] && Number.isFinite(dofs[0].min) && Number.isFinite(dofs[0].max);
    const limitsDeg = lim ? ([deg(dofs[0].min), deg(dofs[0].max)] as const) : null;
    let joint: BoneJoint;
    if (dofs.length === 0) joint = { type: 'fixed' };
    else if (dofs.length === 1) {
      const a = dofs[0];
      joint = {
        type: 'hinge',
        axis: a.principal >= 0 ? LETTERS[a.principal] : [a.axis[0], a.axis[1], a.axis[2]],
        limitsDeg,
      };
    } else if (dofs.length === 3 && dofs.every((d) => d.principal >= 0)) {
      const order = dofs
        .map((d) => LETTERS[d.principal])
        .join('')
        .toUpperCase();
      if (!isEulerOrder(order)) return null;
      joint = { type: 'ball', order, limitsDeg };
    } else return null;
    const o = joints[i + 1].offset;
    bones.push({ bone: o[1] === 0 && o[2] === 0 && o[0] > 0 ? o[0] : [o[0], o[1], o[2]], joint });
  }
  return bones.length ? bones : null;
}
