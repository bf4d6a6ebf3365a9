/**
 * The "Character IK" section of the sidebar: which joint is dragged (the effector),
 * the base the chain hangs from (auto, or any joint), the solver, the pinned hands
 * and feet, the IK status line, and "apply the last edit to frames" (range, fade,
 * blend mode). It holds these choices; the drag (ik-drag.ts) reads them.
 */
import type { Skeleton } from '../../kinematics/skeleton';
import type { BlendMode, RangeOptions } from '../../motion/blend';
import { resolveBase, type SolverChoice } from '../../motion/character-ik';
import { defaultBase, effectorCandidates, jointInfo } from '../../motion/joint-roles';
import { methodLabels } from '../../explain/method-colors';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { labelled, numberInput } from './fields';
import { MOTION_SOLVERS, solverByKind } from './solvers';

/** Pins offered as check boxes: the hands and feet. */
const PIN_ROLES = new Set(['hand', 'foot']);
const BLEND_MODES: readonly BlendMode[] = ['offset', 'pose'];

export interface IkPanelHost {
  /** The effector, base or pins changed: mark the joints again and draw. */
  choiceChanged(): void;
  applyRange(): void;
}

export class IkPanel {
  readonly element = el('section', 'motion-ik');
  /** The IK status line (the drag writes its result here). */
  readonly status = el('p', 'ik-status');
  private readonly effectorSel = el('select');
  private readonly baseSel = el('select');
  private readonly solverSel = el('select');
  private readonly pinBox = el('div', 'pin-boxes');
  private readonly rangeFrom = numberInput(0, 1, 0);
  private readonly rangeTo = numberInput(0, 1, 0);
  private readonly rangeFade = numberInput(8, 1, 0);
  private readonly rangeMode = el('select');
  private skeleton: Skeleton | null = null;
  private _effector = -1;
  private baseChoice: number | 'auto' = 'auto';
  private _pins = new Set<number>();

  constructor(private readonly host: IkPanelHost) {
    const w = t().motion.ik;
    const sec = this.element;
    sec.append(el('h3', '', w.heading));
    const p = el('p', 'muted', w.intro);
    this.effectorSel.addEventListener('change', () => this.setEffector(Number(this.effectorSel.value)));
    this.baseSel.addEventListener('change', () => {
      this.baseChoice = this.baseSel.value === 'auto' ? 'auto' : Number(this.baseSel.value);
      this.host.choiceChanged();
      this.describeBase();
    });
    for (const s of MOTION_SOLVERS) this.solverSel.add(new Option(methodLabels[s.kind] ?? s.kind, s.kind));
    this.solverSel.value = 'lm';
    this.effectorSel.setAttribute('aria-label', w.effectorLabel);
    this.baseSel.setAttribute('aria-label', w.base);
    this.solverSel.setAttribute('aria-label', w.solver);
    for (const mode of BLEND_MODES) this.rangeMode.add(new Option(w.blendModes[mode], mode));
    const rangeBtn = el('button', '', w.applyRange);
    rangeBtn.type = 'button';
    rangeBtn.onclick = () => this.host.applyRange();
    const range = el('div', 'range-row');
    range.append(labelled(w.from, this.rangeFrom), labelled(w.to, this.rangeTo), labelled(w.fade, this.rangeFade));
    sec.append(
      p,
      labelled(w.effector, this.effectorSel),
      labelled(w.base, this.baseSel),
      labelled(w.solver, this.solverSel),
      el('div', 'field-label', w.pins),
      this.pinBox,
      this.status,
      el('h4', '', w.rangeHeading),
      range,
      labelled(w.blend, this.rangeMode),
      rangeBtn,
    );
  }

  /** The joint dragged, or −1. */
  get effector(): number {
    return this._effector;
  }
  get pins(): ReadonlySet<number> {
    return this._pins;
  }
  get pinList(): number[] {
    return [...this._pins];
  }
  get base(): number | 'auto' {
    return this.baseChoice;
  }

