/**
 * The built site under a sub-path: it loads with no console error and no 404, every
 * built-in route renders, the canvas is not blank, and a bad link shows its error in
 * the page instead of a blank page.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launch, openPlayground, serveDist, VIEWPORT, watchProblems, type Site } from './helpers';

let site: Site;
let browser: Browser;

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist('/sub/kinelab/'), launch()]);
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('the built page', () => {
  it('loads the home page under /sub/kinelab/ with a title, a favicon and no console error or 404', async () => {
    const page = await browser.newPage({ viewport: VIEWPORT });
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
    const page = await browser.newPage({ viewport: VIEWPORT });
    const problems = watchProblems(page);
    await openPlayground(page, site.url, 'chain=arm3&solver=lm');
    const colours = await page.evaluate(() => (window as unknown as { kinelab: { playground: { probe(): { distinctColours(): number } } } }).kinelab.playground.probe().distinctColours());
    // A blank canvas has one colour; the grid, bones, joints and target give many.
    expect(colours).toBeGreaterThan(8);
    await page.waitForSelector('.plot[data-plot="error"] canvas');
    expect(await page.locator('.formula [data-key="error"] .katex').count()).toBe(1);
    expect(problems.filter((p) => !p.includes('GPU stall'))).toEqual([]);
    await page.close();
  });

  it('goes from the home page to the playground by a card and back by the navigation', async () => {
    const page = await browser.newPage({ viewport: VIEWPORT });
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
    const page = await browser.newPage({ viewport: VIEWPORT });
    await page.goto(`${site.url}#/no-such-view`);
    await expect.poll(() => page.locator('h1').textContent()).toBe('No such page');
    await openPlayground(page, site.url, 'chain=arm2&solver=lmm&target=1,x,0');
    const toasts = await page.locator('.toast.error').allTextContents();
    expect(toasts.some((t) => t.includes('solver: unknown solver "lmm"'))).toBe(true);
    expect(toasts.some((t) => t.includes('target: "x" is not a number'))).toBe(true);
    // The page still works: the chain is drawn and a trace was recorded with the defaults.
    expect(await page.locator('.playbar .pos').textContent()).toContain('iteration');
    await page.close();
  });
});
