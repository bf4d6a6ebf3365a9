/**
 * The joint tree: each joint with its channels, DOF count and current values
 * (rotations in degrees, positions in the file's units), and for the selected joint
 * its global orientation Q_i (quaternion and matrix) and position p_i. Clicking a
 * row selects the joint. Values are refreshed at most four times a second while
 * playing, and only in the rows on screen; a skeleton of thousands of joints shows its first 400 rows.
 */
import type { FkState } from '../../kinematics/fk';
import type { Skeleton } from '../../kinematics/skeleton';
import { t } from '../../i18n';

const MAX_ROWS = 400;
const DEG = 180 / Math.PI;

function fmt(v: number, digits = 3): string {
  const s = v.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
}

export class HierarchyPanel {
  readonly element = document.createElement('section');
  private readonly list = document.createElement('ol');
  private readonly detail = document.createElement('div');
  private readonly rows: HTMLLIElement[] = [];
  private readonly values: HTMLSpanElement[] = [];
  private selected = -1;
  private lastRefresh = -Infinity;
  /** Rows on screen: only these get new values while playing. */
  private readonly visible = new Set<number>();
  private readonly observer: IntersectionObserver;

  constructor(
    private readonly skeleton: Skeleton,
    private readonly onSelect: (joint: number) => void,
  ) {
    const w = t().motion.hierarchy;
    const el = this.element;
    el.className = 'motion-hierarchy';
    const h = document.createElement('h3');
    h.textContent = w.heading(String(skeleton.jointCount), String(skeleton.dofCount));
    this.list.className = 'joint-tree';
    this.detail.className = 'joint-detail';
    this.detail.setAttribute('aria-live', 'polite');
    const depth = new Int32Array(skeleton.jointCount);
    const shown = Math.min(MAX_ROWS, skeleton.jointCount);
    for (let i = 0; i < shown; i++) {
      const j = skeleton.joints[i];
      depth[i] = j.parent >= 0 ? depth[j.parent] + 1 : 0;
      const li = document.createElement('li');
      li.dataset.joint = String(i);
      li.style.paddingLeft = `${Math.min(depth[i], 24) * 0.7}rem`;
      li.tabIndex = 0;
      const name = document.createElement('span');
      name.className = 'joint-name';
      name.textContent = j.name;
      const ch = document.createElement('span');
      ch.className = 'joint-channels';
      ch.textContent = j.endSite
        ? 'End Site'
        : w.dofs(j.dofs.length, j.dofs.map((d) => d.name.slice(j.name.length + 1)).join(' '));
      const val = document.createElement('span');
      val.className = 'joint-values';
      li.append(name, ch, val);
      li.addEventListener('click', () => onSelect(i));
      li.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') onSelect(i);
      });
      this.rows.push(li);
      this.values.push(val);
      this.list.appendChild(li);
    }
    el.append(h, this.detail, this.list);
    this.observer = new IntersectionObserver((entries) => {
      for (const e of entries) {
        const i = Number((e.target as HTMLElement).dataset.joint);
        if (e.isIntersecting) this.visible.add(i);
        else this.visible.delete(i);
      }
    });
    for (const r of this.rows) this.observer.observe(r);
    if (skeleton.jointCount > shown) {
      const more = document.createElement('p');
      more.className = 'muted';
      more.textContent = w.more(String(skeleton.jointCount - shown));
      el.appendChild(more);
    }
  }

  select(j: number): void {
    if (this.selected >= 0) this.rows[this.selected]?.classList.remove('selected');
    this.selected = j;
    const row = this.rows[j];
    if (row) {
      row.classList.add('selected');
      row.scrollIntoView({ block: 'nearest' });
    }
    this.lastRefresh = -Infinity;
  }

  /** Updates the values shown; `force` ignores the refresh rate (when paused or scrubbing). */
  refresh(theta: ArrayLike<number>, fk: FkState, now: number, force: boolean): void {
    if (!force && now - this.lastRefresh < 250) return;
    this.lastRefresh = now;
    const s = this.skeleton;
    for (const i of this.visible) {
      const j = s.joints[i];
      if (j.dofs.length === 0) continue;
      let text = '';
      for (const d of j.dofs)
        text +=
          (text ? ' ' : '') + (d.kind === 'rotation' ? `${fmt(theta[d.index] * DEG, 1)}°` : fmt(theta[d.index], 3));
      if (this.values[i].textContent !== text) this.values[i].textContent = text;
    }
    const k = this.selected;
    if (k < 0 || k >= s.jointCount) {
      this.detail.textContent = t().motion.hierarchy.clickJoint;
      return;
    }
    const x = fk.Q[4 * k],
      y = fk.Q[4 * k + 1],
      z = fk.Q[4 * k + 2],
      w = fk.Q[4 * k + 3];
    // The rotation matrix of Q_i, row by row.
    const R = [
      [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ];
    const p = [fk.p[3 * k], fk.p[3 * k + 1], fk.p[3 * k + 2]];
    this.detail.innerHTML = '';
    const title = document.createElement('h4');
    title.textContent = s.joints[k].name;
    const table = document.createElement('table');
    table.className = 'numbers joint-frame';
    const row = (label: string, cells: string[]) => {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.textContent = label;
      tr.appendChild(th);
      for (const c of cells) {
        const td = document.createElement('td');
        td.textContent = c;
        tr.appendChild(td);
      }
      table.appendChild(tr);
    };
    const words = t().motion.hierarchy;
    row(
      words.quaternion,
      [x, y, z, w].map((v) => fmt(v, 4)),
    );
    R.forEach((r, i) =>
      row(
        i === 0 ? words.matrix : '',
        r.map((v) => fmt(v, 4)),
      ),
    );
    row(
      'pᵢ',
      p.map((v) => fmt(v, 4)),
    );
    this.detail.append(title, table);
  }

  dispose(): void {
    this.observer.disconnect();
    this.element.remove();
  }
}