  /** The base joint in force (auto resolved from the effector and the pins). */
  resolvedBase(): number {
    if (!this.skeleton) throw new Error('no skeleton loaded');
    return resolveBase(this.skeleton, this._effector, this.pinList, this.baseChoice);
  }

  choice(): SolverChoice {
    return { solver: solverByKind(this.solverSel.value) };
  }

  /** The frames "apply to range" covers and how. */
  range(): RangeOptions {
    const mode = BLEND_MODES.find((m) => m === this.rangeMode.value) ?? 'offset';
    const from = Number(this.rangeFrom.value),
      to = Number(this.rangeTo.value),
      fade = Number(this.rangeFade.value);
    return { from, to, fade, mode };
  }

  /** Frames around an edited frame k become the range offered. */
  proposeRange(k: number, frameCount: number): void {
    this.rangeFrom.value = String(Math.max(0, k - 10));
    this.rangeTo.value = String(Math.min(frameCount - 1, k + 10));
  }

  /** A new skeleton: its joints in the menus, its hands and feet as pins, a hand as the effector. */
  setSkeleton(s: Skeleton, frameCount: number): void {
    this.skeleton = s;
    this._pins = new Set();
    this.baseChoice = 'auto';
    const w = t().motion.ik;
    const cands = effectorCandidates(s);
    this.effectorSel.textContent = '';
    this.effectorSel.add(new Option(w.none, '-1'));
    const limbs = el('optgroup');
    limbs.label = w.handsAndFeet;
    const rest = el('optgroup');
    rest.label = w.otherJoints;
    for (const c of cands) {
      const group = (c.role === 'hand' || c.role === 'foot') && !c.endSite ? limbs : rest;
      group.appendChild(new Option(c.name, String(c.joint)));
    }
    this.effectorSel.append(limbs, rest);
    this.baseSel.textContent = '';
    this.baseSel.add(new Option(w.auto, 'auto'));
    for (const j of s.joints) this.baseSel.add(new Option(j.name, String(j.index)));
    this.pinBox.textContent = '';
    for (const c of cands) {
      if (!PIN_ROLES.has(c.role) || c.endSite) continue;
      const box = el('input');
      box.type = 'checkbox';
      box.dataset.joint = String(c.joint);
      box.addEventListener('change', () => {
        if (box.checked) this._pins.add(c.joint);
        else this._pins.delete(c.joint);
        this.host.choiceChanged();
        this.describeBase();
      });
      const l = el('label', 'pin');
      l.append(box, ` ${c.name}`);
      this.pinBox.appendChild(l);
    }
    this.rangeTo.value = String(frameCount - 1);
    this.rangeFrom.max = this.rangeTo.max = String(frameCount - 1);
    const hand = cands.find((c) => c.role === 'hand' && !c.endSite);
    this.setEffector(hand ? hand.joint : -1);
  }

  setEffector(j: number): void {
    this._effector = j;
    this.effectorSel.value = String(j);
    this._pins.delete(j);
    for (const box of this.pinBox.querySelectorAll('input')) {
      const pj = Number(box.dataset.joint);
      box.checked = this._pins.has(pj);
      box.disabled = pj === j;
    }
    this.host.choiceChanged();
    this.describeBase();
  }

  /** "auto (LeftFoot, planted)" and what a drag will move. */
  private describeBase(): void {
    const s = this.skeleton;
    if (!s) return;
    const w = t().motion.ik;
    const auto = this.baseSel.options[0];
    if (this._effector < 0) {
      auto.text = w.auto;
      this.status.textContent = w.chooseEffector;
      return;
    }
    const b = this.resolvedBase();
    const planted = !jointInfo(s, b).endSite && b !== defaultBase(s, this._effector) && this._pins.has(b);
    auto.text = planted ? w.autoPlanted(s.joints[b].name) : w.autoBase(s.joints[b].name);
    this.status.textContent = w.dragWhat(s.joints[this._effector].name, s.joints[b].name);
  }
}
