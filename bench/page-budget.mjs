// The page's budgets, measured in headless Chromium on the built site (run `npm run build` first):
//   node bench/page-budget.mjs
//  - initial JS: gzipped bytes of the JavaScript the first view loads before it is interactive
//    (≤ 350 KB), for the home page and for a playground link;
//  - interactive: from navigation start to the playground's 'kinelab:interactive' mark (≤ 2 s);
//  - JS per frame while dragging the 20-joint chain with LM (≤ 4 ms): the frame callbacks'
//    time (live solve + scene update), and the renderer.render call's time, per frame;
//  - the analysis views (issue #6, ≤ 50 ms): the longest main-thread task while the two
//    100 × 100 basin maps, the 200 × 200 θ-space landscape and a 300-target race batch
//    compute in the worker, counting the tasks that draw their results. Each is run a few
//    times at a laptop's and a projector's size; with a load average above the core count
//    the figures measure the machine's other work as much as the page's, so it is printed.
import { readFile } from 'node:fs/promises';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';
import { cpus, loadavg } from 'node:os';
import { chromium } from 'playwright-core';
import { serve } from '../scripts/serve.mjs';

const ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
// KINELAB_DIST=/tmp/my-build measures another build than dist/ (see tests/browser/helpers.ts).
const DIST = process.env.KINELAB_DIST || 'dist';
const site = await serve({ dir: DIST, base: '/kinelab/' });
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ARGS });
const stat = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return { n: s.length, median: q(0.5), p95: q(0.95), max: s[s.length - 1] };
};
const ms = (x) => `${x.toFixed(2)} ms`;

async function firstView(route, readyFn) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const js = new Set();
  page.on('response', (r) => {
    if (r.url().endsWith('.js')) js.add(new URL(r.url()).pathname.replace('/kinelab/', ''));
  });
  await page.goto(site.url + route);
  await page.waitForFunction(readyFn, undefined, { timeout: 30_000 });
  const interactive = await page.evaluate(
    () => performance.getEntriesByName('kinelab:interactive')[0]?.startTime ?? null,
  );
  const start = await page.evaluate(() => performance.getEntriesByName('kinelab:start')[0]?.startTime ?? null);
  if (interactive)
    console.log(`  (${route}: main.ts ran at ${start?.toFixed(0)} ms, interactive at ${interactive.toFixed(0)} ms)`);
  let gz = 0,
    raw = 0;
  for (const f of js) {
    const body = await readFile(join(DIST, f));
    raw += body.length;
    gz += gzipSync(body, { level: 9 }).length;
  }
  await page.close();
  return { files: [...js], raw, gz, interactive };
}

const home = await firstView('#/', () => document.querySelector('.home .card') !== null);
console.log(
  `home: ${home.files.length} JS files, ${(home.gz / 1024).toFixed(1)} KB gzipped (${(home.raw / 1024).toFixed(0)} KB raw)`,
);
const pgRuns = [];
let pg;
for (let i = 0; i < 3; i++) {
  pg = await firstView(
    '#/playground?chain=arm3&solver=lm',
    () => performance.getEntriesByName('kinelab:interactive').length > 0,
  );
  pgRuns.push(pg.interactive);
}
console.log(
  `playground: ${pg.files.length} JS files before interactive, ${(pg.gz / 1024).toFixed(1)} KB gzipped (${(pg.raw / 1024).toFixed(0)} KB raw)`,
);
console.log(`playground interactive after: ${pgRuns.map((t) => ms(t)).join(', ')} (fresh page each time)`);

// Dragging the 20-joint chain with LM.
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
await page.goto(site.url + '#/playground?chain=chain20&solver=lm');
await page.waitForFunction(() => window.kinelab?.playground);
const probe = () =>
  page.evaluate(() => {
    const p = window.kinelab.playground.probe();
    delete p.distinctColours;
    return p;
  });
