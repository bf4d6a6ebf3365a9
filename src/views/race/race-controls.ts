/**
 * The race view's control bar: layout and measure pickers, step and play buttons, the
 * shared scrubber and its position label. Built here, wired by race-view.ts.
 */
import { ALIGN_MEASURES } from '../../analysis/race';
import { raceMeasureNames } from '../../explain/race-measures';
import { el } from '../../ui/el';
import { t } from '../../i18n';

export interface RaceControls {
  readonly bar: HTMLDivElement;
  readonly layoutSel: HTMLSelectElement;
  readonly measureSel: HTMLSelectElement;
  readonly back: HTMLButtonElement;
  readonly play: HTMLButtonElement;
  readonly fwd: HTMLButtonElement;
  readonly scrub: HTMLInputElement;
  readonly posLabel: HTMLSpanElement;
}

/** A label with its text before the control it names. */
export function labelled(text: string, control: HTMLElement): HTMLLabelElement {
  const l = el('label', undefined, text);
  l.append(control);
  return l;
}

export function buildRaceControls(): RaceControls {
  const bar = el('div', 'race-bar');
  const w = t().race;
  const layoutSel = el('select');
  layoutSel.setAttribute('aria-label', w.layout);
  for (const v of ['overlay', 'split'] as const) {
    const o = el('option', undefined, w.layouts[v]);
    o.value = v;
    layoutSel.append(o);
  }
  const measureSel = el('select');
  measureSel.setAttribute('aria-label', w.alignBy);
  for (const m of ALIGN_MEASURES) {
    const o = el('option', undefined, raceMeasureNames[m]);
    o.value = m;
    measureSel.append(o);
  }
  const back = el('button', 'race-step', '◀');
  back.title = w.stepBack;
  const play = el('button', 'race-play', '▶');
  play.title = w.playPause;
  const fwd = el('button', 'race-step', '▶|');
  fwd.title = w.stepForward;
  const scrub = el('input', 'race-scrubber');
  scrub.type = 'range';
  scrub.min = '0';
  scrub.step = '1';
  scrub.setAttribute('aria-label', w.scrubber);
  const posLabel = el('span', 'race-pos');
  bar.append(labelled(w.showLabel, layoutSel), labelled(w.alignByLabel, measureSel), back, play, fwd, scrub, posLabel);
  return { bar, layoutSel, measureSel, back, play, fwd, scrub, posLabel };
}
