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
 *   const frame = document.querySelector('iframe');
 *   frame.contentWindow.postMessage({ type: 'kinelab:goto', step: 3 }, '*');
 *   addEventListener('message', (e) => { if (e.data.type === 'kinelab:step') … });
 */
import './embed.css';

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

export class EmbedApi {
  private readonly onMessage = (e: MessageEvent) => this.receive(e);

  constructor(private readonly host: EmbedHost) {
    document.documentElement.classList.add('kl-embed');
    window.addEventListener('message', this.onMessage);
  }

  /** Tells the page around the iframe (window.parent; the window itself when not framed). */
  report(type: EmbedReport, to: MessageEventSource | null = null): void {
    const target = (to as Window | null) ?? window.parent;
    target.postMessage({ type: `kinelab:${type}`, ...this.host.state() }, '*');
  }

  private receive(e: MessageEvent): void {
    const d = e.data as { type?: unknown; step?: unknown; t?: unknown } | null;
    if (!d || typeof d !== 'object' || typeof d.type !== 'string' || !d.type.startsWith('kinelab:')) return;
    const reply = (e.source as Window | null) ?? window.parent;
    const fail = (message: string) => reply.postMessage({ type: 'kinelab:error', message }, '*');
    switch (d.type) {
      case 'kinelab:goto': {
        if (typeof d.step !== 'number' && typeof d.step !== 'string') { fail('goto needs step: a number from 1 or a step id'); return; }
        if (d.t !== undefined && !(typeof d.t === 'number' && Number.isInteger(d.t) && d.t >= 0)) { fail('goto: t must be an event index ≥ 0'); return; }
        const err = this.host.go(d.step, d.t as number | undefined);
        if (err) fail(err);
        return;
      }
      case 'kinelab:play': this.host.play(); return;
      case 'kinelab:pause': this.host.pause(); return;
      case 'kinelab:get': this.report('state', reply); return;
      // Our own reports, echoed back when the embed is not framed: not requests.
      case 'kinelab:ready': case 'kinelab:step': case 'kinelab:state': case 'kinelab:error': return;
      default: fail(`unknown request ${d.type} (expected kinelab:goto, kinelab:play, kinelab:pause or kinelab:get)`);
    }
  }

  dispose(): void {
    window.removeEventListener('message', this.onMessage);
    document.documentElement.classList.remove('kl-embed');
  }
}
