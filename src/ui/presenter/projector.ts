/**
 * Presenter mode on the projector's side: large type and high contrast (the
 * `kl-present` class, presenter.css), F for fullscreen, P opens the presenter's window
 * (notes, next step, timer), B blanks the screen, M shows a formula folded to make the
 * step fit the screen (fit.ts); the step is kept in sync with the
 * presenter's window over the channel (channel.ts). The lesson view owns step
 * navigation (→ ← space PageDown PageUp) and calls `stepChanged` after each move.
 */
import { openChannel, talkStart, type PresenterChannel, type PresenterMessage } from './channel';
import { PresentFit, type FitParts } from './fit';
import './presenter.css';
import { t } from '../../i18n';

export interface ProjectorHost {
  /** The lesson id and the step shown, from 1. */
  where(): { lesson: string; step: number; count: number };
  /** Go to a step of the current lesson (from 1). */
  go(step: number): void;
  /** The presenter window's link for the current step. */
  notesHref(): string;
}

export class Projector {
  private readonly channel: PresenterChannel;
  private readonly blankEl = document.createElement('div');
  private blanked = false;
  private startedAt = talkStart();
  private notesWindow: Window | null = null;
  /** In presenter mode, what fits the text column to the screen. */
  readonly fit: PresentFit | null;

  constructor(
    private readonly host: ProjectorHost,
    present: boolean,
    fitParts?: FitParts,
  ) {
    this.setPresent(present);
    this.fit = present && fitParts ? new PresentFit(fitParts) : null;
    this.blankEl.className = 'kl-blank';
    this.blankEl.hidden = true;
    this.blankEl.setAttribute('aria-label', t().presenter.screenBlanked);
    this.blankEl.tabIndex = -1;
    this.blankEl.addEventListener('click', () => this.setBlank(false));
    document.body.appendChild(this.blankEl);
    this.channel = openChannel((m) => this.onMessage(m));
  }

  setPresent(on: boolean): void {
    document.documentElement.classList.toggle('kl-present', on);
  }

  get isBlank(): boolean {
    return this.blanked;
  }

  setBlank(on: boolean): void {
    this.blanked = on;
    this.blankEl.hidden = !on;
    this.broadcast();
  }

  toggleFullscreen(): void {
    const d = document;
    const done = () => undefined;
    if (d.fullscreenElement) void d.exitFullscreen?.().catch(done);
    else void d.documentElement.requestFullscreen?.().catch(done);
  }

  /** Opens (or focuses) the presenter's window. */
  openNotes(): Window | null {
    if (this.notesWindow && !this.notesWindow.closed) {
      this.notesWindow.focus();
      return this.notesWindow;
    }
    this.notesWindow = window.open(this.host.notesHref(), 'kinelab-presenter', 'width=900,height=700');
    return this.notesWindow;
  }

  /** F, P and B; returns whether the key was one of them. */
  handleKey(e: KeyboardEvent): boolean {
    const k = e.key.toLowerCase();
    if (this.blanked && (k === 'escape' || k === 'b')) {
      this.setBlank(false);
      return true;
    }
    if (k === 'f') this.toggleFullscreen();
    else if (k === 'p') this.openNotes();
    else if (k === 'b') this.setBlank(!this.blanked);
    else if (k === 'm' && this.fit) return this.fit.toggleFormula();
    else return false;
    return true;
  }

  stepChanged(): void {
    this.fit?.refit();
    this.broadcast();
  }

  private broadcast(): void {
    const w = this.host.where();
    this.channel.post({
      kind: 'state',
      lesson: w.lesson,
      step: w.step,
      count: w.count,
      blanked: this.blanked,
      startedAt: this.startedAt,
    });
  }

  private onMessage(m: PresenterMessage): void {
    const w = this.host.where();
    if (m.kind === 'hello') this.broadcast();
    else if (m.kind === 'go' && m.lesson === w.lesson && m.step !== w.step) this.host.go(m.step);
    else if (m.kind === 'blank') this.setBlank(m.on);
    else if (m.kind === 'timer') {
      this.startedAt = m.startedAt;
      this.broadcast();
    }
  }

  dispose(): void {
    this.fit?.dispose();
    this.channel.close();
    this.blankEl.remove();
    document.documentElement.classList.remove('kl-present');
  }
}
