/**
 * The presenter's window and the projector's window talk over a BroadcastChannel
 * (same origin, no server): the projector says where it is, the presenter's window
 * asks it to move. Every message carries the sender's id, so a window ignores its own.
 *
 *   projector → { kind: 'state', lesson, step, count, blanked, startedAt }
 *   presenter → { kind: 'hello' }              (asks for the state)
 *   presenter → { kind: 'go', lesson, step }   (step from 1)
 *   presenter → { kind: 'blank', on }
 *   presenter → { kind: 'timer', startedAt }   (restart the talk's timer)
 */
export const CHANNEL_NAME = 'kinelab-presenter';

export type PresenterMessage =
  | { kind: 'state'; lesson: string; step: number; count: number; blanked: boolean; startedAt: number }
  | { kind: 'hello' }
  | { kind: 'go'; lesson: string; step: number }
  | { kind: 'blank'; on: boolean }
  | { kind: 'timer'; startedAt: number };

type Envelope = PresenterMessage & { from: string };

export interface PresenterChannel {
  post(m: PresenterMessage): void;
  close(): void;
}

/** Opens the channel; `onMessage` gets the other windows' messages. Without BroadcastChannel it does nothing. */
export function openChannel(onMessage: (m: PresenterMessage) => void): PresenterChannel {
  if (typeof BroadcastChannel !== 'function') return { post() {}, close() {} };
  const id = Math.random().toString(36).slice(2);
  const bc = new BroadcastChannel(CHANNEL_NAME);
  bc.onmessage = (e: MessageEvent) => {
    const m = e.data as Envelope | null;
    if (!m || typeof m !== 'object' || m.from === id || typeof m.kind !== 'string') return;
    onMessage(m);
  };
  return {
    post: (m) => bc.postMessage({ ...m, from: id }),
    close: () => bc.close(),
  };
}

/** When the talk started: kept for the tab's session, so reloading either window keeps the timer. */
export function talkStart(reset = false): number {
  const KEY = 'kinelab:talk-start';
  try {
    const v = Number(sessionStorage.getItem(KEY));
    if (!reset && Number.isFinite(v) && v > 0) return v;
    const now = Date.now();
    sessionStorage.setItem(KEY, String(now));
    return now;
  } catch {
    return Date.now();
  }
}

/** "12:05" (minutes:seconds), or "1:02:05" past an hour. */
export function formatElapsed(ms: number): string {
  const s = Math.max(0, Math.floor(ms / 1000));
  const h = Math.floor(s / 3600),
    m = Math.floor((s % 3600) / 60),
    sec = s % 60;
  const two = (n: number) => String(n).padStart(2, '0');
  return h > 0 ? `${h}:${two(m)}:${two(sec)}` : `${m}:${two(sec)}`;
}
