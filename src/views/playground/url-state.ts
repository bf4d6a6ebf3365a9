/**
 * The playground's view state and its link: every field that changes what is on
 * screen is in the query, so a copied link reopens the same moment. Values are
 * quantised when they are set (see quantise*), so writing and reading a link gives
 * back exactly the state that was recorded, and the re-recorded trace is identical.
 */
import type { SolverKind } from '../../trace/trace';
import type { ChainPreset } from '../../explain/chains';
import { SOLVER_KINDS } from '../../solvers/registry';
import type { Granularity } from '../../trace/player';
import type { OptionValue } from '../../ui/params-panel';
import {
  DEFAULT_PLAYGROUND_OVERLAYS,
  linkWordOf,
  overlayOfLinkWord,
  PLAYGROUND_OVERLAYS,
  type PlaygroundOverlay,
} from '../../explain/overlays';
import { parseOrient, type Quaternion } from './orient-link';
import { defaultJacobianWords, readJacobianWords, writeJacobianWords, type JacobianWords } from './jacobian-link';
import { t } from '../../i18n';

/** The link errors' words, in the page's language. */
const L = () => t().playground.links;

export type Mode = 'ik' | 'fk';

export interface PlaygroundState {
  chain: string;
  /** A chain built by hand: its bones (link: chain=custom&bones=…, src/explain/chain-spec.ts). */
  bones?: string;
  /** Effectors after the chain's tip, in the link's form (eff=, src/explain/effector-spec.ts); '' = none. */
  eff?: string;
  mode: Mode;
  solver: SolverKind;
  /** Solver options that differ from the solver's defaults. */
  options: Record<string, OptionValue>;
  /** Joint limits honoured by the solver. */
  limits: boolean;
  target: [number, number, number];
  /** The target orientation Q̃ (x, y, z, w), or null: position only (link: orient=x,y,z,w). */
  orientation: Quaternion | null;
  /** Start pose θ₀ in degrees (metres for a translation DOF), one per DOF; empty = the chain's own. */
  theta0Deg: number[];
  /** Event index of the playback cursor; −1 = the end of the trace. */
  cursor: number;
  granularity: Granularity;
  overlays: PlaygroundOverlay[];
  /** The θ-space panel beside the 3D view (link: ts=on|off; the default is on for a chain with two moving DOFs). */
  thetaSpace: boolean;
  /** The two DOFs (indices into θ) the θ-space panel spans; null = the first two moving DOFs (link: dofs=i,j). */
  thetaDofs: [number, number] | null;
  /** The Jacobian panels (jacobian-link.ts: jac=on, jac.h, jac.fd, null=rest|limits). */
  jacobians: JacobianWords;
}

/** `thetaSpace`: whether the chain's playground opens with the θ-space panel (its own default). */
export function defaultState(
  chain: string,
  target: readonly number[],
  theta0Deg: readonly number[],
  thetaSpace = false,
): PlaygroundState {
  return {
    chain,
    mode: 'ik',
    solver: 'lm',
    options: {},
    limits: true,
    target: [target[0], target[1], target[2]],
    orientation: null,
    theta0Deg: [...theta0Deg],
    cursor: -1,
    granularity: 'iteration',
    overlays: [...DEFAULT_PLAYGROUND_OVERLAYS],
    thetaSpace,
    thetaDofs: null,
    jacobians: defaultJacobianWords(),
  };
}

/** A chain's own defaults; one with two DOFs (the lecture's planar arm) opens with its θ-space beside the 3D view. */
export function baseState(preset: ChainPreset): PlaygroundState {
  const s = defaultState(preset.id, preset.target, preset.theta0Deg, preset.skeleton.dofCount === 2);
  return preset.bones === undefined ? s : { ...s, bones: preset.bones };
}

/** Metres to 0.1 mm: finer than anyone drags, coarse enough for a readable link. */
export const quantiseMetres = (x: number): number => Math.round(x * 1e4) / 1e4 + 0;
/** Degrees to 0.01°. */
export const quantiseDegrees = (x: number): number => Math.round(x * 100) / 100 + 0;

const num = (s: string): number => {
  const v = Number(s);
  if (s.trim() === '' || !Number.isFinite(v)) throw new Error(L().notNumber(s));
  return v;
};

