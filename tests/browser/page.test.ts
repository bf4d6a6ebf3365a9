/**
 * The built site under a sub-path: it loads with no console error and no 404, every
 * built-in route renders, the canvas is not blank, and a bad link shows its error in
 * the page instead of a blank page; `?bvh=URL` on any route opens that file in the
 * motion view and says so.
 */
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, newPage, openPlayground, serveDist, TEST_TIMEOUT, WAIT, watchProblems, type Site } from './helpers';

let site: Site;
let browser: Browser;

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist('/sub/kinelab/'), launch()]);
}, TEST_TIMEOUT);
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('the built page', { timeout: TEST_TIMEOUT }, () => {
  it('loads the home page under /sub/kinelab/ with a title, a favicon and no console error or 404', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await page.goto(`${site.url}`);
    await page.waitForSelector('.home .card');
    expect(await page.title()).toBe('Kinelab');
    const icon = await page.evaluate(() => (document.querySelector('link[rel="icon"]') as HTMLLinkElement).href);
    const res = await page.request.get(icon);
    expect(res.status()).toBe(200);
    expect(await page.locator('.home .card').count()).toBeGreaterThanOrEqual(5);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('draws a canvas that is not blank in the playground, with its formulas and plots', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await openPlayground(page, site.url, 'chain=arm3&solver=lm');
    const colours = await page.evaluate(() =>
      (window as unknown as { kinelab: { playground: { probe(): { distinctColours(): number } } } }).kinelab.playground
        .probe()
        .distinctColours(),
    );
    // A blank canvas has one colour; the grid, bones, joints and target give many.
    expect(colours).toBeGreaterThan(8);
    await page.waitForSelector('.plot[data-plot="error"] canvas');
    expect(await page.locator('.formula [data-key="error"] .katex').count()).toBe(1);
    expect(problems.filter((p) => !p.includes('GPU stall'))).toEqual([]);
    await page.close();
  });

  it('goes from the home page to the playground by a card and back by the navigation', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await page.goto(site.url);
    await page.click('.home .card >> nth=0');
    await page.waitForSelector('.playground canvas');
    await page.click('.topbar nav a[href="#/"]');
    await page.waitForSelector('.home .card');
    expect(problems).toEqual([]);
    await page.close();
  });

  it('shows an unknown route and bad link fields as messages in the page, never a blank page', async () => {
    const page = await newPage(browser);
    await page.goto(`${site.url}#/no-such-view`);
    await expect.poll(() => page.locator('h1').textContent(), WAIT).toBe('No such page');
    await openPlayground(page, site.url, 'chain=arm2&solver=lmm&target=1,x,0');
    const toasts = await page.locator('.toast.error').allTextContents();
    expect(toasts.some((t) => t.includes('solver: unknown solver "lmm"'))).toBe(true);
    expect(toasts.some((t) => t.includes('target: "x" is not a number'))).toBe(true);
    // The page still works: the chain is drawn and a trace was recorded with the defaults.
    expect(await page.locator('.playbar .pos').textContent()).toContain('iteration');
    await page.close();
  });
});

describe('a ?bvh= link', { timeout: TEST_TIMEOUT }, () => {
  const BVH = 'http://bvh.example/files/arm.bvh';
  const body = readFileSync('tests/lessons/fixtures/arm.bvh', 'utf8');
  /** The BVH host, answered by the browser itself: any CORS-enabled host would do the same. */
  const withBvh = async (page: Page) =>
    page.route(BVH, (r) =>
      r.fulfill({ status: 200, body, headers: { 'access-control-allow-origin': '*', 'content-type': 'text/plain' } }),
    );
  const motionFile = (page: Page) =>
    page.evaluate(
      () =>
        (window as unknown as { kinelab?: { motion?: { probe(): { name: string } } } }).kinelab?.motion?.probe().name ??
        null,
    );

  it('opens the file in the motion view from another route, says so, and lets the student leave', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await withBvh(page);
    await page.goto(`${site.url}?bvh=${encodeURIComponent(BVH)}#/playground?chain=arm2`);
    await page.waitForSelector('.toast:has-text("Opened arm.bvh in the Motion view")', { timeout: 60_000 });
    await expect.poll(() => motionFile(page), WAIT).toBe('arm.bvh');
    const where = await page.evaluate(() => ({ search: location.search, hash: location.hash }));
    expect(where.search).toBe('');
    expect(decodeURIComponent(where.hash)).toBe(`#/motion?bvh=${BVH}`);
    // The file's link no longer sends every view to the motion view.
    await page.click('.topbar nav a[href="#/playground"]');
    await page.waitForSelector('.playground canvas');
    // A redirect would have happened before the playground mounted.
    const after = await page.evaluate(() => location.href);
    expect(after).toMatch(/#\/playground/);
    expect(after).not.toContain('bvh');
    expect(problems.filter((p) => !p.includes('GPU stall'))).toEqual([]);
    await page.close();
  });

  it("in a route's own query opens it in the motion view too", async () => {
    const page = await newPage(browser);
    await withBvh(page);
    await page.goto(`${site.url}#/race?bvh=${encodeURIComponent(BVH)}`);
    await expect.poll(() => motionFile(page), WAIT).toBe('arm.bvh');
    expect(await page.evaluate(() => location.hash.split('?')[0])).toBe('#/motion');
    await page.close();
  });
});
