/**
 * Several effectors in the playground: effectors on any joint after the chain's tip,
 * each with a target x, y, z and a weight w. Their rows are stacked under the tip's,
 *   r = [w₁(x̃₁ − f₁(θ)); w₂(x̃₂ − f₂(θ)); …],  J = [w₁J₁; w₂J₂; …]  (3m × n),
 * so when 3m > n the system is over-determined and Gauss–Newton's step takes the left
 * pseudoinverse (JᵀJ)⁻¹Jᵀ. Every edit opens the link with the new eff=, so the page is
 * rebuilt from what a reload reads.
 */
import type { ChainPreset } from '../../explain/chains';
import {
  formatEffectorSpec,
  MAX_EXTRA_EFFECTORS,
  parseEffectorSpec,
  type ExtraEffector,
} from '../../explain/effector-spec';
import { createFkState, forwardKinematics } from '../../kinematics/fk';
import type { Problem } from '../../solvers/problem';
import { el } from '../../ui/el';
import type { ChainScene } from '../../scene/chain-scene';
import { hexNumber, palette } from '../../explain/palette';
import type { PlaygroundSession } from './session';
import { fromDegrees } from './session';
import type { PlaygroundState } from './url-state';
import { t } from '../../i18n';
import { jointName } from '../../explain/words';

const messageOf = (e: unknown): string => (e instanceof Error ? e.message : String(e));
const round = (x: number): number => Math.round(x * 1e4) / 1e4 + 0;

/** Gives the session the link's extra effectors; a bad eff= is dropped and its error returned ("eff: effector 2 …"). */
export function applyExtraEffectors(session: PlaygroundSession, state: PlaygroundState): string | null {
  if (!state.eff) return null;
  try {
    session.setExtraEffectors(parseEffectorSpec(state.eff, session.preset.skeleton, session.preset.base));
    return null;
  } catch (e) {
    state.eff = '';
    return t().playground.links.effField(messageOf(e));
  }
}

/** Draws every extra effector's target as a dot in the scene (the tip's target is the handle). */
export function showExtraTargets(scene: ChainScene, problem: Problem): void {
  const more = problem.effectors.slice(1).map((e) => [...e.target]);
  const ink = new Uint32Array(more.length).fill(hexNumber(palette.target));
  scene.setPoints(more.flat(), ink, more.length);
}

/** J's shape and what it means for Gauss–Newton, in words. */
export function stackedShape(problem: Problem): string {
  const { m, n } = problem;
  const w = t().playground.editors;
  const shape = w.shape(String(m), String(n), String(m / 3));
  if (m > n) return w.overDetermined(shape);
  if (m < n) return w.redundant(shape);
  return w.square(shape);
}

export class EffectorEditor {
  readonly element: HTMLDetailsElement;
  private readonly error: HTMLElement;
  private readonly effectors: ExtraEffector[];

  constructor(
    private readonly preset: ChainPreset,
    state: PlaygroundState,
    problem: Problem,
    linkError: string | null,
    private readonly open: (eff: string) => void,
  ) {
    const { skeleton } = preset;
    this.effectors = state.eff ? parseEffectorSpec(state.eff, skeleton, preset.base) : [];
    const root = (this.element = el('details', 'chain-editor effector-editor'));
    root.open = this.effectors.length > 0 || linkError !== null;
    const w = t().playground.editors;
    root.append(el('summary', undefined, w.severalEffectors));
    this.error = el('p', 'chain-error');
    this.error.setAttribute('role', 'alert');
    this.error.textContent = linkError ? w.linkEffectorsUnread(linkError) : '';
    this.error.hidden = !linkError;
    const first = el('p', 'chain-note', w.firstEffector(jointName(skeleton.joints[preset.effector].name)));
    const list = el('ol', 'bones');
    list.start = 2;
    this.effectors.forEach((e, i) => list.append(this.row(e, i)));
    const add = el('button', undefined, w.addEffector);
    add.type = 'button';
    add.disabled = this.effectors.length >= MAX_EXTRA_EFFECTORS;
    add.onclick = () => this.edit([...this.effectors, this.fresh(state)]);
    const shape = el('p', 'chain-note effector-shape', stackedShape(problem));
    root.append(this.error, first, list, add, shape);
  }

  /** A new effector on the joint halfway along, its target a little off where that joint is at θ₀. */
  private fresh(state: PlaygroundState): ExtraEffector {
    const { skeleton } = this.preset;
    const joint = Math.max(1, Math.floor(skeleton.jointCount / 2));
    const fk = forwardKinematics(skeleton, fromDegrees(this.preset, state.theta0Deg), createFkState(skeleton));
    const p = [fk.p[3 * joint], fk.p[3 * joint + 1], fk.p[3 * joint + 2]];
    return { joint, target: [round(p[0] - 0.1), round(p[1] + 0.1), round(p[2])], weight: 1 };
  }

  private edit(effectors: readonly ExtraEffector[]): void {
    try {
      const text = formatEffectorSpec(effectors, this.preset.skeleton);
      if (text) parseEffectorSpec(text, this.preset.skeleton, this.preset.base);
      this.open(text);
    } catch (e) {
      this.error.textContent = messageOf(e);
      this.error.hidden = false;
    }
  }

  private row(e: ExtraEffector, i: number): HTMLLIElement {
    const li = el('li', 'bone');
    const w = t().playground.editors;
    const n = String(i + 2);
    const replace = (next: ExtraEffector) => this.edit(this.effectors.map((x, k) => (k === i ? next : x)));
    const joint = el('select');
    joint.setAttribute('aria-label', w.effectorJoint(n));
    this.preset.skeleton.joints.forEach((j, k) => {
      if (k !== this.preset.base) joint.append(new Option(j.name, String(k), false, k === e.joint));
    });
    joint.onchange = () => replace({ ...e, joint: Number(joint.value) });
    li.append(el('span', 'bone-name', w.effectorOn(n, jointName(this.preset.skeleton.joints[e.joint].name))), joint);
    const number = (label: string, value: number, step: string, set: (v: number) => ExtraEffector) => {
      const input = el('input');
      input.type = 'number';
      input.step = step;
      input.value = String(value);
      input.setAttribute('aria-label', w.effectorField(n, label));
      input.title = w.effectorField(n, label);
      input.onchange = () => {
        const v = Number(input.value);
        if (input.value.trim() === '' || !Number.isFinite(v)) {
          this.error.textContent = w.fieldNotNumber(n, label, input.value);
          this.error.hidden = false;
          return;
        }
        replace(set(v));
      };
      li.append(input);
    };
    (['x', 'y', 'z'] as const).forEach((c, k) =>
      number(w.targetField(c), e.target[k], '0.05', (v) => ({
        ...e,
        target: e.target.map((t, q) => (q === k ? v : t)) as [number, number, number],
      })),
    );
    number(w.weightField, e.weight, '0.1', (v) => ({ ...e, weight: v }));
    const remove = el('button', 'bone-remove', '×');
    remove.type = 'button';
    remove.setAttribute('aria-label', w.removeEffector(n));
    remove.title = w.removeEffector(n);
    remove.onclick = () => this.edit(this.effectors.filter((_, k) => k !== i));
    li.append(remove);
    return li;
  }
}