export function writeState(s: PlaygroundState, base: PlaygroundState): URLSearchParams {
  const q = new URLSearchParams();
  q.set('chain', s.chain);
  if (s.bones !== undefined) q.set('bones', s.bones);
  if (s.eff) q.set('eff', s.eff);
  if (s.mode !== 'ik') q.set('mode', s.mode);
  q.set('solver', s.solver);
  q.set('target', s.target.join(','));
  if (s.orientation) q.set('orient', s.orientation.join(','));
  if (s.theta0Deg.join(',') !== base.theta0Deg.join(',')) q.set('theta0', s.theta0Deg.join(','));
  if (!s.limits) q.set('limits', 'off');
  for (const k of Object.keys(s.options).sort()) q.set(`o.${k}`, String(s.options[k]));
  if (s.granularity !== 'iteration') q.set('g', s.granularity);
  if (s.cursor >= 0) q.set('t', String(s.cursor));
  if (s.overlays.join(',') !== DEFAULT_PLAYGROUND_OVERLAYS.join(',')) {
    q.set('show', s.overlays.map(linkWordOf).join(',') || 'none');
  }
  if (s.thetaSpace !== base.thetaSpace) q.set('ts', s.thetaSpace ? 'on' : 'off');
  if (s.thetaDofs) q.set('dofs', s.thetaDofs.join(','));
  writeJacobianWords(s.jacobians, q);
  return q;
}

/**
 * Reads a link over the defaults of its chain. A bad field is reported (`problems`)
 * and left at its default, so one typo in a slide's link still opens the page.
 */
export function readState(
  q: URLSearchParams,
  base: PlaygroundState,
  dofCount: number,
): { state: PlaygroundState; problems: string[] } {
  const s: PlaygroundState = {
    ...base,
    options: {},
    target: [...base.target],
    theta0Deg: [...base.theta0Deg],
    overlays: [...base.overlays],
    thetaDofs: base.thetaDofs ? [base.thetaDofs[0], base.thetaDofs[1]] : null,
  };
  const problems: string[] = [];
  const field = (name: string, f: (v: string) => void) => {
    const v = q.get(name);
    if (v === null) return;
    try {
      f(v);
    } catch (e) {
      problems.push(L().field(name, (e as Error).message));
    }
  };
  field('eff', (v) => (s.eff = v));
  field('mode', (v) => {
    if (v !== 'ik' && v !== 'fk') throw new Error(L().unknownMode(v));
    s.mode = v;
  });
  field('solver', (v) => {
    if (!(SOLVER_KINDS as readonly string[]).includes(v))
      throw new Error(L().unknownSolver(v, SOLVER_KINDS.join(', ')));
    s.solver = v as SolverKind;
  });
  field('target', (v) => {
    const t = v.split(',').map(num);
    if (t.length !== 3) throw new Error(L().threeNumbers(String(t.length)));
    s.target = [t[0], t[1], t[2]];
  });
  field('orient', (v) => {
    s.orientation = parseOrient(v);
  });
  field('theta0', (v) => {
    const t = v.split(',').map(num);
    if (t.length !== dofCount) throw new Error(L().angles(String(dofCount), String(t.length)));
    s.theta0Deg = t;
  });
  field('limits', (v) => {
    s.limits = !(v === 'off' || v === 'false' || v === '0');
  });
  field('g', (v) => {
    if (v !== 'iteration' && v !== 'event') throw new Error(L().unknownGranularity(v));
    s.granularity = v;
  });
  field('t', (v) => {
    const t = num(v);
    if (!Number.isInteger(t) || t < 0) throw new Error(L().eventIndex(v));
    s.cursor = t;
  });
  field('show', (v) => {
    const list = v === 'none' ? [] : v.split(',');
    const overlays = list.map((o) => {
      const overlay = overlayOfLinkWord(o);
      const expected = PLAYGROUND_OVERLAYS.map(linkWordOf).join(', ');
      if (!overlay) throw new Error(L().unknownOverlay(o, expected));
      return overlay;
    });
    s.overlays = overlays;
  });
  field('ts', (v) => {
    if (!['on', 'off', 'true', 'false', '1', '0'].includes(v)) throw new Error(L().onOrOff(v));
    s.thetaSpace = v === 'on' || v === 'true' || v === '1';
  });
  field('dofs', (v) => {
    const d = v.split(',').map(num);
    if (d.length !== 2 || !d.every((k) => Number.isInteger(k) && k >= 0 && k < dofCount) || d[0] === d[1]) {
      throw new Error(L().dofPair(String(dofCount - 1), v));
    }
    s.thetaDofs = [d[0], d[1]];
  });
  s.jacobians = readJacobianWords(q, problems);
  for (const [k, v] of q) {
    if (!k.startsWith('o.')) continue;
    const name = k.slice(2);
    s.options[name] =
      v === 'true' ? true : v === 'false' ? false : v.trim() !== '' && Number.isFinite(Number(v)) ? Number(v) : v;
  }
  return { state: s, problems };
}
