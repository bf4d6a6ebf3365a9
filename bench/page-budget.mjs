// The page's budgets, measured in headless Chromium on the built site (run `npm run build` first):
//   node bench/page-budget.mjs
//  - initial JS: gzipped bytes of the JavaScript the first view loads before it is interactive
//    (≤ 350 KB), for the home page and for a playground link;
//  - interactive: from navigation start to the playground's 'kinelab:interactive' mark (≤ 2 s);
//  - JS per frame while dragging the 20-joint chain with LM (≤ 4 ms): the frame callbacks'
//    time (live solve + scene update), and the renderer.render call's time, per frame.
import { readFile } from 'node:fs/promises';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { serve } from '../scripts/serve.mjs';

const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];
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
  page.on('response', (r) => { if (r.url().endsWith('.js')) js.add(new URL(r.url()).pathname.replace('/kinelab/', '')); });
  await page.goto(site.url + route);
  await page.waitForFunction(readyFn, undefined, { timeout: 30_000 });
  const interactive = await page.evaluate(() => performance.getEntriesByName('kinelab:interactive')[0]?.startTime ?? null);
  const start = await page.evaluate(() => performance.getEntriesByName('kinelab:start')[0]?.startTime ?? null);
  if (interactive) console.log(`  (${route}: main.ts ran at ${start?.toFixed(0)} ms, interactive at ${interactive.toFixed(0)} ms)`);
  let gz = 0, raw = 0;
  for (const f of js) {
    const body = await readFile(join(DIST, f));
    raw += body.length;
    gz += gzipSync(body, { level: 9 }).length;
  }
  await page.close();
  return { files: [...js], raw, gz, interactive };
}

const home = await firstView('#/', () => document.querySelector('.home .card') !== null);
console.log(`home: ${home.files.length} JS files, ${(home.gz / 1024).toFixed(1)} KB gzipped (${(home.raw / 1024).toFixed(0)} KB raw)`);
const pgRuns = [];
let pg;
for (let i = 0; i < 3; i++) {
  pg = await firstView('#/playground?chain=arm3&solver=lm', () => performance.getEntriesByName('kinelab:interactive').length > 0);
  pgRuns.push(pg.interactive);
}
console.log(`playground: ${pg.files.length} JS files before interactive, ${(pg.gz / 1024).toFixed(1)} KB gzipped (${(pg.raw / 1024).toFixed(0)} KB raw)`);
console.log(`playground interactive after: ${pgRuns.map((t) => ms(t)).join(', ')} (fresh page each time)`);

// Dragging the 20-joint chain with LM.
const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
await page.goto(site.url + '#/playground?chain=chain20&solver=lm');
await page.waitForFunction(() => window.kinelab?.playground);
const probe = () => page.evaluate(() => { const p = window.kinelab.playground.probe(); delete p.distinctColours; return p; });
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
const f = stat(frames), r = stat(renderTimes);
console.log(`drag chain20 + LM: ${f.n} frames; JS in frame callbacks (solve + scene): median ${ms(f.median)}, p95 ${ms(f.p95)}, max ${ms(f.max)}`);
console.log(`                   renderer.render JS: median ${ms(r.median)}, p95 ${ms(r.p95)}, max ${ms(r.max)}`);
console.log(`                   target now (${p.target.map((v) => v.toFixed(2)).join(', ')}), recorded solve: error ${p.error?.toExponential(2)}, ${p.status}`);
await browser.close();
await site.close();
