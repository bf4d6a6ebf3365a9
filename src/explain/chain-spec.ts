/**
 * A chain built by hand, in the compact form the playground's link keeps it in
 * (`#/playground?chain=custom&bones=1:hinge:z:-90:90,0.8:ball,0.5:hinge:x`):
 *
 *   bones = bone ("," bone)*
 *   bone  = bone-vector [":" joint]
 *   bone-vector = length | x "/" y "/" z      (metres; a length points along x)
 *   joint = "hinge" [":" axis] [":" min ":" max]   axis: x | y | z | ax/ay/az (default z)
 *         | "ball" [":" order] [":" min ":" max]   order: an Euler order like zxy (default zxy); limits on every axis
 *         | "fixed"
 *
 * Bone i is the link from joint i (whose type is given) to joint i + 1; the joint
 * at the tip of the last bone is the effector. Limits are degrees. A bone with no
 * joint is a hinge about z, so `bones=1,0.8,0.6` is the planar 3-link arm.
 */
import { isEulerOrder, type EulerOrder } from '../kinematics/rotation';
import { t } from '../i18n';

/** The link errors' words, in the page's language. */
const L = () => t().playground.links;

export type Vec3 = readonly [number, number, number];
export type BoneAxis = 'x' | 'y' | 'z' | Vec3;

export type BoneJoint =
  | { readonly type: 'hinge'; readonly axis: BoneAxis; readonly limitsDeg: readonly [number, number] | null }
  | { readonly type: 'ball'; readonly order: EulerOrder; readonly limitsDeg: readonly [number, number] | null }
  | { readonly type: 'fixed' };

export interface BoneSpec {
  /** A length along x, or the bone as a vector in its joint's frame (metres). */
  readonly bone: number | Vec3;
  readonly joint: BoneJoint;
}

/** The most bones a link may hold: more is no longer a chain one reads on screen. */
export const MAX_BONES = 32;
/** The longest bone (m): keeps the view's framing sane and a typo like 10000 out. */
export const MAX_BONE = 100;

export class ChainSpecError extends Error {
  /** Index of the bone at fault (0-based), or −1 for the list as a whole; `detail`: what is wrong with it. */
  constructor(
    readonly bone: number,
    readonly detail: string,
  ) {
    super(bone >= 0 ? t().playground.links.bone(String(bone + 1), detail) : detail);
    this.name = 'ChainSpecError';
  }
}

type Field = keyof ReturnType<typeof t>['playground']['links']['what'];

function number(s: string, what: Field, bone: number): number {
  const v = Number(s);
  if (s.trim() === '' || !Number.isFinite(v)) throw new ChainSpecError(bone, L().fieldNotNumber(L().what[what], s));
  return v;
}

function vector(s: string, what: Field, bone: number): Vec3 {
  const parts = s.split('/');
  if (parts.length !== 3) throw new ChainSpecError(bone, L().fieldVector(L().what[what], s));
  const [x, y, z] = parts.map((p) => number(p, what, bone));
  return [x, y, z];
}

function boneOf(s: string, i: number): number | Vec3 {
  if (s.includes('/')) {
    const v = vector(s, 'bone', i);
    const l = Math.hypot(...v);
    if (l === 0 || l > MAX_BONE) throw new ChainSpecError(i, L().boneVectorLength(s, String(MAX_BONE)));
    return v;
  }
  const l = number(s, 'length', i);
  if (l <= 0 || l > MAX_BONE) throw new ChainSpecError(i, L().boneLength(s, String(MAX_BONE)));
  return l;
}

function limitsOf(rest: readonly string[], i: number): readonly [number, number] | null {
  if (rest.length === 0) return null;
  if (rest.length !== 2) throw new ChainSpecError(i, L().limitsCount(rest.join(':')));
  const min = number(rest[0], 'limit', i);
  const max = number(rest[1], 'limit', i);
  if (!(min < max) || min < -360 || max > 360) throw new ChainSpecError(i, L().limitsOrder(String(min), String(max)));
  return [min, max];
}