const box = await page.locator('.viewport-canvas').boundingBox();
let p = await probe();
let start = null;
for (let dx = 10; dx < 200 && !start; dx += 5) {
  await page.mouse.move(box.x + p.targetOnScreen.x + dx, box.y + p.targetOnScreen.y);
  if ((await probe()).handleAxis === 'X') start = { x: box.x + p.targetOnScreen.x + dx, y: box.y + p.targetOnScreen.y };
}
if (!start) throw new Error('could not find the target handle');
const before = (await probe()).frameTimes.length;
await page.mouse.down();
const renderTimes = [];
for (let i = 0; i < 120; i++) {
  await page.mouse.move(start.x - i, start.y + Math.sin(i / 10) * 3);
  renderTimes.push((await probe()).stats.render);
}
await page.mouse.up();
p = await probe();
const frames = p.frameTimes.slice(before - p.frameTimes.length);
const f = stat(frames),
  r = stat(renderTimes);
console.log(
  `drag chain20 + LM: ${f.n} frames; JS in frame callbacks (solve + scene): median ${ms(f.median)}, p95 ${ms(f.p95)}, max ${ms(f.max)}`,
);
console.log(`                   renderer.render JS: median ${ms(r.median)}, p95 ${ms(r.p95)}, max ${ms(r.max)}`);
console.log(
  `                   target now (${p.target.map((v) => v.toFixed(2)).join(', ')}), recorded solve: error ${p.error?.toExponential(2)}, ${p.status}`,
);

// The analysis views: the longest long task that starts while the worker computes.
const WATCH = () => {
  window.__tasks = [];
  new PerformanceObserver((l) => {
    for (const e of l.getEntries()) window.__tasks.push([e.startTime, e.duration]);
  }).observe({ type: 'longtask', buffered: true });
  // From the first view's 'computing' (or the race batch's 'running') to every one 'ready' ('done').
  new MutationObserver(() => {
    const els = [...document.querySelectorAll('.basin-side, .theta-space')];
    const race = document.querySelector('.race');
    if (!window.__from && (els.some((x) => x.dataset.state === 'computing') || race?.dataset.batch === 'running'))
      window.__from = performance.now();
    const ready = race
      ? race.dataset.batch === 'done'
      : els.length > 0 && els.every((x) => x.dataset.state === 'ready');
    if (window.__from && !window.__to && ready) window.__to = performance.now();
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-state', 'data-batch'] });
};
const longestInWindow = () =>
  page2.evaluate(() =>
    Math.max(0, ...window.__tasks.filter(([t]) => t >= window.__from && t <= window.__to).map(([, d]) => d)),
  );
let page2;
async function analysisRun(route, viewport, start) {
  page2 = await browser.newPage({ viewport });
  await page2.addInitScript(WATCH);
  await page2.goto(site.url + route);
  if (start) await start(page2);
  // One evaluate the page resolves: waitForFunction would poll from here and add its own tasks to the window.
  await page2.evaluate(
    () =>
      new Promise((ok) => {
        const t = setInterval(() => {
          if (window.__to) {
            clearInterval(t);
            ok();
          }
        }, 50);
      }),
  );
  // Let the task that drew the result end, so it is observed too.
  await page2.waitForTimeout(300);
  const longest = await longestInWindow();
  const span = await page2.evaluate(() => window.__to - window.__from);
  await page2.close();
  return { longest, span };
}
const raceStart = async (p) => {
  await p.waitForSelector('.race-plot .u-over', { timeout: 30_000 });
  await p.waitForTimeout(500);
  await p.fill('.race-batch-bar input[type=number]', '300');
  await p.click('.race-batch-run');
};
const views = [
  ['basin maps 2 × 100 × 100 (GN, LM)', '#/basin?chain=arm2&a=gn&b=lm&res=100', null],
  ['θ-space landscape 200 × 200', '#/theta-space?chain=arm2&solver=lm&scaling=marquardt', null],
  ['race batch, 300 targets × 4', '#/race', raceStart],
];
for (const [name, route, start] of views) {
  for (const viewport of [
    { width: 1280, height: 800 },
    { width: 1920, height: 1080 },
  ]) {
    const runs = [];
    for (let i = 0; i < 3; i++) runs.push({ ...(await analysisRun(route, viewport, start)), load: loadavg()[0] });
    console.log(
      `${name} at ${viewport.width}×${viewport.height}: longest main-thread task while computing ${runs.map((r) => `${r.longest.toFixed(0)} ms`).join(', ')} (window ${runs.map((r) => r.span.toFixed(0)).join(', ')} ms; load ${runs.map((r) => r.load.toFixed(1)).join(', ')} on ${cpus().length} cores)`,
    );
  }
}
await browser.close();
await site.close();
