/**
 * The playground's chain editor: a row per bone (length, joint type, hinge axis,
 * limits in degrees, remove) and "Add bone", and a BVH file whose path from the root
 * to a chosen joint becomes the chain. Every edit opens the link of the new chain
 * (`chain=custom&bones=…`), so the page, its solve and its link are rebuilt from the
 * same words a reload reads; the control that was edited gets the focus back.
 */
import { readBvh } from '../../bvh/read';
import type { BvhClip } from '../../bvh/clip';
import { bvhChainBones, bvhChainEnds, MAX_BVH_BYTES } from '../../explain/bvh-chain';
import type { ChainPreset } from '../../explain/chains';
import {
  ChainSpecError,
  formatChainSpec,
  MAX_BONES,
  parseChainSpec,
  type BoneSpec,
  type BoneJoint,
} from '../../explain/chain-spec';
import { bonesOfSkeleton, CUSTOM_CHAIN } from '../../explain/custom-chain';
import { el } from '../../ui/el';
import './chain-editor.css';
import { t } from '../../i18n';
import { jointName } from '../../explain/words';

export interface ChainEditorHooks {
  /** Open the chain with these bones (the link's form). */
  open(bones: string): void;
}

/** The control to focus once the page is rebuilt for the edited chain. */
let refocus: string | null = null;

const messageOf = (e: unknown): string => (e instanceof Error ? e.message : String(e));

function labelled<K extends 'input' | 'select'>(tag: K, label: string, key: string): HTMLElementTagNameMap[K] {
  const e = el(tag);
  e.setAttribute('aria-label', label);
  e.title = label;
  e.dataset.key = key;
  return e;
}

/** A menu of link words `values`, each shown by its label (the word itself when it has none). */
function select(
  label: string,
  key: string,
  values: readonly string[],
  value: string,
  labels: Readonly<Record<string, string>> = {},
): HTMLSelectElement {
  const s = labelled('select', label, key);
  for (const v of values) s.append(new Option(labels[v] ?? v, v, false, v === value));
  return s;
}

function numberInput(label: string, key: string, value: number | null, step: string): HTMLInputElement {
  const i = labelled('input', label, key);
  i.type = 'number';
  i.step = step;
  i.value = value === null ? '' : String(value);
  return i;
}

const lengthOf = (b: BoneSpec): number => (typeof b.bone === 'number' ? b.bone : Math.hypot(...b.bone));
const round = (x: number): number => Math.round(x * 1e4) / 1e4 + 0;

export class ChainEditor {
  readonly element: HTMLDetailsElement;
  private readonly error: HTMLElement;
  private readonly bones: BoneSpec[];
  private clip: BvhClip | null = null;

  /** `linkError`: why the link's own chain could not be read (shown until the next edit). */
  constructor(
    private readonly preset: ChainPreset,
    linkError: string | null,
    private readonly hooks: ChainEditorHooks,
  ) {
    this.bones = bonesOfSkeleton(preset.skeleton) ?? [];
    const root = (this.element = el('details', 'chain-editor bone-editor'));
    root.open = preset.id === CUSTOM_CHAIN || linkError !== null || refocus !== null;
    const w = t().playground.editors;
    root.append(el('summary', undefined, w.buildChain));
    this.error = el('p', 'chain-error');
    this.error.setAttribute('role', 'alert');
    root.append(this.error);
    this.showError(linkError ? w.linkChainUnread(linkError, preset.id) : '');
    const list = el('ol', 'bones');
    this.bones.forEach((b, i) => list.append(this.row(b, i)));
    const add = el('button', undefined, w.addBone);
    add.type = 'button';
    add.dataset.key = 'add';
    add.disabled = this.bones.length >= MAX_BONES || this.bones.length === 0;
    add.onclick = () => {
      const last = this.bones[this.bones.length - 1];
      const l = round(0.8 * lengthOf(last));
      this.edit('add', [...this.bones, { bone: l, joint: { type: 'hinge', axis: 'z', limitsDeg: null } }]);
    };
    const notes = el('p', 'chain-note', w.bonesNote(preset.bones ?? ''));
    if (preset.bones === undefined) notes.textContent = w.presetNote;
    if (this.bones.length === 0) notes.textContent = w.cannotEdit;
    root.append(list, add, notes, this.bvhPart());
    if (refocus) {
      const key = refocus;
      refocus = null;
      setTimeout(() => root.querySelector<HTMLElement>(`[data-key="${key}"]`)?.focus(), 0);
    }
  }

