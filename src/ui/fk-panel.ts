/**
 * FK mode: a slider per DOF (degrees for a rotation, metres for a translation) and a
 * table of every joint's global orientation Q_i and position p_i, which update as a
 * slider moves. The joint whose slider was touched last is the "active" one: its row
 * is highlighted and the formula panel shows its Q_i = Q_parent R_i and p_i.
 */
import type { FkState } from '../kinematics/fk';
import type { Skeleton } from '../kinematics/skeleton';
import { quatToAxisAngle } from '../kinematics/quat';
import { textNumber } from '../explain/tex';
import { t } from '../i18n';
import { jointName } from '../explain/words';

export interface FkPanelEvents {
  /** A slider or number field changed DOF k to `value` (degrees or metres). */
  onChange(k: number, value: number): void;
  /** The user focused joint i's control (without changing it). */
  onActivate(joint: number): void;
}

const _axis = new Float64Array(3);

export class FkPanel {
  readonly element = document.createElement('div');
  private readonly sliders: HTMLInputElement[] = [];
  private readonly numbers: HTMLInputElement[] = [];
  private readonly rows: HTMLTableRowElement[] = [];
  private readonly cells: { p: HTMLTableCellElement; q: HTMLTableCellElement }[] = [];

  constructor(
    private readonly skeleton: Skeleton,
    events: FkPanelEvents,
  ) {
    const sliders = document.createElement('div');
    sliders.className = 'fk-sliders';
    for (const d of skeleton.dofs) {
      const rot = d.kind === 'rotation';
      const id = `fk-dof-${d.index}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = `θ${sub(d.index + 1)} ${d.name}`;
      label.title = rot ? t().scene.degrees(d.name) : t().scene.metres(d.name);
      const range = document.createElement('input');
      range.type = 'range';
      range.id = id;
      const lo = Number.isFinite(d.min) ? (rot ? (d.min * 180) / Math.PI : d.min) : rot ? -180 : -1;
      const hi = Number.isFinite(d.max) ? (rot ? (d.max * 180) / Math.PI : d.max) : rot ? 180 : 1;
      range.min = String(lo);
      range.max = String(hi);
      range.step = rot ? '0.5' : '0.01';
      range.dataset.dof = String(d.index);
      const num = document.createElement('input');
      num.type = 'number';
      num.min = range.min;
      num.max = range.max;
      num.step = rot ? '1' : '0.01';
      num.setAttribute('aria-label', t().scene.value(d.name));
      const fire = (v: number) => {
        if (!Number.isFinite(v)) return;
        events.onChange(d.index, Math.max(lo, Math.min(hi, v)));
      };
      range.addEventListener('input', () => fire(Number(range.value)));
      num.addEventListener('change', () => fire(Number(num.value)));
      range.addEventListener('focus', () => events.onActivate(d.joint));
      num.addEventListener('focus', () => events.onActivate(d.joint));
      sliders.append(label, range, num);
      this.sliders.push(range);
      this.numbers.push(num);
    }

    const table = document.createElement('table');
    table.className = 'numbers';
    const w = t().scene;
    const head = table.createTHead().insertRow();
    for (const text of [w.jointColumn, w.positionColumn, w.orientationColumn])
      head.appendChild(document.createElement('th')).textContent = text;
    const body = document.createElement('tbody');
    for (const j of skeleton.joints) {
      const tr = document.createElement('tr');
      const name = document.createElement('td');
      name.textContent = `${j.index} ${jointName(j.name)}`;
      const p = document.createElement('td');
      const q = document.createElement('td');
      tr.append(name, p, q);
      tr.addEventListener('click', () => events.onActivate(j.index));
      body.appendChild(tr);
      this.rows.push(tr);
      this.cells.push({ p, q });
    }
    table.appendChild(body);
    const h = document.createElement('h2');
    h.textContent = w.globalFrames;
    this.element.append(sliders, h, table);
  }

  /** Slider positions from θ₀ (degrees / metres, one per DOF). */
  setValues(values: readonly number[]): void {
    values.forEach((v, k) => {
      if (document.activeElement !== this.sliders[k]) this.sliders[k].value = String(v);
      if (document.activeElement !== this.numbers[k]) this.numbers[k].value = String(Math.round(v * 100) / 100);
    });
  }

  /** The table from the FK state: p_i and Q_i as an axis and an angle. */
  setFk(fk: FkState, active: number): void {
    for (let i = 0; i < this.skeleton.jointCount; i++) {
      const c = this.cells[i];
      c.p.textContent = `${textNumber(fk.p[3 * i], 3)}, ${textNumber(fk.p[3 * i + 1], 3)}, ${textNumber(fk.p[3 * i + 2], 3)}`;
      const angle = quatToAxisAngle(_axis, fk.Q.subarray(4 * i, 4 * i + 4));
      c.q.textContent =
        angle < 1e-9
          ? 'identity'
          : `(${textNumber(_axis[0], 2)}, ${textNumber(_axis[1], 2)}, ${textNumber(_axis[2], 2)}), ${textNumber((angle * 180) / Math.PI, 3)}°`;
      this.rows[i].classList.toggle('active', i === active);
    }
  }

  set disabled(v: boolean) {
    for (const s of this.sliders) s.disabled = v;
    for (const n of this.numbers) n.disabled = v;
  }
}

const SUB = '₀₁₂₃₄₅₆₇₈₉';
export function sub(n: number): string {
  return String(n).replace(/\d/g, (d) => SUB[Number(d)]);
}
