/**
 * Which joints of a character are hands, feet and heads, and on which side, read
 * from their names and the tree. It serves the effector picker (hands and feet
 * first) and the default bases (the shoulder for a hand, the hip for a foot).
 *
 * Names differ between files (LeftHand, lWrist, L_Hand, hand_l, mixamorig:LeftHand),
 * so a role is a name pattern, and the base is found structurally: the joint two
 * levels above the hand or foot (hand → forearm → upper arm at the shoulder;
 * foot → shin → thigh at the hip), which holds for every common skeleton.
 */
import type { Skeleton } from '../kinematics/skeleton';

export type JointRole = 'hand' | 'foot' | 'toe' | 'head' | 'other';
export type Side = 'left' | 'right' | null;

export interface JointInfo {
  readonly joint: number;
  readonly name: string;
  readonly role: JointRole;
  readonly side: Side;
  readonly endSite: boolean;
}

const ROLE_PATTERNS: readonly [JointRole, RegExp][] = [
  ['toe', /toe/i],
  ['hand', /hand|wrist/i],
  ['foot', /foot|ankle/i],
  ['head', /head/i],
];
const FINGER = /finger|thumb|index|middle|ring|pinky|little/i;

/** The side a name says: "Left…", "l" before a capital or separator, "…_l", "L_…". */
export function sideOfName(name: string): Side {
  const bare = name.replace(/^.*[:|]/, '');
  if (/^left|left$|[_\s.]left/i.test(bare) || /^l(?=[A-Z_.\s])|[_.\s]l$/.test(bare) || /^L_/.test(bare)) return 'left';
  if (/^right|right$|[_\s.]right/i.test(bare) || /^r(?=[A-Z_.\s])|[_.\s]r$/.test(bare) || /^R_/.test(bare))
    return 'right';
  return null;
}

/** The role of one joint: an End Site takes its parent's role, so "lWrist_end" is a hand. */
export function jointInfo(skeleton: Skeleton, j: number): JointInfo {
  const joint = skeleton.joints[j];
  const own = joint.endSite && joint.parent >= 0 ? skeleton.joints[joint.parent].name : joint.name;
  let role: JointRole = 'other';
  if (!FINGER.test(own))
    for (const [r, re] of ROLE_PATTERNS)
      if (re.test(own)) {
        role = r;
        break;
      }
  return { joint: j, name: joint.name, role, side: sideOfName(own), endSite: joint.endSite };
}

const ROLE_RANK: Record<JointRole, number> = { hand: 0, foot: 1, head: 2, toe: 3, other: 4 };

/**
 * Every joint that can be an effector (all but the roots), hands and feet first:
 * left hand, right hand, left foot, right foot, head, toes, the other joints in
 * skeleton order, then the End Sites in the same order (hand ends first).
 */
export function effectorCandidates(skeleton: Skeleton): JointInfo[] {
  const infos = skeleton.joints.filter((x) => x.parent >= 0).map((x) => jointInfo(skeleton, x.index));
  const sideRank = (s: Side) => (s === 'left' ? 0 : s === 'right' ? 1 : 2);
  return infos.sort(
    (a, b) =>
      Number(a.endSite) - Number(b.endSite) ||
      ROLE_RANK[a.role] - ROLE_RANK[b.role] ||
      (a.role === 'other' ? 0 : sideRank(a.side) - sideRank(b.side)) ||
      a.joint - b.joint,
  );
}

/** The first non-End-Site joint with this role and side, or −1. */
export function findRole(skeleton: Skeleton, role: JointRole, side: Side): number {
  for (const j of skeleton.joints) {
    if (j.endSite) continue;
    const info = jointInfo(skeleton, j.index);
    if (info.role === role && info.side === side) return j.index;
  }
  return -1;
}

/** The ancestor `levels` steps up from joint j (stopping at the root). */
export function ancestorAt(skeleton: Skeleton, j: number, levels: number): number {
  let k = j;
  for (let i = 0; i < levels && skeleton.parents[k] >= 0; i++) k = skeleton.parents[k];
  return k;
}

/**
 * The default base for an effector: for a hand, its shoulder (the upper-arm joint,
 * two above the wrist); for a foot or toe, its hip (the thigh joint, two above the
 * ankle); otherwise the root of its tree, so the whole body may move. An End Site
 * counts from its joint.
 */
export function defaultBase(skeleton: Skeleton, effector: number): number {
  const info = jointInfo(skeleton, effector);
  let limbEnd = skeleton.joints[effector].endSite ? skeleton.parents[effector] : effector;
  if (info.role === 'toe') {
    // Toe → foot: the hip is two above the foot.
    const foot = skeleton.parents[limbEnd];
    if (foot >= 0) limbEnd = foot;
  }
  if (info.role === 'hand' || info.role === 'foot' || info.role === 'toe') {
    const base = ancestorAt(skeleton, limbEnd, 2);
    if (base !== effector && skeleton.parents[base] >= 0) return base;
  }
  return ancestorAt(skeleton, effector, Number.MAX_SAFE_INTEGER);
}

/** Whether a is an ancestor of b (or b itself). */
export function isAncestor(skeleton: Skeleton, a: number, b: number): boolean {
  for (let k = b; k >= 0; k = skeleton.parents[k]) if (k === a) return true;
  return false;
}