  private showError(message: string): void {
    this.error.textContent = message;
    this.error.hidden = message === '';
  }

  /** Checks the new bones the way a link is read, then opens them (or says what is wrong, and where). */
  private edit(key: string, bones: readonly BoneSpec[]): void {
    let text: string;
    try {
      text = formatChainSpec(bones);
      parseChainSpec(text);
    } catch (e) {
      this.showError(messageOf(e));
      return;
    }
    refocus = key;
    this.hooks.open(text);
  }

  private replace(i: number, key: string, b: BoneSpec): void {
    this.edit(
      key,
      this.bones.map((x, k) => (k === i ? b : x)),
    );
  }

  private row(b: BoneSpec, i: number): HTMLLIElement {
    const li = el('li', 'bone');
    const w = t().playground.editors;
    const n = i + 1;
    const N = String(n);
    const name = jointName(this.preset.skeleton.joints[i].name);
    li.append(el('span', 'bone-name', `${n}. ${name}`));
    const length = numberInput(w.boneLength(N), `b${i}-length`, round(lengthOf(b)), '0.05');
    length.min = '0.01';
    length.onchange = () => {
      const l = Number(length.value);
      const s = l / lengthOf(b);
      const bone = typeof b.bone === 'number' ? l : ([b.bone[0] * s, b.bone[1] * s, b.bone[2] * s] as const);
      if (!(l > 0)) return this.showError(w.lengthPositive(N, length.value));
      this.replace(i, length.dataset.key!, { ...b, bone });
    };
    const j = b.joint;
    const type = select(w.jointType(N), `b${i}-type`, ['hinge', 'ball', 'fixed'], j.type, w.jointTypes);
    type.onchange = () => {
      const lim = j.type === 'fixed' ? null : j.limitsDeg;
      const joint: BoneJoint =
        type.value === 'ball'
          ? { type: 'ball', order: 'ZXY', limitsDeg: lim }
          : type.value === 'fixed'
            ? { type: 'fixed' }
            : { type: 'hinge', axis: 'z', limitsDeg: lim };
      this.replace(i, type.dataset.key!, { ...b, joint });
    };
    li.append(length, type);
    if (j.type === 'hinge') {
      const vector = typeof j.axis !== 'string';
      const axis = select(w.hingeAxis(N), `b${i}-axis`, ['x', 'y', 'z', 'vector'], vector ? 'vector' : j.axis, {
        vector: w.axisVector,
      });
      const v = labelled('input', w.hingeVector(N), `b${i}-vector`);
      v.value = typeof j.axis === 'string' ? '' : j.axis.join('/');
      v.placeholder = 'x/y/z';
      v.size = 7;
      v.hidden = !vector;
      axis.onchange = () => {
        if (axis.value === 'vector') {
          v.hidden = false;
          v.focus();
          return;
        }
        this.replace(i, axis.dataset.key!, { ...b, joint: { ...j, axis: axis.value as 'x' | 'y' | 'z' } });
      };
      v.onchange = () => {
        try {
          const parsed = parseChainSpec(`1:hinge:${v.value}`)[0].joint;
          if (parsed.type === 'hinge') this.replace(i, v.dataset.key!, { ...b, joint: { ...j, axis: parsed.axis } });
        } catch (e) {
          this.showError(t().playground.links.bone(N, e instanceof ChainSpecError ? e.detail : messageOf(e)));
        }
      };
      li.append(axis, v);
    }
    if (j.type !== 'fixed') {
      const min = numberInput(w.lowerLimit(N), `b${i}-min`, j.limitsDeg?.[0] ?? null, '5');
      const max = numberInput(w.upperLimit(N), `b${i}-max`, j.limitsDeg?.[1] ?? null, '5');
      min.placeholder = w.minPlaceholder;
      max.placeholder = w.maxPlaceholder;
      const onLimit = (input: HTMLInputElement) => () => {
        if (min.value.trim() === '' && max.value.trim() === '')
          return this.replace(i, input.dataset.key!, { ...b, joint: { ...j, limitsDeg: null } });
        // One bound typed: the other defaults to its mirror, so a single field gives symmetric limits.
        const lo = min.value.trim() === '' ? -Number(max.value) : Number(min.value);
        const hi = max.value.trim() === '' ? -Number(min.value) : Number(max.value);
        this.replace(i, input.dataset.key!, { ...b, joint: { ...j, limitsDeg: [lo, hi] } });
      };
      min.onchange = onLimit(min);
      max.onchange = onLimit(max);
      li.append(min, max);
    }
    const remove = el('button', 'bone-remove', '×');
    remove.type = 'button';
    remove.dataset.key = i > 0 ? `b${i - 1}-remove` : 'add';
    remove.setAttribute('aria-label', w.removeBone(N));
    remove.title = w.removeBone(N);
    remove.disabled = this.bones.length <= 1;
    remove.onclick = () =>
      this.edit(
        remove.dataset.key!,
        this.bones.filter((_, k) => k !== i),
      );
    li.append(remove);
    return li;
  }