function axisOf(s: string, i: number): BoneAxis {
  const a = s.toLowerCase();
  if (a === 'x' || a === 'y' || a === 'z') return a;
  if (!s.includes('/')) throw new ChainSpecError(i, L().unknownAxis(s));
  const v = vector(s, 'axis', i);
  if (Math.hypot(...v) === 0) throw new ChainSpecError(i, L().zeroAxis(s));
  return v;
}

function jointOf(fields: readonly string[], i: number): BoneJoint {
  const [type = 'hinge', ...rest] = fields;
  switch (type.toLowerCase()) {
    case 'hinge': {
      // The axis is optional: a first field that is a number starts the limits.
      const hasAxis = rest.length % 2 === 1 || /^[xyz]$/i.test(rest[0] ?? '') || (rest[0] ?? '').includes('/');
      return {
        type: 'hinge',
        axis: hasAxis ? axisOf(rest[0], i) : 'z',
        limitsDeg: limitsOf(hasAxis ? rest.slice(1) : rest, i),
      };
    }
    case 'ball': {
      const hasOrder = rest.length % 2 === 1 || /^[a-z]{3}$/i.test(rest[0] ?? '');
      const order = hasOrder ? rest[0].toUpperCase() : 'ZXY';
      if (!isEulerOrder(order)) throw new ChainSpecError(i, L().unknownOrder(rest[0]));
      return { type: 'ball', order, limitsDeg: limitsOf(hasOrder ? rest.slice(1) : rest, i) };
    }
    case 'fixed':
      if (rest.length) throw new ChainSpecError(i, L().fixedTakesNothing(rest.join(':')));
      return { type: 'fixed' };
    default:
      throw new ChainSpecError(i, L().unknownJointType(type));
  }
}

/** Reads `bones=`; throws a ChainSpecError that names the bone (1-based) and what is wrong with it. */
export function parseChainSpec(text: string): BoneSpec[] {
  if (text.trim() === '') throw new ChainSpecError(-1, L().noBones);
  const items = text.split(',');
  if (items.length > MAX_BONES) throw new ChainSpecError(-1, L().tooManyBones(String(items.length), String(MAX_BONES)));
  return items.map((item, i) => {
    const [bone, ...joint] = item.trim().split(':');
    return { bone: boneOf(bone, i), joint: jointOf(joint, i) };
  });
}

/** Shortest decimal for the link: 0.1 mm / 0.01° is finer than anyone types. */
const short = (x: number): string => String(Math.round(x * 1e4) / 1e4 + 0);
const vec = (v: Vec3): string => v.map(short).join('/');

/** Writes bones in the link's form; parseChainSpec(formatChainSpec(b)) gives b back (quantised). */
export function formatChainSpec(bones: readonly BoneSpec[]): string {
  return bones
    .map((b) => {
      // A vector along +x is a length: the shorter word for the same bone.
      const alongX = typeof b.bone !== 'number' && b.bone[0] > 0 && b.bone[1] === 0 && b.bone[2] === 0;
      const head = typeof b.bone === 'number' ? short(b.bone) : alongX ? short(b.bone[0]) : vec(b.bone);
      const j = b.joint;
      const lim = j.type !== 'fixed' && j.limitsDeg ? `:${short(j.limitsDeg[0])}:${short(j.limitsDeg[1])}` : '';
      if (j.type === 'fixed') return `${head}:fixed`;
      if (j.type === 'ball') return `${head}:ball${j.order === 'ZXY' ? '' : ':' + j.order.toLowerCase()}${lim}`;
      const axis = typeof j.axis === 'string' ? j.axis : vec(j.axis);
      return `${head}${axis === 'z' ? (lim ? ':hinge' : '') : ':hinge:' + axis}${lim}`;
    })
    .join(',');
}
