/**
 * #/notation: the table of the lecture's symbols beside the lessons', typeset, with
 * links to the lessons; the table of the lecture's typos with their corrections.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, newPage, serveDist, TEST_TIMEOUT, watchProblems, type Site } from './helpers';
import { LECTURE_CORRECTIONS, NOTATION } from '../../src/explain/notation';

let site: Site;
let browser: Browser;
let page: Page;
let problems: string[];

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist(), launch()]);
  page = await newPage(browser);
  problems = watchProblems(page);
}, TEST_TIMEOUT);
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('the notation page', () => {
  it('lists every symbol typeset, with what it means and links to the lessons', async () => {
    await page.goto(`${site.url}#/notation`);
    await page.waitForSelector('.nt-symbols tbody tr');
    const rows = page.locator('.nt-symbols tbody tr');
    expect(await rows.count()).toBe(NOTATION.length);
    // Every row's lecture symbol is KaTeX output, without an error box.
    expect(await page.locator('.nt-symbols tbody tr td:first-child .katex').count()).toBe(NOTATION.length);
    expect(await page.locator('.nt-table .katex-error').count()).toBe(0);
    expect(await rows.nth(0).innerText()).toContain(NOTATION[0].meaning.en);
    const hrefs = await page.$$eval('.nt-symbols a', (as) => as.map((a) => a.getAttribute('href')));
    expect(hrefs).toContain('#/lesson/jacobians/ball-joint');
    expect(problems).toEqual([]);
  });

  it('lists the lecture’s typos with their corrections', async () => {
    const ids = await page.$$eval('.nt-corrections tbody tr', (rs) =>
      rs.map((r) => (r as HTMLElement).dataset.correction),
    );
    expect(ids).toEqual(LECTURE_CORRECTIONS.map((c) => c.id));
    const reach = await page.locator('[data-correction="reachability"]').innerText();
    expect(reach).toMatch(/only the straight arm/);
    expect(await page.locator('[data-correction="ball-joint-axes"] .katex').count()).toBeGreaterThan(0);
  });
});
