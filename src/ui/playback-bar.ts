/**
 * The playback bar over a recorded trace: start, step back, play/pause, step
 * forward, end, a scrubber, speed and granularity. It only moves a cursor; the
 * owner (the view) decides what a position means and what to draw there.
 *
 * Keys (when focus is not in a text field or the 3D view): ← → step, space plays,
 * Home / End jump.
 */
import type { Granularity } from '../trace/player';
import { t } from '../i18n';

export interface PlaybackModel {
  /** Number of cursor positions at the current granularity. */
  count(): number;
  position(): number;
  seek(index: number): void;
  playing(): boolean;
  setPlaying(on: boolean): void;
  speed(): number;
  setSpeed(s: number): void;
  granularity(): Granularity;
  setGranularity(g: Granularity): void;
  /** Where the cursor is: "iteration 3 · trial 2" (a lesson tells no outcome before the end). */
  describe(): string;
  /** Whether the method has events finer than iterations (CCD joints, LM trials, …). */
  hasFinerEvents(): boolean;
  /** What a finer event is called for this method: "joint", "trial", "evaluation", "phase". */
  eventName(): string;
  /** Moves `delta` stops itself (a looping clip wraps round); without it the bar seeks position + delta, clamped. */
  step?(delta: number): void;
}

export interface PlaybackBarOptions {
  /** The toolbar's accessible name (default: the recorded solve's playback). */
  readonly label?: string;
  /** The scrubber's accessible name (default 'Trace position'). */
  readonly scrubLabel?: string;
  /** The speeds offered (default 0.25× … 8×). */
  readonly speeds?: readonly number[];
  /** Whether the bar offers "step by" (default true; a clip has frames only). */
  readonly granularity?: boolean;
}

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];

/** Icons as inline SVG: the media-control characters are missing from many system fonts. */
const ICONS: Record<string, string> = {
  start: '<path d="M5 4h2.5v16H5zM20 4v16L8.5 12z"/>',
  back: '<path d="M18 4v16L6 12z"/>',
  play: '<path d="M7 4v16l13-8z"/>',
  pause: '<path d="M6 4h4.5v16H6zM13.5 4H18v16h-4.5z"/>',
  forward: '<path d="M6 4v16l12-8z"/>',
  end: '<path d="M4 4v16l11.5-8zM16.5 4H19v16h-2.5z"/>',
};
const icon = (name: string) =>
  `<svg viewBox="0 0 24 24" width="1.1em" height="1.1em" fill="currentColor" aria-hidden="true">${ICONS[name]}</svg>`;

function button(label: string, title: string, key: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.innerHTML = icon(label);
  b.title = title;
  b.setAttribute('aria-label', title);
  b.dataset.action = key;
  return b;
}

export class PlaybackBar {
  readonly element = document.createElement('div');
  private readonly scrub = document.createElement('input');
  private readonly pos = document.createElement('span');
  private readonly playBtn: HTMLButtonElement;
  private readonly speedSel = document.createElement('select');
  private readonly granSel = document.createElement('select');
  private readonly onKey: (e: KeyboardEvent) => void;

