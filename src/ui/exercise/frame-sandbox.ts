/**
 * The page's sandbox for exercise submissions. Each run gets a fresh
 * `<iframe sandbox="allow-scripts">` loading exercise-sandbox.html (public/): an opaque origin,
 * so the code cannot reach the page, its storage or its cookies, under that document's own
 * Content-Security-Policy (default-src 'none': no network). The iframe starts a blob: Worker,
 * which inherits the policy, so the code also has no DOM; the worker removes the network
 * constructors before the submission runs, and the iframe terminates it when the time is up,
 * so an endless loop stops there while the page stays responsive. Only strings cross: the
 * submission's script and the cases' JSON go in, the outcomes' JSON comes out.
 *
 * The srcdoc form of such an iframe would inherit the page's own policy (script-src 'self'),
 * which allows neither its inline script nor a blob: worker; a document of its own keeps the
 * page's policy strict.
 */
import { harnessSource } from '../../exercises/harness';
import { SUBMISSION_BINDING } from '../../exercises/module-source';
import type { Sandbox, SandboxResult } from '../../exercises/grade';
import type { CaseOutcome } from '../../exercises/harness';
import { t } from '../../i18n';

/** The file name the submission is compiled under, so that a line in a stack is the student's line. */
export const SUBMISSION_FILE = 'submission.js';
/** How long the sandbox's document and worker may take to start (a loaded machine is slow). */
const BOOT_MS = 30_000;

// Runs in the worker. The network constructors live on the global scope's prototypes, so each
// is deleted along the whole chain (the policy blocks the network in any case).
const WORKER_SOURCE = `'use strict';
const post = self.postMessage.bind(self);
const parseJson = JSON.parse;
const placeOf = (err, file) => {
  const m = new RegExp(file.replace('.', '\\\\.') + ':(\\\\d+)(?::(\\\\d+))?').exec(String(err && err.stack));
  return m ? { line: Number(m[1]), column: m[2] ? Number(m[2]) : 0 } : { line: 0, column: 0 };
};
const BLOCKED = ['fetch', 'XMLHttpRequest', 'WebSocket', 'importScripts', 'EventSource', 'WebTransport',
  'BroadcastChannel', 'Worker', 'SharedWorker', 'indexedDB', 'caches', 'postMessage', 'close', 'onmessage'];
self.onmessage = (e) => {
  const job = e.data;
  for (const name of BLOCKED) {
    for (let o = self; o; o = Object.getPrototypeOf(o)) {
      try { delete o[name]; } catch (_) { /* not configurable: shadowed below */ }
    }
    try { Object.defineProperty(self, name, { value: undefined, writable: false, configurable: false }); } catch (_) {}
  }
  self.__kinelabCases = job.casesJson;
  post({ kind: 'started' });
  let out;
  try {
    out = (0, eval)(job.script + '\\n;' + job.harness + '(typeof ' + job.binding + ' === "undefined" ? undefined : ' +
      job.binding + ', self.__kinelabCases, ' + JSON.stringify(job.file) + ', 0)\\n//# sourceURL=' + job.file);
  } catch (err) {
    post({ kind: 'error', message: String((err && err.name) || 'Error') + ': ' + String(err && err.message),
      ...placeOf(err, job.file) });
    return;
  }
  try {
    post({ kind: 'ran', outcomes: parseJson(out) });
  } catch (err) {
    post({ kind: 'error', line: 0, column: 0, message: 'the results could not be read: ' + String(err && err.message) });
  }
};
`;

interface SandboxMessage {
  readonly kinelabSandbox: true;
  readonly ready?: true;
  readonly result?: unknown;
}

const isMessage = (d: unknown): d is SandboxMessage =>
  typeof d === 'object' && d !== null && (d as { kinelabSandbox?: unknown }).kinelabSandbox === true;