  /** A BVH file (picked or dropped) and the joint its chain ends at. */
  private bvhPart(): HTMLElement {
    const box = el('div', 'chain-bvh');
    const w = t().playground.editors;
    const file = labelled('input', w.bvhFile, 'bvh-file');
    file.type = 'file';
    file.accept = '.bvh';
    const end = labelled('select', w.bvhEnd, 'bvh-end');
    end.hidden = true;
    const use = el('button', undefined, w.useChain);
    use.type = 'button';
    use.hidden = true;
    const read = async (f: File) => {
      this.clip = null;
      end.hidden = use.hidden = true;
      if (f.size > MAX_BVH_BYTES) return this.showError(w.bvhTooBig(f.name, String(f.size), String(MAX_BVH_BYTES)));
      try {
        const clip = readBvh(await f.text());
        const ends = bvhChainEnds(clip);
        if (ends.length === 0) return this.showError(w.bvhNoBone(f.name));
        end.replaceChildren(...ends.map((e) => new Option(w.bvhEndOption(e.name, String(e.bones)), String(e.joint))));
        end.selectedIndex = ends.length - 1;
        this.clip = clip;
        end.hidden = use.hidden = false;
        this.showError('');
        end.focus();
      } catch (e) {
        this.showError(w.fileError(f.name, messageOf(e)));
      }
    };
    file.onchange = () => {
      const f = file.files?.[0];
      if (f) void read(f);
    };
    use.onclick = () => {
      if (!this.clip) return;
      try {
        this.edit('bvh-file', bvhChainBones(this.clip, Number(end.value)).bones);
      } catch (e) {
        this.showError(messageOf(e));
      }
    };
    this.element.addEventListener('dragover', (e) => e.preventDefault());
    this.element.addEventListener('drop', (e) => {
      const f = e.dataTransfer?.files[0];
      if (!f) return;
      e.preventDefault();
      void read(f);
    });
    box.append(el('span', undefined, w.fromBvh), file, end, use);
    return box;
  }
}

/** The link that opens `bones` keeping the solver and the target of `state`. */
export function customChainLink(bones: string, solver: string, target: readonly number[]): string {
  return `#/playground?chain=${CUSTOM_CHAIN}&bones=${bones}&solver=${solver}&target=${target.join(',')}`;
}
