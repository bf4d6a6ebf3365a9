/**
 * The playground's extra effectors in its link, after the chain's own tip effector
 * (whose target is `target=`): `eff=joint1@0.5,0.8,0*0.5;joint2@1,1,0`, each a joint
 * name, `@` its target x,y,z (metres) and an optional `*` weight w (default 1) that
 * scales the effector's three rows of r and J.
 */
import type { Skeleton } from '../kinematics/skeleton';
import { t } from '../i18n';

/** The link errors' words, in the page's language. */
const L = () => t().playground.links;

export interface ExtraEffector {
  readonly joint: number;
  readonly target: readonly [number, number, number];
  readonly weight: number;
}

/** More effectors than this and the stacked J no longer fits the sidebar. */
export const MAX_EXTRA_EFFECTORS = 4;
/** The largest weight a link may give (weights are relative: 100 already swamps the other rows). */
export const MAX_WEIGHT = 100;

const short = (x: number): string => String(Math.round(x * 1e4) / 1e4 + 0);

/** Reads `eff=`; throws an error naming the effector (1-based) and what is wrong. */
export function parseEffectorSpec(text: string, skeleton: Skeleton, base: number): ExtraEffector[] {
  const items = text.split(';');
  if (items.length > MAX_EXTRA_EFFECTORS)
    throw new Error(L().tooManyEffectors(String(items.length), String(MAX_EXTRA_EFFECTORS)));
  return items.map((item, i) => {
    const fail = (m: string) => new Error(L().effector(String(i + 1), item, m));
    const at = item.indexOf('@');
    if (at < 0) throw fail(L().effForm);
    const name = item.slice(0, at);
    const joint = skeleton.joints.findIndex((j) => j.name === name);
    if (joint < 0) throw fail(L().noJoint(name, skeleton.joints.map((j) => j.name).join(', ')));
    if (joint === base) throw fail(L().isBase(name));
    const [xyz, w = '1', ...more] = item.slice(at + 1).split('*');
    if (more.length) throw fail(L().oneWeight);
    const t = xyz.split(',').map(Number);
    if (t.length !== 3 || xyz.split(',').some((s) => s.trim() === '') || !t.every(Number.isFinite))
      throw fail(L().effTarget(xyz));
    const weight = Number(w);
    if (w.trim() === '' || !(weight > 0) || weight > MAX_WEIGHT) throw fail(L().effWeight(w, String(MAX_WEIGHT)));
    return { joint, target: [t[0], t[1], t[2]], weight };
  });
}

/** Writes extra effectors in the link's form (weight 1 left out); parseEffectorSpec reads it back. */
export function formatEffectorSpec(effectors: readonly ExtraEffector[], skeleton: Skeleton): string {
  return effectors
    .map((e) => {
      const w = e.weight === 1 ? '' : `*${short(e.weight)}`;
      return `${skeleton.joints[e.joint].name}@${e.target.map(short).join(',')}${w}`;
    })
    .join(';');
}
