/**
 * The motion playback bar: play/pause, step one frame back and forward, loop, speed,
 * a frame scrubber with the frame number and time, and "follow root". It only drives
 * a Transport; the view decides what a time means.
 *
 * Keys (when focus is not in a form field): space plays, ← → step one frame,
 * Home / End jump, L toggles loop.
 */
export interface Transport {
  frameCount(): number;
  /** The frame shown (rounded frame position). */
  frame(): number;
  frameTime(): number;
  seekFrame(k: number): void;
  playing(): boolean;
  setPlaying(on: boolean): void;
  speed(): number;
  setSpeed(s: number): void;
  loop(): boolean;
  setLoop(on: boolean): void;
  followRoot(): boolean;
  setFollowRoot(on: boolean): void;
}

const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];
const ICONS: Record<string, string> = {
  back: '<path d="M6 4h2.5v16H6zM19 4v16L9.5 12z"/>',
  play: '<path d="M7 4v16l13-8z"/>',
  pause: '<path d="M6 4h4.5v16H6zM13.5 4H18v16h-4.5z"/>',
  forward: '<path d="M15.5 4H18v16h-2.5zM5 4v16l9.5-8z"/>',
};
const icon = (name: string) => `<svg viewBox="0 0 24 24" width="1.1em" height="1.1em" fill="currentColor" aria-hidden="true">${ICONS[name]}</svg>`;

function button(name: string, title: string, action: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.innerHTML = icon(name);
  b.title = title;
  b.setAttribute('aria-label', title);
  b.dataset.action = action;
  return b;
}

export class TransportBar {
  readonly element = document.createElement('div');
  private readonly scrub = document.createElement('input');
  private readonly pos = document.createElement('span');
  private readonly playBtn: HTMLButtonElement;
  private readonly loopBox = document.createElement('input');
  private readonly followBox = document.createElement('input');
  private readonly speedSel = document.createElement('select');
  private readonly onKey: (e: KeyboardEvent) => void;

  constructor(private readonly t: Transport) {
    const el = this.element;
    el.className = 'playbar motion-playbar';
    el.setAttribute('role', 'toolbar');
    el.setAttribute('aria-label', 'Motion playback');
    const back = button('back', 'Step one frame back (←)', 'back');
    this.playBtn = button('play', 'Play / pause (space)', 'play');
    const fwd = button('forward', 'Step one frame forward (→)', 'forward');
    back.onclick = () => this.step(-1);
    fwd.onclick = () => this.step(1);
    this.playBtn.onclick = () => this.togglePlay();
    this.scrub.type = 'range';
    this.scrub.min = '0';
    this.scrub.step = '1';
    this.scrub.className = 'motion-scrub';
    this.scrub.setAttribute('aria-label', 'Frame');
    this.scrub.addEventListener('input', () => { t.setPlaying(false); t.seekFrame(Number(this.scrub.value)); this.refresh(); });
    this.pos.className = 'pos motion-pos';
    const loop = document.createElement('label');
    this.loopBox.type = 'checkbox';
    this.loopBox.addEventListener('change', () => t.setLoop(this.loopBox.checked));
    loop.append(this.loopBox, ' loop');
    const speed = document.createElement('label');
    speed.append('speed ');
    for (const s of SPEEDS) this.speedSel.add(new Option(`${s}×`, String(s)));
    this.speedSel.addEventListener('change', () => t.setSpeed(Number(this.speedSel.value)));
    speed.appendChild(this.speedSel);
    const follow = document.createElement('label');
    this.followBox.type = 'checkbox';
    this.followBox.addEventListener('change', () => t.setFollowRoot(this.followBox.checked));
    follow.append(this.followBox, ' follow root');
    el.append(back, this.playBtn, fwd, this.scrub, this.pos, loop, speed, follow);

    this.onKey = (e: KeyboardEvent) => {
      const target = e.target as HTMLElement | null;
      if (target?.closest('input, select, textarea, [contenteditable="true"]')) return;
      if (e.altKey || e.ctrlKey || e.metaKey) return;
      let handled = true;
      if (e.key === ' ') this.togglePlay();
      else if (e.key === 'ArrowRight') this.step(1);
      else if (e.key === 'ArrowLeft') this.step(-1);
      else if (e.key === 'Home') { t.setPlaying(false); t.seekFrame(0); }
      else if (e.key === 'End') { t.setPlaying(false); t.seekFrame(t.frameCount() - 1); }
      else if (e.key === 'l' || e.key === 'L') t.setLoop(!t.loop());
      else handled = false;
      if (handled) { e.preventDefault(); this.refresh(); }
    };
    document.addEventListener('keydown', this.onKey);
    this.refresh();
  }

  private step(d: number): void {
    const t = this.t;
    t.setPlaying(false);
    const n = t.frameCount();
    // Stepping past either end wraps when looping, so a loop can be walked through frame by frame.
    let k = t.frame() + d;
    if (t.loop()) k = ((k % n) + n) % n;
    t.seekFrame(Math.max(0, Math.min(n - 1, k)));
    this.refresh();
  }

  private togglePlay(): void {
    const t = this.t;
    if (!t.playing() && !t.loop() && t.frame() >= t.frameCount() - 1) t.seekFrame(0);
    t.setPlaying(!t.playing());
    this.refresh();
  }

  /** Brings the controls in line with the transport (cheap: call every frame). */
  refresh(): void {
    const t = this.t;
    const n = t.frameCount(), k = t.frame();
    const max = String(Math.max(0, n - 1));
    if (this.scrub.max !== max) this.scrub.max = max;
    if (this.scrub.value !== String(k)) this.scrub.value = String(k);
    this.scrub.disabled = n <= 1;
    const text = `frame ${k} / ${n - 1} · ${(k * t.frameTime()).toFixed(3)} s`;
    if (this.pos.textContent !== text) this.pos.textContent = text;
    const playing = t.playing();
    if (this.playBtn.getAttribute('aria-pressed') !== String(playing)) {
      this.playBtn.innerHTML = icon(playing ? 'pause' : 'play');
      this.playBtn.setAttribute('aria-pressed', String(playing));
    }
    this.loopBox.checked = t.loop();
    this.followBox.checked = t.followRoot();
    this.speedSel.value = String(t.speed());
  }

  dispose(): void {
    document.removeEventListener('keydown', this.onKey);
    this.element.remove();
  }
}