/** The iframe's report, checked: anything else is the sandbox failing. */
function readResult(r: unknown): SandboxResult {
  const o = (r ?? {}) as { kind?: unknown; ms?: unknown; outcomes?: unknown; message?: unknown };
  const num = (v: unknown): number => (typeof v === 'number' && Number.isFinite(v) ? v : 0);
  if (o.kind === 'timeout') return { kind: 'timeout', ms: num(o.ms) };
  if (o.kind === 'ran' && Array.isArray(o.outcomes)) return { kind: 'ran', outcomes: o.outcomes as CaseOutcome[] };
  if (o.kind === 'error') {
    const e = o as { line?: unknown; column?: unknown };
    return { kind: 'error', line: num(e.line), column: num(e.column), message: String(o.message) };
  }
  return { kind: 'error', line: 0, column: 0, message: 'the sandbox sent an unreadable result' };
}

interface Job {
  readonly script: string;
  readonly casesJson: string;
  readonly harness: string;
  readonly binding: string;
  readonly file: string;
}

/** One sandboxed iframe, used for one run: it is loaded before it is needed, then removed. */
class Frame {
  private readonly frame = document.createElement('iframe');
  private settle: ((r: SandboxResult) => void) | undefined;
  private pending: { job: Job; timeoutMs: number } | undefined;
  private ready = false;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private started = 0;

  constructor(host: HTMLElement) {
    const f = this.frame;
    f.setAttribute('sandbox', 'allow-scripts');
    f.className = 'exercise-sandbox-frame';
    f.hidden = true;
    f.tabIndex = -1;
    f.setAttribute('aria-hidden', 'true');
    f.title = t().exercise.sandboxTitle;
    window.addEventListener('message', this.onMessage);
    f.src = new URL('exercise-sandbox.html', document.baseURI).href;
    host.appendChild(f);
  }

  run(job: Job, timeoutMs: number): Promise<SandboxResult> {
    return new Promise((resolve) => {
      this.settle = resolve;
      this.pending = { job, timeoutMs };
      this.started = performance.now();
      // A document that never loads (or never answers) ends the run instead of hanging it.
      this.timer = setTimeout(
        () => this.finish({ kind: 'error', line: 0, column: 0, message: 'the sandbox did not start' }),
        BOOT_MS,
      );
      if (this.ready) this.post();
    });
  }

  close(): void {
    clearTimeout(this.timer);
    window.removeEventListener('message', this.onMessage);
    this.frame.remove();
  }

  private post(): void {
    const p = this.pending!;
    clearTimeout(this.timer);
    this.started = performance.now();
    // The iframe stops the worker itself at the limit; this is for an iframe that never reports.
    this.timer = setTimeout(
      () => this.finish({ kind: 'timeout', ms: Math.round(performance.now() - this.started) }),
      p.timeoutMs + BOOT_MS,
    );
    this.frame.contentWindow!.postMessage({ workerSource: WORKER_SOURCE, job: p.job, timeoutMs: p.timeoutMs }, '*');
  }

  private finish(r: SandboxResult): void {
    const settle = this.settle;
    this.settle = undefined;
    this.close();
    settle?.(r);
  }

  private readonly onMessage = (e: MessageEvent): void => {
    if (e.source !== this.frame.contentWindow || !isMessage(e.data)) return;
    if (e.data.ready) {
      this.ready = true;
      if (this.pending) this.post();
      return;
    }
    if (this.settle) this.finish(readResult(e.data.result));
  };
}

/** The page's sandbox, with `dispose` to remove the iframe it keeps loaded for the next run. */
export interface FrameSandbox extends Sandbox {
  dispose(): void;
}

/**
 * A Sandbox that runs each submission in a fresh sandboxed iframe's worker, the iframes placed
 * in `host`. The next run's iframe is loaded as soon as the last one is used, so that a check
 * does not wait for a document to load.
 */
export function frameSandbox(host: HTMLElement = document.body): FrameSandbox {
  let next: Frame | undefined = new Frame(host);
  let disposed = false;
  return {
    async run(script: string, casesJson: string, timeoutMs: number): Promise<SandboxResult> {
      const frame = next ?? new Frame(host);
      next = disposed ? undefined : new Frame(host);
      const job = { script, casesJson, harness: harnessSource(), binding: SUBMISSION_BINDING, file: SUBMISSION_FILE };
      return frame.run(job, timeoutMs);
    },
    dispose() {
      disposed = true;
      next?.close();
      next = undefined;
    },
  };
}
