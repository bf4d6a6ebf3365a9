/**
 * The presenter's window (`#/lesson/<id>/<step>?notes`, opened with P): the current
 * step's title and notes in large type, the next step, a timer for the talk and the
 * step count, kept in sync with the projector's window over the channel. Its keys
 * (→ ← space PageDown PageUp, B) drive the projector; it needs no 3D view, so it
 * opens instantly on a second screen.
 */
import type { Lesson } from '../../lessons';
import { renderNarration, type LiveValues } from '../lesson/narration';
import { formatElapsed, openChannel, talkStart, type PresenterChannel } from './channel';
import './presenter.css';
import { t } from '../../i18n';

export interface NotesHost {
  /** Changes this window's own link to another step (from 1), without telling the projector. */
  show(step: number): void;
  /** The live values at a step's own cursor (from 1), so the next step's preview shows its numbers. */
  valuesAt?(step: number): LiveValues | undefined;
}

export class NotesView {
  private readonly el = document.createElement('div');
  private readonly channel: PresenterChannel;
  private readonly timerEl = document.createElement('span');
  private readonly linkEl = document.createElement('span');
  private readonly body = document.createElement('div');
  private readonly interval: number;
  private startedAt = talkStart();
  private blanked = false;
  private connected = false;
  private readonly onKey = (e: KeyboardEvent) => this.key(e);

  constructor(
    root: HTMLElement,
    private lesson: Lesson,
    private step: number,
    private readonly host: NotesHost,
  ) {
    document.documentElement.classList.add('kl-notes');
    this.el.className = 'notes-view';
    const bar = document.createElement('div');
    bar.className = 'notes-bar';
    this.timerEl.className = 'notes-timer';
    this.timerEl.setAttribute('role', 'timer');
    const w = t().presenter;
    this.timerEl.setAttribute('aria-label', w.timer);
    const reset = document.createElement('button');
    reset.type = 'button';
    reset.textContent = w.restartTimer;
    reset.onclick = () => {
      this.startedAt = talkStart(true);
      this.channel.post({ kind: 'timer', startedAt: this.startedAt });
      this.tick();
    };
    const prev = document.createElement('button');
    prev.type = 'button';
    prev.textContent = w.previous;
    prev.onclick = () => this.go(this.step - 1);
    const next = document.createElement('button');
    next.type = 'button';
    next.textContent = w.next;
    next.onclick = () => this.go(this.step + 1);
    const blank = document.createElement('button');
    blank.type = 'button';
    blank.textContent = w.blank;
    blank.onclick = () => this.channel.post({ kind: 'blank', on: !this.blanked });
    this.linkEl.className = 'notes-link';
    bar.append(this.timerEl, prev, next, blank, reset, this.linkEl);
    this.body.className = 'notes-body';
    this.el.append(bar, this.body);
    root.appendChild(this.el);
    this.channel = openChannel((m) => {
      if (m.kind === 'state') {
        this.connected = true;
        this.blanked = m.blanked;
        this.startedAt = m.startedAt;
        if (m.lesson === this.lesson.meta.id && m.step !== this.step) {
          this.step = m.step;
          this.host.show(m.step);
        }
        this.render();
      }
    });
    this.channel.post({ kind: 'hello' });
    document.addEventListener('keydown', this.onKey);
    this.interval = window.setInterval(() => this.tick(), 1000);
    this.render();
  }

  /** The link changed (this window's own navigation): show that step. */
  setStep(lesson: Lesson, step: number): void {
    this.lesson = lesson;
    this.step = step;
    this.render();
  }

  private go(step: number): void {
    const n = this.lesson.steps.length;
    const s = Math.max(1, Math.min(n, step));
    if (s === this.step) return;
    this.step = s;
    this.channel.post({ kind: 'go', lesson: this.lesson.meta.id, step: s });
    this.host.show(s);
    this.render();
  }

  private key(e: KeyboardEvent): void {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const k = e.key;
    if (k === 'ArrowRight' || k === 'PageDown' || k === ' ') this.go(this.step + 1);
    else if (k === 'ArrowLeft' || k === 'PageUp') this.go(this.step - 1);
    else if (k.toLowerCase() === 'b') this.channel.post({ kind: 'blank', on: !this.blanked });
    else return;
    e.preventDefault();
  }

  private tick(): void {
    this.timerEl.textContent = formatElapsed(Date.now() - this.startedAt);
  }

  private render(): void {
    const { lesson, step } = this;
    const steps = lesson.steps;
    const cur = steps[step - 1];
    const next = steps[step];
    this.tick();
    const w = t().presenter;
    this.linkEl.textContent = `${this.connected ? w.following : w.notFound}${this.blanked ? w.blanked : ''}`;
    this.linkEl.classList.toggle('warn', !this.connected || this.blanked);
    this.body.textContent = '';
    const head = document.createElement('div');
    head.className = 'notes-now';
    const count = document.createElement('div');
    count.className = 'notes-count';
    count.textContent = w.count(lesson.meta.title, String(step), String(steps.length));
    const h = document.createElement('h1');
    h.textContent = cur?.title ?? w.stepFallback(String(step));
    const notes = document.createElement('div');
    notes.className = 'notes-text';
    notes.dataset.notes = '';
    if (cur?.own.notes) notes.innerHTML = renderNarration(cur.own.notes);
    else notes.textContent = w.noNotes;
    head.append(count, h, notes);
    const after = document.createElement('div');
    after.className = 'notes-next';
    const nh = document.createElement('h2');
    nh.textContent = next ? w.nextStep(next.title ?? w.nextFallback(String(step + 1))) : w.lastStep;
    after.appendChild(nh);
    if (next) {
      const preview = document.createElement('div');
      preview.className = 'notes-preview';
      // The first paragraph of the next step's narration: enough to lead into it.
      const first = next.narration.text.split(/\n\s*\n/)[0] ?? '';
      preview.innerHTML = renderNarration(first, this.host.valuesAt?.(step + 1));
      after.appendChild(preview);
    }
    this.body.append(head, after);
  }

  dispose(): void {
    clearInterval(this.interval);
    document.removeEventListener('keydown', this.onKey);
    this.channel.close();
    this.el.remove();
    document.documentElement.classList.remove('kl-notes');
  }
}
