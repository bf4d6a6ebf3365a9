/**
 * The chains the playground offers, by the stable names that links use
 * (`#/playground?chain=arm3`). Renaming one breaks instructors' slides: add, don't rename.
 */
import { createSkeleton, hingeJoint, type JointSpec, type Skeleton } from '../kinematics/skeleton';
import { planarArm, serialChain } from '../kinematics/chains';
import { toRadians } from '../kinematics/units';
import { t } from '../i18n';

export interface ChainPreset {
  readonly id: string;
  readonly title: string;
  /** All hinges about z with bones in the xy plane: drawn and dragged in that plane. */
  readonly planar: boolean;
  readonly skeleton: Skeleton;
  /** Effector joint (the tip) and base joint (fixed). */
  readonly effector: number;
  readonly base: number;
  /** Start pose θ₀ in degrees, one per DOF, and a first target. */
  readonly theta0Deg: readonly number[];
  readonly target: readonly [number, number, number];
  /** A chain built by hand (id "custom"): its bones in the link's form (chain-spec.ts). */
  readonly bones?: string;
}

/** The presets' ids, the names links use. */
type PresetId = keyof ReturnType<typeof t>['playground']['chains'];

function preset(
  id: PresetId,
  planar: boolean,
  skeleton: Skeleton,
  theta0Deg: number[],
  target: [number, number, number],
): ChainPreset {
  const effector = skeleton.jointCount - 1;
  // The title is read when it is shown, so a preset made once speaks the page's current language.
  return {
    id,
    get title() {
      return t().playground.chains[id];
    },
    planar,
    skeleton,
    effector,
    base: 0,
    theta0Deg,
    target,
  };
}

/** 20 hinges alternating about z and x, bones along y: a long spatial chain (the speed budget's chain). */
function twentyHinges(): Skeleton {
  const specs: JointSpec[] = [];
  for (let i = 0; i <= 20; i++) {
    specs.push({
      name: i === 20 ? 'end' : `joint${i}`,
      parent: i - 1,
      offset: i === 0 ? [0, 0, 0] : [0, 0.15, 0],
      dofs: i === 20 ? [] : hingeJoint(i % 2 === 0 ? 'Z' : 'X'),
    });
  }
  return createSkeleton(specs);
}

const builders: (() => ChainPreset)[] = [
  () => preset('arm2', true, planarArm([1, 0.8]), [20, 40], [1.1, 0.9, 0]),
  () => preset('arm3', true, planarArm([1, 0.8, 0.6]), [15, 30, 30], [1.2, 1.0, 0]),
  () =>
    preset(
      'arm4',
      true,
      planarArm([0.8, 0.7, 0.6, 0.5], { min: toRadians(-120), max: toRadians(120) }),
      [10, 20, 20, 20],
      [1.0, 1.2, 0],
    ),
  () =>
    preset(
      'ball3',
      false,
      serialChain({ lengths: [1, 0.8, 0.6], joint: 'ball', order: 'ZXY', direction: 'Y' }),
      [10, 10, 0, 20, 0, 0, 20, 0, 0],
      [0.9, 1.4, 0.6],
    ),
  () =>
    preset(
      'chain20',
      false,
      twentyHinges(),
      Array.from({ length: 20 }, (_, i) => (i % 2 ? 4 : 6)),
      [1.2, 2.0, 0.8],
    ),
];

let cache: Map<string, ChainPreset> | null = null;

export function chainPresets(): ChainPreset[] {
  if (!cache)
    cache = new Map(
      builders.map((b) => {
        const p = b();
        return [p.id, p];
      }),
    );
  return [...cache.values()];
}

export const DEFAULT_CHAIN = 'arm3';

/** The preset with this id; throws an error naming the ids that exist. */
export function chainPreset(id: string): ChainPreset {
  const p = chainPresets().find((c) => c.id === id);
  if (!p)
    throw new Error(
      t().playground.links.unknownChain(
        id,
        chainPresets()
          .map((c) => c.id)
          .join(', '),
      ),
    );
  return p;
}

/**
 * Reach of the path from base to effector, for unlimited joints (the lecture's
 * figure 9): r_max = Σ lᵢ and r_min = max(0, 2 max lᵢ − Σ lᵢ).
 */
export function chainReach(skeleton: Skeleton, base: number, effector: number): { rMin: number; rMax: number } {
  let sum = 0,
    longest = 0;
  for (let j = effector; j >= 0 && j !== base; j = skeleton.parents[j]) {
    const l = Math.hypot(...skeleton.joints[j].offset);
    sum += l;
    longest = Math.max(longest, l);
  }
  return { rMin: Math.max(0, 2 * longest - sum), rMax: sum };
}
