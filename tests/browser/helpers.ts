/**
 * Shared set-up for the browser tests: Debian's Chromium through playwright-core
 * (CHROMIUM_ARGS below), and the built site served from dist/ by scripts/serve.mjs
 * on a free port of 127.0.0.1, under a base path like a real host would use.
 *
 * KINELAB_DIST=/tmp/my-build serves another build instead of dist/ (Vite refuses a
 * second build into dist/ while another one runs, so an engineer testing their own
 * change builds with `npx vite build --outDir /tmp/my-build` and points the tests there).
 */
import { chromium, type Browser, type BrowserContextOptions, type ConsoleMessage, type Page } from 'playwright-core';
// @ts-expect-error: a plain .mjs script without types
import { serve } from '../../scripts/serve.mjs';

export const CHROMIUM = '/usr/bin/chromium';
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

export interface Site {
  readonly url: string;
  close(): Promise<void>;
}

/** The build the tests serve: $KINELAB_DIST, or dist/. */
export const DIST_DIR = process.env.KINELAB_DIST || 'dist';

export function serveDist(base = '/sub/kinelab/'): Promise<Site> {
  return serve({ dir: DIST_DIR, base, port: 0 }) as Promise<Site>;
}

export function launch(): Promise<Browser> {
  return chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS, headless: true });
}

/** Console errors, page errors and failed requests (a 404 on load counts; a load a navigation cut short does not). */
export function watchProblems(page: Page): string[] {
  const problems: string[] = [];
  page.on('console', (m: ConsoleMessage) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`);
  });
  page.on('requestfailed', (r) => {
    const error = r.failure()?.errorText ?? '';
    // A load cut short by the next navigation (the test moving on) is not the page's fault; a 404 is seen above.
    if (error === 'net::ERR_ABORTED') return;
    problems.push(`failed: ${r.url()} ${error}`);
  });
  return problems;
}

export interface Probe {
  chain: string;
  mode: string;
  solver: string;
  target: number[];
  theta0Deg: number[];
  effector: number[];
  error: number | null;
  liveError: number;
  position: number;
  positions: number;
  eventIndex: number | null;
  iterations: number | null;
  status: string | null;
  stats: { update: number; render: number; frames: number };
  targetOnScreen: { x: number; y: number };
  handleAxis: string | null;
  effectorOnScreen: { x: number; y: number };
  /** The joint names shown over the 3D view, in joint order. */
  jointLabels: string[];
  /** The θ-space panel, when shown: its data-state, the path points drawn and the cursor's pixel. */
  thetaSpace: { state: string; pathPoints: number; cursorPx: string | null } | null;
  /** J's conditioning at the pose on screen, and whether the ellipsoid is drawn. */
  conditioning: { sigmaMin: number; cond: number; radii: number[] | null; ellipsoidShown: boolean } | null;
}

/** The playground's read-only facts (see probe() in src/views/playground/view.ts). */
export function probe(page: Page): Promise<Probe> {
  return page.evaluate(() => {
    const pg = (window as unknown as { kinelab: { playground: { probe(): Record<string, unknown> } } }).kinelab
      .playground;
    const p = pg.probe();
    delete p.distinctColours;
    delete p.frameTimes;
    return p;
  }) as unknown as Promise<Probe>;
}

/** Opens a route and waits until the playground has drawn and its formulas rendered. */
export async function openPlayground(page: Page, base: string, query: string): Promise<void> {
  await page.goto(`${base}#/playground?${query}`);
  await page.waitForFunction(
    () => {
      const w = window as unknown as { kinelab?: { playground?: unknown } };
      return !!w.kinelab?.playground && document.querySelector('.formula .katex') !== null;
    },
    undefined,
    { timeout: ACTION_TIMEOUT },
  );
}

/** Small enough that software WebGL renders quickly, large enough for the full layout. */
export const VIEWPORT = { width: 1100, height: 720 };

/**
 * Limits for a machine that other builds and test runs share. Every wait is on a
 * state (a probe, a selector, the link); these only bound it, generously, so that a
 * loaded machine makes a test slower, not red. Pass WAIT to expect.poll (whose own
 * default gives up after one second).
 */
export const WAIT = { timeout: 30_000, interval: 100 } as const;
/** Per test and per hook (vitest's describe/beforeAll option). */
export const TEST_TIMEOUT = 180_000;
/** Per playwright action and wait (its default is 30 s). */
export const ACTION_TIMEOUT = 60_000;

/** A page with the generous action timeout and the given viewport. */
export async function newPage(browser: Browser, viewport: BrowserContextOptions['viewport'] = VIEWPORT): Promise<Page> {
  const page = await browser.newPage({ viewport });
  page.setDefaultTimeout(ACTION_TIMEOUT);
  return page;
}

/** The main thread's tasks in a window, from a Chromium trace: wall time and thread (CPU) time. */
export interface MainThreadTasks {
  /** Tasks that started inside the window. */
  readonly count: number;
  /** The longest task's wall-clock duration, ms (what a PerformanceObserver 'longtask' sees). */
  readonly longestWall: number;
  /** The most CPU time any one task used, ms: the work that blocked the main thread, whatever the load. */
  readonly longestCpu: number;
}

/** Starts a trace of the page's renderer with the timeline and user-timing categories. */
export function startMainThreadTrace(browser: Browser, page: Page): Promise<void> {
  return browser.startTracing(page, {
    categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'blink.user_timing'],
  });
}

