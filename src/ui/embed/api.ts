/**
 * Embed mode (`#/lesson/<id>/<step>?embed`, or `?embed=theta-space|plots` for another
 * figure): one figure with minimal chrome, for an iframe in slides, driven by
 * postMessage. Messages are plain objects with a `type`:
 *
 *   to the embed                              from the embed (to window.parent)
 *   { type: 'kinelab:goto', step, t? }        { type: 'kinelab:ready', ...state }
 *   { type: 'kinelab:play' }                  { type: 'kinelab:step', ...state }   on every step change
 *   { type: 'kinelab:pause' }                 { type: 'kinelab:state', ...state }  a reply, and on play/pause
 *   { type: 'kinelab:get' }                   { type: 'kinelab:error', message }   a request it cannot do
 *
 * `step` is the step's number from 1 or its id; state is
 * { lesson, step, id, title, count, t, events, playing }.
 *
 * The embed obeys and tells only the origin its link names with `parent=` (by default
 * its own; see origins.ts), so the page around it says who it is:
 *
 *   <iframe src="https://kinelab.example/#/lesson/ccd/2?embed&parent=https://slides.example.org">
 *   const KINELAB = 'https://kinelab.example';
 *   frame.contentWindow.postMessage({ type: 'kinelab:goto', step: 3 }, KINELAB);
 *   addEventListener('message', (e) => { if (e.origin === KINELAB && e.data.type === 'kinelab:step') … });
 */
import './embed.css';
import { parentQuery, readEmbedTrust, trustedOrigin, withParent, type EmbedTrust } from './origins';
import { t } from '../../i18n';

export interface EmbedState {
  readonly lesson: string;
  readonly step: number;
  readonly id: string | null;
  readonly title: string | null;
  readonly count: number;
  readonly t: number;
  readonly events: number;
  readonly playing: boolean;
}

export interface EmbedHost {
  state(): EmbedState;
  /** Returns an error message when the step does not exist. */
  go(step: string | number, t?: number): string | null;
  play(): void;
  pause(): void;
}

export type EmbedReport = 'ready' | 'step' | 'state';

/** Where a reply goes: the window that asked, at the origin it asked from. */
interface ReplyTo {
  readonly source: Window;
  readonly origin: string;
}

const REPORTS = new Set(['kinelab:ready', 'kinelab:step', 'kinelab:state', 'kinelab:error']);

export class EmbedApi {
  private readonly onMessage = (e: MessageEvent) => this.receive(e);
  /** The origin obeyed and told; null: none (the embed's own origin is opaque and no parent= was given). */
  private readonly origin: string | null;
  private readonly warned = new Set<string>();
  private noteEl: HTMLElement | null = null;

  constructor(
    private readonly host: EmbedHost,
    private readonly trust: EmbedTrust = readEmbedTrust(parentQuery(location.hash, location.search)),
  ) {
    this.origin = trustedOrigin(trust, location.origin);
    document.documentElement.classList.add('kl-embed');
    window.addEventListener('message', this.onMessage);
    if (trust.problem) this.note(t().embed.badLink(trust.problem));
  }

  /** The embed's hash with its parent= kept (the view rewrites its link on each step). */
  link(hash: string): string {
    return withParent(hash, this.trust);
  }

  /**
   * Tells the trusted page around the iframe, or `to`, the window that asked. Not framed,
   * the window tells itself ('/': its own origin). Where the browser names the framing
   * page's origin (location.ancestorOrigins) and it is not the trusted one, nothing is
   * posted: the browser would drop the message anyway, with a console error.
   */
  report(type: EmbedReport, to: ReplyTo | null = null): void {
    const message = { type: `kinelab:${type}`, ...this.host.state() };
    if (to) {
      to.source.postMessage(message, to.origin);
      return;
    }
    if (window.parent === window) {
      window.postMessage(message, '/');
      return;
    }
    if (!this.origin) return;
    const framer = location.ancestorOrigins?.[0];
    if (framer !== undefined && framer !== this.origin) {
      this.warn(framer, 'frames it');
      return;
    }
    window.parent.postMessage(message, this.origin);
  }

  private receive(e: MessageEvent): void {
    const d = e.data as { type?: unknown; step?: unknown; t?: unknown } | null;
    if (!d || typeof d !== 'object' || typeof d.type !== 'string' || !d.type.startsWith('kinelab:')) return;
    // Our own reports, echoed back when the embed is not framed: not requests.
    if (REPORTS.has(d.type)) return;
    const source = e.source as Window | null;
    if (!this.origin || e.origin !== this.origin || !source) {
      this.warn(e.origin, 'sent it a message');
      return;
    }
    const reply: ReplyTo = { source, origin: e.origin };
    const fail = (message: string) => source.postMessage({ type: 'kinelab:error', message }, e.origin);
    switch (d.type) {
      case 'kinelab:goto': {
        if (typeof d.step !== 'number' && typeof d.step !== 'string') {
          fail('goto needs step: a number from 1 or a step id');
          return;
        }
        if (d.t !== undefined && !(typeof d.t === 'number' && Number.isInteger(d.t) && d.t >= 0)) {
          fail('goto: t must be an event index ≥ 0');
          return;
        }
        const err = this.host.go(d.step, d.t as number | undefined);
        if (err) fail(err);
        return;
      }
      case 'kinelab:play':
        this.host.play();
        return;
      case 'kinelab:pause':
        this.host.pause();
        return;
      case 'kinelab:get':
        this.report('state', reply);
        return;
      default:
        fail(`unknown request ${d.type} (expected kinelab:goto, kinelab:play, kinelab:pause or kinelab:get)`);
    }
  }

  /** Says once per origin, in the console and on the figure, that a page it does not trust was ignored. */
  private warn(origin: string, did: string): void {
    if (this.warned.has(`${did} ${origin}`)) return;
    this.warned.add(`${did} ${origin}`);
    const fix =
      origin === 'null'
        ? 'a page with an opaque origin (file:, a sandboxed frame) cannot be trusted.'
        : `add &parent=${origin} to the embed's link to let that page drive it.`;
    const text = `A page at ${origin} ${did}, but this embed obeys and tells only ${this.origin ?? 'no page'}: ${fix}`;
    console.warn(`Kinelab embed: ${text}`);
    const w = t().embed;
    const shownFix = origin === 'null' ? w.opaque : w.addParent(origin);
    if (did !== 'frames it') this.note(w.ignored(origin, did, this.origin ?? w.noPage, shownFix));
  }

  /** A one-line note over the figure: the embed has no toast (embed.css hides it). */
  private note(text: string): void {
    this.noteEl ??= document.body.appendChild(document.createElement('p'));
    this.noteEl.className = 'kl-embed-note';
    this.noteEl.setAttribute('role', 'status');
    this.noteEl.textContent = text;
  }

  dispose(): void {
    this.noteEl?.remove();
    window.removeEventListener('message', this.onMessage);
    document.documentElement.classList.remove('kl-embed');
  }
}
