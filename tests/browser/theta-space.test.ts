/**
 * The θ-space panel (#/theta-space) and the basin maps (#/basin) in Chromium: the
 * landscape is computed in the worker and drawn, the iterate path follows the cursor
 * point by point, a click on the landscape starts the solver there; both basin maps
 * finish in the worker (LM converging from at least as many starts as GN), and a running
 * map can be cancelled. How long the main thread's tasks are meanwhile is a figure of
 * `node bench/page-budget.mjs`, not of these tests.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { computeWindowEnd, launch, serveDist, watchComputeWindow, watchProblems, type Site } from './helpers';

let site: Site;
let browser: Browser;

beforeAll(async () => {
  site = await serveDist();
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

interface ThetaProbe {
  cursor: number;
  events: number;
  first: number[];
}
const probe = (page: Page) =>
  page.evaluate(() => {
    const t = (
      window as unknown as { kinelab: { thetaSpace: { cursor: number; trace: { events: { theta: number[] }[] } } } }
    ).kinelab.thetaSpace;
    return { cursor: t.cursor, events: t.trace.events.length, first: t.trace.events[0].theta } as ThetaProbe;
  });
const setCursor = (page: Page, i: number) =>
  page.evaluate(
    (k) =>
      (window as unknown as { kinelab: { thetaSpace: { setCursor(i: number): void } } }).kinelab.thetaSpace.setCursor(
        k,
      ),
    i,
  );
const overlay = (page: Page) =>
  page.$eval('.ts-overlay', (c) => ({
    points: Number((c as HTMLElement).dataset.pathPoints),
    at: (c as HTMLElement).dataset.cursorPx ?? '',
  }));

async function openTheta(page: Page, query: string): Promise<void> {
  await page.goto(`${site.url}#/theta-space?${query}`);
  await page.waitForFunction(
    () => (document.querySelector('.theta-space') as HTMLElement | null)?.dataset.state === 'ready',
    undefined,
    { timeout: 30_000 },
  );
}

describe('#/theta-space', () => {
  it("draws the worker's landscape and a path whose points follow the cursor", async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const problems = watchProblems(page);
    await openTheta(page, 'chain=arm2&solver=lm&scaling=marquardt');
    const { events } = await probe(page);
    expect(events).toBeGreaterThan(3);
    const seen = new Set<string>();
    for (let i = 0; i < events; i++) {
      await setCursor(page, i);
      const o = await overlay(page);
      expect(o.points).toBe(i + 1);
      seen.add(o.at);
    }
    // The current iterate moves as the cursor does (a rejected LM trial may repeat a point).
    expect(seen.size).toBeGreaterThan(2);
    // The scrubber drives the same cursor.
    await page.$eval('.theta-scrubber', (el) => {
      (el as HTMLInputElement).value = '1';
      el.dispatchEvent(new Event('input', { bubbles: true }));
    });
    expect((await overlay(page)).points).toBe(2);
    expect(await page.$eval('.theta-info', (e) => Number((e as HTMLElement).dataset.sigmaMin))).toBeGreaterThan(0);
    await page.screenshot({ path: 'build/theta-space.png' }).catch(() => {});
    expect(problems).toEqual([]);
    await page.close();
  });

  it('starts the solver from a clicked point of the landscape', async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await openTheta(page, 'chain=arm2&solver=gn');
    const before = await probe(page);
    // The overlay covers exactly the plot area (the axes are outside it).
    const r = (await (await page.$('.ts-overlay'))!.boundingBox())!;
    // A point left of the middle and below: θ₁ < 0, θ₂ < 0.
    await page.mouse.click(r.x + r.width * 0.3, r.y + r.height * 0.7);
    const after = await probe(page);
    expect(after.first[0]).toBeLessThan(0);
    expect(after.first[1]).toBeLessThan(0);
    expect(after.first).not.toEqual(before.first);
    expect(page.url()).toMatch(/theta0=-/);
    await page.close();
  });
  it('reads on a projector: tick labels of at least 14 px at 1920 wide, none clipped, the plot a square as large as fits', async () => {
    for (const viewport of [
      { width: 1920, height: 1080 },
      { width: 1280, height: 800 },
      { width: 800, height: 700 },
    ]) {
      const page = await browser.newPage({ viewport });
      await openTheta(page, 'chain=arm2&solver=lm');
      const where = `at ${viewport.width}×${viewport.height}`;
      const m = await page.evaluate(() => {
        const box = (e: Element) => {
          const r = e.getBoundingClientRect();
          return { x: r.x, y: r.y, w: r.width, h: r.height };
        };
        const panel = document.querySelector('.theta-space')!;
        return {
          panel: box(panel),
          plot: box(panel.querySelector('.pf-plot')!),
          overlay: box(panel.querySelector('.ts-overlay')!),
          ticks: [...panel.querySelectorAll('.pf-xticks > span, .pf-yticks > span')].map((t) => ({
            text: t.textContent,
            size: parseFloat(getComputedStyle(t).fontSize),
            ...box(t),
          })),
          names: ['.pf-xname', '.pf-yname']
            .map((q) => panel.querySelector(q)!)
            .map((n) => ({ text: n.textContent, ...box(n) })),
        };
      });
      if (viewport.width >= 1920)
        for (const t of m.ticks) expect(t.size, `${t.text} ${where}`).toBeGreaterThanOrEqual(14);
      for (const t of m.ticks) expect(t.size, `${t.text} ${where}`).toBeGreaterThanOrEqual(12);
      // Both axes run −180° … 180°, and every label lies wholly inside the panel (nothing clips it).
      expect(
        m.ticks.filter((t) => t.text === '180°'),
        where,
      ).toHaveLength(2);
      expect(
        m.ticks.filter((t) => t.text === '-180°'),
        where,
      ).toHaveLength(2);
      for (const t of [...m.ticks, ...m.names]) {
        expect(t.x, `${t.text} ${where}`).toBeGreaterThanOrEqual(m.panel.x);
        expect(t.x + t.w, `${t.text} ${where}`).toBeLessThanOrEqual(m.panel.x + m.panel.w + 0.5);
        expect(t.y, `${t.text} ${where}`).toBeGreaterThanOrEqual(m.panel.y);
        expect(t.y + t.h, `${t.text} ${where}`).toBeLessThanOrEqual(m.panel.y + m.panel.h + 0.5);
      }
      expect(
        m.names.map((n) => n.text),
        where,
      ).toEqual(['joint0.Zrotation', 'joint1.Zrotation']);
      // The overlay is the plot area: two full turns drawn to the same scale (a square, so
      // a D = I trust region is a circle), as large as the panel's shorter side allows.
      expect(m.overlay, where).toEqual(m.plot);
      expect(Math.abs(m.plot.w - m.plot.h), where).toBeLessThanOrEqual(1);
      expect(Math.max(m.plot.w / m.panel.w, m.plot.h / m.panel.h), where).toBeGreaterThan(0.75);
      await page.screenshot({ path: `build/theta-space-${viewport.width}.png` }).catch(() => {});
      await page.close();
    }
  });

  it('computes the 200 × 200 landscape in the worker and draws it', async () => {
    const page = await browser.newPage({ viewport: { width: 1920, height: 1080 } });
    // From the panel's first 'computing' to its 'ready' (the result drawn).
    await watchComputeWindow(page, '.theta-space');
    const problems = watchProblems(page);
    await page.goto(`${site.url}#/theta-space?chain=arm2&solver=lm&scaling=marquardt`);
    await computeWindowEnd(page);
    const status = await page.$eval('.ts-status', (e) => e.textContent);
    expect(status).toMatch(/^200 × 200 in \d+ ms/);
    expect(problems).toEqual([]);
    await page.close();
  });
});

describe('#/basin', () => {
  it('finishes both maps in the worker, LM converging from at least as many starts as GN', async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    // From the first map's 'computing' until both are 'ready'.
    await watchComputeWindow(page, '.basin-side', 2);
    const problems = watchProblems(page);
    await page.goto(`${site.url}#/basin?chain=arm2&a=gn&b=lm&res=100`);
    await computeWindowEnd(page);
    const success = await page.$$eval('.basin-side', (ss) =>
      ss.map((s) => ({ method: (s as HTMLElement).dataset.method, rate: Number((s as HTMLElement).dataset.success) })),
    );
    expect(success.map((s) => s.method)).toEqual(['gn', 'lm']);
    expect(success[1].rate).toBeGreaterThanOrEqual(success[0].rate);
    expect(success[1].rate).toBeGreaterThan(0.99);
    await page.screenshot({ path: 'build/basin.png' }).catch(() => {});
    expect(problems).toEqual([]);
    await page.close();
  });

  it('aligns the two maps and shows every tick label whole, on a laptop, a projector and a narrow window', async () => {
    for (const viewport of [
      { width: 1280, height: 800 },
      { width: 1920, height: 1080 },
      { width: 800, height: 700 },
    ]) {
      const page = await browser.newPage({ viewport });
      await page.goto(`${site.url}#/basin?chain=arm2&a=gn&b=lm&res=40`);
      await page.waitForFunction(
        () => [...document.querySelectorAll('.basin-side')].every((s) => (s as HTMLElement).dataset.state === 'ready'),
        undefined,
        { timeout: 60_000 },
      );
      const layout = await page.evaluate(() => {
        const box = (e: Element) => {
          const r = e.getBoundingClientRect();
          return { x: r.x, y: r.y, w: r.width, h: r.height };
        };
        return [...document.querySelectorAll('.basin-side')].map((side) => ({
          plot: box(side.querySelector('.pf-plot')!),
          ticks: [...side.querySelectorAll('.pf-xticks > span, .pf-yticks > span')].map((t) => ({
            text: t.textContent,
            ...box(t),
          })),
          status: side.querySelector('.basin-status')!.textContent,
        }));
      });
      const where = `at ${viewport.width}×${viewport.height}`;
      expect(layout, where).toHaveLength(2);
      const [a, b] = layout;
      // GN's status is longer than LM's (it lists failures); the maps must still line up.
      expect(a.status!.length, where).toBeGreaterThan(b.status!.length);
      expect(Math.abs(a.plot.y - b.plot.y), where).toBeLessThan(0.5);
      expect(Math.abs(a.plot.h - b.plot.h), where).toBeLessThan(0.5);
      expect(a.plot.w, where).toBeCloseTo(a.plot.h, 0);
      expect(a.plot.w, where).toBeGreaterThan(viewport.width * 0.25);
      for (const side of layout) {
        // −180°, −90°, 0°, 90°, 180° on both axes, each wholly inside the window.
        expect(
          side.ticks.map((t) => t.text).filter((t) => t === '180°'),
          where,
        ).toHaveLength(2);
        for (const t of side.ticks) {
          expect(t.x, `${t.text} ${where}`).toBeGreaterThanOrEqual(0);
          expect(t.x + t.w, `${t.text} ${where}`).toBeLessThanOrEqual(viewport.width);
          expect(t.y, `${t.text} ${where}`).toBeGreaterThanOrEqual(0);
          expect(t.y + t.h, `${t.text} ${where}`).toBeLessThanOrEqual(viewport.height);
        }
      }
      // The right map's axes do not run into the left map's.
      expect(Math.max(...a.ticks.map((t) => t.x + t.w)), where).toBeLessThan(Math.min(...b.ticks.map((t) => t.x)));
      await page.screenshot({ path: `build/basin-${viewport.width}.png` }).catch(() => {});
      await page.close();
    }
  });

  it('cancels the maps while they compute', async () => {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(`${site.url}#/basin?chain=arm4&a=gd&b=lm&res=400`);
    await page.waitForSelector('.basin-side[data-state="computing"]', { timeout: 20_000 });
    await page.click('.basin-cancel');
    await page.waitForFunction(
      () =>
        [...document.querySelectorAll('.basin-side')].every((s) => (s as HTMLElement).dataset.state === 'cancelled'),
      undefined,
      { timeout: 10_000 },
    );
    await page.close();
  });
});