/**
 * Stops the trace and reads the renderer main thread's tasks between two
 * performance.mark()s the page made. A task's thread time (tdur) is the CPU it used;
 * its wall time (dur) also counts the time the OS gave the core to someone else, which
 * on a 2-core machine computing in a worker can be several times longer.
 */
export async function stopMainThreadTrace(browser: Browser, from: string, to: string): Promise<MainThreadTasks> {
  type Ev = {
    name: string;
    ph: string;
    ts: number;
    dur?: number;
    tdur?: number;
    pid: number;
    tid: number;
    args?: { name?: string };
  };
  const { traceEvents } = JSON.parse((await browser.stopTracing()).toString('utf8')) as { traceEvents: Ev[] };
  const main = traceEvents.find((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  const mark = (name: string) => traceEvents.find((e) => e.name === name && (main ? e.pid === main.pid : true));
  const a = mark(from),
    b = mark(to);
  if (!main || !a || !b)
    throw new Error(`the trace lacks ${!main ? 'the renderer main thread' : `the mark "${!a ? from : to}"`}`);
  const tasks = traceEvents.filter(
    (e) =>
      e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.name === 'RunTask' && e.ts >= a.ts && e.ts <= b.ts,
  );
  return {
    count: tasks.length,
    longestWall: Math.max(0, ...tasks.map((e) => (e.dur ?? 0) / 1000)),
    longestCpu: Math.max(0, ...tasks.map((e) => (e.tdur ?? e.dur ?? 0) / 1000)),
  };
}

/** The performance.mark()s watchComputeWindow places at the start and the end of the compute window. */
export const COMPUTE_MARKS = { from: 'kinelab:compute-from', to: 'kinelab:compute-to' } as const;

/** Records every main-thread task over 50 ms from page load on (window.__tasks: [start, duration] in ms). */
export async function watchLongTasks(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { __tasks: [number, number][] };
    w.__tasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__tasks.push([e.startTime, e.duration]);
    }).observe({ type: 'longtask', buffered: true });
  });
}

/**
 * The compute window, seen by the page itself from load on (a poll from the test could
 * miss its start on a loaded machine): window.__from and mark COMPUTE_MARKS.from at the
 * first data-state change that leaves an element matching `selector` 'computing';
 * window.__to and COMPUTE_MARKS.to once at least `count` of them match and all are 'ready'.
 */
export async function watchComputeWindow(page: Page, selector: string, count = 1): Promise<void> {
  await page.addInitScript(
    ([sel, n, marks]) => {
      const w = window as unknown as { __from: number; __to: number };
      new MutationObserver(() => {
        const els = [...document.querySelectorAll(sel)] as HTMLElement[];
        if (!w.__from && els.some((x) => x.dataset.state === 'computing')) {
          w.__from = performance.now();
          performance.mark(marks.from);
        }
        if (w.__from && !w.__to && els.length >= n && els.every((x) => x.dataset.state === 'ready')) {
          w.__to = performance.now();
          performance.mark(marks.to);
        }
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-state'] });
    },
    [selector, count, COMPUTE_MARKS] as const,
  );
}

/**
 * Waits until the page's own observer has seen the end of the compute window, with one
 * evaluate whose promise the page resolves: page.waitForFunction would poll from the
 * test and add its own main-thread tasks (its injected script) to the window it measures.
 */
export function computeWindowEnd(page: Page): Promise<void> {
  return page.evaluate(
    () =>
      new Promise<void>((resolve, reject) => {
        const w = window as unknown as { __to?: number };
        const started = performance.now();
        const tick = setInterval(() => {
          if (w.__to) {
            clearInterval(tick);
            resolve();
          } else if (performance.now() - started > 60_000) {
            clearInterval(tick);
            reject(new Error('the compute window did not end within 60 s'));
          }
        }, 50);
      }),
  );
}

/**
 * The longest task (watchLongTasks) that ran wholly inside [from, to) (performance.now() times); 0 if none.
 * The task that delivers the result ends after `to` and is the result's own handling, not computing.
 */
export function longestBetween(page: Page, from: number, to: number): Promise<number> {
  return page.evaluate(
    ([a, b]) =>
      Math.max(
        0,
        ...(window as unknown as { __tasks: [number, number][] }).__tasks
          .filter(([t, d]) => t >= a && t + d <= b)
          .map(([, d]) => d),
      ),
    [from, to],
  );
}