  constructor(
    private readonly model: PlaybackModel,
    private readonly keyTarget: HTMLElement | Document = document,
    options: PlaybackBarOptions = {},
  ) {
    const el = this.element;
    el.className = 'playbar';
    el.setAttribute('role', 'toolbar');
    const w = t().playback;
    el.setAttribute('aria-label', options.label ?? w.label);
    const start = button('start', w.start, 'start');
    const back = button('back', w.back, 'back');
    this.playBtn = button('play', w.play, 'play');
    const fwd = button('forward', w.forward, 'forward');
    const end = button('end', w.end, 'end');
    start.onclick = () => this.go(0);
    back.onclick = () => this.step(-1);
    fwd.onclick = () => this.step(1);
    end.onclick = () => this.go(this.model.count() - 1);
    this.playBtn.onclick = () => this.togglePlay();

    this.scrub.type = 'range';
    this.scrub.min = '0';
    this.scrub.step = '1';
    this.scrub.setAttribute('aria-label', options.scrubLabel ?? w.position);
    this.scrub.addEventListener('input', () => this.go(Number(this.scrub.value)));
    this.pos.className = 'pos';
    this.pos.setAttribute('aria-live', 'polite');

    const speedLabel = document.createElement('label');
    speedLabel.append(w.speed);
    for (const s of options.speeds ?? SPEEDS) this.speedSel.add(new Option(`${s}×`, String(s)));
    this.speedSel.value = String(model.speed());
    this.speedSel.addEventListener('change', () => model.setSpeed(Number(this.speedSel.value)));
    speedLabel.appendChild(this.speedSel);

    const granLabel = document.createElement('label');
    granLabel.append(w.stepBy);
    this.granSel.setAttribute('aria-label', w.stepByTitle);
    this.granSel.addEventListener('change', () => {
      model.setGranularity(this.granSel.value as Granularity);
      this.refresh();
    });
    granLabel.appendChild(this.granSel);
    el.append(start, back, this.playBtn, fwd, end, this.scrub, this.pos, speedLabel);
    if (options.granularity ?? true) el.append(granLabel);

    this.onKey = (e: KeyboardEvent) => {
      const t = e.target as HTMLElement | null;
      if (t && t.closest('input, select, textarea, [contenteditable="true"], .lil-gui')) return;
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      // In the 3D view the arrow keys move the target; Home, End and space still play.
      if (t?.tagName === 'CANVAS' && e.key.startsWith('Arrow')) return;
      let handled = true;
      if (e.key === 'ArrowRight') this.step(1);
      else if (e.key === 'ArrowLeft') this.step(-1);
      else if (e.key === ' ') this.togglePlay();
      else if (e.key === 'Home') this.go(0);
      else if (e.key === 'End') this.go(this.model.count() - 1);
      else handled = false;
      if (handled) e.preventDefault();
    };
    keyTarget.addEventListener('keydown', this.onKey as EventListener);
    this.refresh();
  }

  private go(i: number): void {
    this.model.setPlaying(false);
    this.model.seek(Math.max(0, Math.min(this.model.count() - 1, i)));
    this.refresh();
  }

  private step(d: number): void {
    const m = this.model;
    if (!m.step) {
      this.go(m.position() + d);
      return;
    }
    m.setPlaying(false);
    m.step(d);
    this.refresh();
  }

  private togglePlay(): void {
    const m = this.model;
    if (!m.playing() && m.position() >= m.count() - 1) m.seek(0);
    m.setPlaying(!m.playing());
    this.refresh();
  }

  /** Brings the controls in line with the model (call after the model changed). */
  refresh(): void {
    const m = this.model;
    const n = m.count();
    this.scrub.max = String(Math.max(0, n - 1));
    this.scrub.value = String(m.position());
    this.scrub.disabled = n <= 1;
    this.pos.textContent = m.describe();
    this.playBtn.innerHTML = icon(m.playing() ? 'pause' : 'play');
    this.playBtn.setAttribute('aria-pressed', String(m.playing()));
    const iteration = t().playback.iteration;
    const want = m.hasFinerEvents() ? [iteration, m.eventName()] : [iteration];
    if (
      this.granSel.options.length !== want.length ||
      this.granSel.options[want.length - 1].text !== want[want.length - 1]
    ) {
      this.granSel.textContent = '';
      this.granSel.add(new Option(iteration, 'iteration'));
      if (m.hasFinerEvents()) this.granSel.add(new Option(m.eventName(), 'event'));
    }
    this.granSel.value = m.granularity() === 'event' && m.hasFinerEvents() ? 'event' : 'iteration';
    this.granSel.disabled = !m.hasFinerEvents();
    this.speedSel.value = String(m.speed());
    this.element.setAttribute('aria-disabled', String(n <= 1));
  }

  dispose(): void {
    this.keyTarget.removeEventListener('keydown', this.onKey as EventListener);
    this.element.remove();
  }
}
