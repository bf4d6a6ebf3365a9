/**
 * The motion page's playback: a PlaybackCursor over the clip's frames
 * (`frameTimeline(frameCount)`, one stop per frame, `1 / frameTime` stops a second
 * at speed 1) driven by the shared playback bar, with loop and "follow root" beside it.
 *
 * The cursor holds whole frames; the clip plays in between. While it plays, the
 * frame position drawn is u = k + φ, where k is the cursor's frame and
 * φ = 1 − (t_due − t_now) / Δ ≥ 0 is how far playback has come towards the
 * next stop (Δ = 1 / (fps · speed) apart, t_due the time the cursor's timer is set
 * for). The sampler interpolates frames k and k + 1 at u (and, looping, the last
 * frame and the first). φ may pass 1 while the cursor's timer is late, so a busy
 * page draws the clock's time rather than lagging; without looping, u stops at the
 * last frame. Paused, u = k: the view rests on the whole frame that IK edits and
 * the scrubber shows.
 *
 * Keys (the bar's, when focus is not in a form field): space plays, ← → step one
 * frame (wrapping round when looping), Home / End jump; L toggles loop, and ← → on
 * the 3D view (keyboard.ts).
 */
import { frameTimeline, PlaybackCursor } from '../../trace/player';
import { PlaybackBar, type PlaybackModel } from '../../ui/playback-bar';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { DueClock } from './due-clock';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];

export interface PlaybackHost {
  /** The cursor moved, started or stopped: draw again. */
  changed(): void;
  setFollowRoot(on: boolean): void;
}

export class MotionPlayback {
  readonly bar: PlaybackBar;
  private readonly loopBox = el('input');
  private readonly followBox = el('input');
  private readonly clock = new DueClock();
  private cursor = new PlaybackCursor(frameTimeline(1));
  private frameTime = 1 / 30;
  private speed = 1;
  private looping = true;
  private follow = false;
  /** Whether the bar shows an older state than the cursor's (it is brought up to date once per drawn frame). */
  private stale = true;

  constructor(private readonly host: PlaybackHost) {
    const w = t().motion.playback;
    this.bar = new PlaybackBar(this.model(), document, {
      label: w.label,
      scrubLabel: w.scrub,
      speeds: SPEEDS,
      granularity: false,
    });
    this.bar.element.classList.add('motion-playbar');
    this.loopBox.type = 'checkbox';
    this.loopBox.addEventListener('change', () => this.setLoop(this.loopBox.checked));
    this.followBox.type = 'checkbox';
    this.followBox.addEventListener('change', () => this.setFollowRoot(this.followBox.checked));
    const loop = el('label');
    loop.append(this.loopBox, w.loop);
    const follow = el('label');
    follow.append(this.followBox, w.follow);
    // Loop before the speed and follow root last, where the motion page has always had them.
    this.bar.element.insertBefore(loop, this.bar.element.querySelector('label'));
    this.bar.element.append(follow);
    this.syncBoxes();
  }

  /** A new clip: a new cursor over its frames, playing from frame 0 when there is more than one. */
  setClip(frameCount: number, frameTime: number): void {
    this.cursor.dispose();
    this.frameTime = frameTime;
    this.cursor = new PlaybackCursor(frameTimeline(frameCount), {
      rate: 1 / frameTime,
      speed: this.speed,
      loop: this.looping,
      clock: this.clock,
    });
    const changed = () => {
      this.stale = true;
      this.host.changed();
    };
    this.cursor.on('change', changed);
    this.cursor.on('play', changed);
    this.cursor.on('pause', changed);
    if (frameCount > 1) this.cursor.play();
    changed();
  }

  get frameCount(): number {
    return this.cursor.length;
  }
  /** The whole frame the cursor is at. */
  get frame(): number {
    return this.cursor.index;
  }
  get playing(): boolean {
    return this.cursor.playing;
  }
  get followRoot(): boolean {
    return this.follow;
  }
  get loop(): boolean {
    return this.looping;
  }

  /** The frame position u = k + φ to draw (u = k when paused). */
  position(): number {
    const c = this.cursor;
    if (!c.playing) return c.index;
    const u = c.index + this.clock.phase((1000 * this.frameTime) / this.speed);
    return this.looping ? u : Math.min(u, c.length - 1);
  }

  /** The clip time of position(), in seconds. */
  time(): number {
    return this.position() * this.frameTime;
  }

  pause(): void {
    this.cursor.pause();
  }
  /** One frame on or back; past either end it wraps when looping, so a loop can be walked frame by frame. */
  step(d: number): void {
    const n = this.cursor.length;
    const k = this.cursor.index + d;
    this.cursor.seek(this.looping ? ((k % n) + n) % n : k);
  }
  seek(frame: number): void {
    this.cursor.seek(frame);
  }

  setLoop(on: boolean): void {
    this.looping = on;
    this.cursor.setLoop(on);
    this.stale = true;
    this.host.changed();
  }

  toggleLoop(): void {
    this.setLoop(!this.looping);
  }

  setFollowRoot(on: boolean): void {
    this.follow = on;
    this.stale = true;
    this.host.setFollowRoot(on);
  }

  /** Brings the bar in line with the cursor if it moved (cheap: call every drawn frame). */
  refresh(): void {
    if (!this.stale) return;
    this.stale = false;
    this.bar.refresh();
    this.syncBoxes();
  }

  dispose(): void {
    this.cursor.dispose();
    this.bar.dispose();
  }

  private syncBoxes(): void {
    this.loopBox.checked = this.looping;
    this.followBox.checked = this.follow;
  }

  /** What the bar reads and drives: always the current clip's cursor. */
  private model(): PlaybackModel {
    return {
      count: () => this.cursor.length,
      position: () => this.cursor.index,
      seek: (i) => this.cursor.seek(i),
      playing: () => this.cursor.playing,
      setPlaying: (on) => {
        if (on && this.cursor.length > 1) this.cursor.play();
        else this.cursor.pause();
      },
      speed: () => this.speed,
      setSpeed: (s) => {
        this.speed = s;
        this.cursor.setSpeed(s);
      },
      granularity: () => 'event',
      setGranularity: () => {},
      describe: () => {
        const k = this.cursor.index,
          n = this.cursor.length;
        return t().motion.playback.describe(String(k), String(n - 1), (k * this.frameTime).toFixed(3));
      },
      hasFinerEvents: () => false,
      eventName: () => t().motion.playback.frame,
      step: (d) => this.step(d),
    };
  }
}
