/**
 * The playground's page: the 3D view with its mode buttons, status line, legend and
 * key hint; the θ-space panel beside it; the playback bar and plots below; the
 * sidebar with the parameter panel, the FK sliders, the explanation and the formulas.
 * The parts other modules draw into are handed back by name.
 */
import { el } from '../../ui/el';
import type { Mode } from './url-state';
import { t } from '../../i18n';

export interface PlaygroundLayout {
  readonly root: HTMLDivElement;
  /** The 3D view's section: the canvas goes first, the joint names over it. */
  readonly stage: HTMLElement;
  /** The mode buttons and status line over the canvas (the canvas goes before it). */
  readonly hud: HTMLElement;
  readonly status: HTMLElement;
  readonly legend: HTMLElement;
  readonly plots: HTMLElement;
  /** Where the parameter panel (lil-gui) goes. */
  readonly gui: HTMLElement;
  /** Where the FK sliders go (shown in FK mode only). */
  readonly fk: HTMLElement;
  readonly explain: HTMLElement;
  readonly explainTitle: HTMLElement;
  readonly keyhint: HTMLElement;
  readonly modeButtons: Readonly<Record<Mode, HTMLButtonElement>>;
}

export interface LayoutParts {
  readonly theta: HTMLElement;
  readonly playbar: HTMLElement;
  readonly formula: HTMLElement;
  onMode(m: Mode): void;
}

export function buildLayout(parts: LayoutParts): PlaygroundLayout {
  const root = el('div', 'playground');
  const stage = el('section', 'stage');
  const w = t().playground;
  stage.setAttribute('aria-label', w.stage);
  const hud = el('div', 'hud');
  const modebar = el('div', 'modebar');
  modebar.setAttribute('role', 'group');
  modebar.setAttribute('aria-label', w.mode);
  const modeButton = (m: Mode, label: string, title: string) => {
    const b = el('button', undefined, label);
    b.type = 'button';
    b.title = title;
    b.dataset.mode = m;
    b.onclick = () => parts.onMode(m);
    modebar.appendChild(b);
    return b;
  };
  const modeButtons = {
    ik: modeButton('ik', w.modeIk, w.modeIkTitle),
    fk: modeButton('fk', w.modeFk, w.modeFkTitle),
  };
  const status = el('div', 'status');
  status.setAttribute('aria-live', 'polite');
  const legend = el('div', 'legend');
  hud.append(modebar, status);
  const keyhint = el('div', 'keyhint');
  const foot = el('div', 'foot');
  foot.append(legend, keyhint);
  stage.append(hud, foot);

  const plots = el('section', 'plots');
  plots.setAttribute('aria-label', w.plots);
  const side = el('aside', 'sidebar');
  const gui = el('div', 'gui-host');
  const fk = el('div');
  fk.append(el('h2', undefined, w.joints));
  const explainTitle = el('h2');
  const explain = el('p', 'explain');
  // The sliders (FK mode only) come first: they are what FK mode is for.
  side.append(gui, fk, explainTitle, explain, parts.formula);
  root.append(stage, parts.theta, parts.playbar, plots, side);
  return { root, stage, hud, status, legend, plots, gui, fk, explain, explainTitle, keyhint, modeButtons };
}

/** What changes with the mode: which button is pressed, which parts show, the hints. */
export function showMode(layout: PlaygroundLayout, mode: Mode, planar: boolean): void {
  for (const k of ['ik', 'fk'] as const) layout.modeButtons[k].setAttribute('aria-pressed', String(k === mode));
  layout.fk.hidden = mode !== 'fk';
  layout.plots.hidden = mode === 'fk';
  const w = t().playground;
  layout.explainTitle.textContent = mode === 'fk' ? w.explainFk : w.explainIk;
  layout.keyhint.textContent = mode === 'fk' ? w.keyhintFk : planar ? w.keyhintPlanar : w.keyhintSpatial;
}
