/**
 * The playground in a real browser: dragging the target with the mouse and moving
 * it with the keyboard moves the effector and lowers the error; the playback buttons
 * and keys step through the trace and the formula panel's numbers follow; a copied
 * link reopens the same moment.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import {
  launch,
  newPage,
  openPlayground,
  probe,
  serveDist,
  TEST_TIMEOUT,
  WAIT,
  watchProblems,
  type Site,
} from './helpers';

let site: Site;
let browser: Browser;

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist('/sub/kinelab/'), launch()]);
}, TEST_TIMEOUT);
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

const dist = (a: number[], b: number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const formulaText = (page: Page) => page.locator('.formula').innerText();
const canvasBox = async (page: Page) => (await page.locator('.viewport-canvas').boundingBox())!;

/** A point on the target handle's X arrow: hover along it until TransformControls picks the axis. */
async function findHandle(page: Page): Promise<{ x: number; y: number }> {
  const box = await canvasBox(page);
  const p = await probe(page);
  for (let dx = 12; dx < 160; dx += 6) {
    const x = box.x + p.targetOnScreen.x + dx,
      y = box.y + p.targetOnScreen.y;
    await page.mouse.move(x, y);
    if ((await probe(page)).handleAxis === 'X') return { x, y };
  }
  throw new Error('no point on the target handle picks the X axis');
}

describe('the playground', { timeout: TEST_TIMEOUT }, () => {
  it('follows the target dragged with the mouse, solving as it goes, and records the solve', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await openPlayground(page, site.url, 'chain=arm3&solver=lm&target=1.2,1,0');
    const before = await probe(page);
    expect(before.error!).toBeLessThan(1e-5);
    const start = await findHandle(page);
    await page.mouse.down();
    // Drag to the left: the target moves along x by several tenths of a metre.
    for (let i = 1; i <= 10; i++) await page.mouse.move(start.x - 14 * i, start.y);
    const during = await probe(page);
    expect(during.target[0]).toBeLessThan(before.target[0] - 0.2);
    await page.mouse.up();
    await expect.poll(async () => (await probe(page)).target[0], WAIT).toBeLessThan(before.target[0] - 0.2);
    const after = await probe(page);
    expect(dist(after.effector, before.effector)).toBeGreaterThan(0.2);
    expect(after.error!).toBeLessThan(1e-5);
    expect(dist(after.effector, after.target)).toBeLessThan(1e-4);
    // The recorded solve starts at the pose before the drag, where the error was large.
    await page.keyboard.press('Home');
    expect((await probe(page)).error!).toBeGreaterThan(0.2);
    expect(problems.filter((p) => !p.includes('GPU stall'))).toEqual([]);
    await page.close();
  });

  it('moves the target with the arrow keys when the 3D view has focus', async () => {
    const page = await newPage(browser);
    await openPlayground(page, site.url, 'chain=arm3&solver=ccd&target=1.2,1,0');
    const before = await probe(page);
    await page.locator('.viewport-canvas').focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowLeft');
    const after = await probe(page);
    expect(after.target[1]).toBeCloseTo(before.target[1] + 0.2, 6);
    expect(after.target[0]).toBeCloseTo(before.target[0] - 0.05, 6);
    expect(dist(after.effector, before.effector)).toBeGreaterThan(0.1);
    expect(after.error!).toBeLessThan(1e-3);
    await page.close();
  });

  it('steps through the trace with the buttons and the keys, and the formula numbers follow', async () => {
    const page = await newPage(browser);
    await openPlayground(page, site.url, 'chain=arm3&solver=lm&target=-0.9,1.2,0&theta0=5,5,5');
    const end = await probe(page);
    expect(end.positions).toBeGreaterThan(3);
    expect(end.position).toBe(end.positions - 1);
    const atEnd = await formulaText(page);
    await page.click('.playbar [data-action="start"]');
    expect((await probe(page)).position).toBe(0);
    const atStart = await formulaText(page);
    expect(atStart).not.toBe(atEnd);
    await page.click('.playbar [data-action="forward"]');
    expect((await probe(page)).position).toBe(1);
    const first = await formulaText(page);
    expect(first).not.toBe(atStart);
    // Keys work when focus is on the page (not in the 3D view or a field).
    await page.locator('.sidebar h2:visible').first().click();
    await page.keyboard.press('ArrowRight');
    expect((await probe(page)).position).toBe(2);
    expect(await formulaText(page)).not.toBe(first);
    await page.keyboard.press('ArrowLeft');
    expect(await formulaText(page)).toBe(first);
    await page.keyboard.press('End');
    expect((await probe(page)).position).toBe(end.positions - 1);
    await page.keyboard.press('Home');
    expect((await probe(page)).position).toBe(0);
    // Space plays to the end (at 8×, so the test does not wait on the playback's pace).
    await page.selectOption('.playbar select >> nth=0', '8');
    await page.locator('.sidebar h2:visible').first().click();
    await page.keyboard.press(' ');
    await expect.poll(async () => (await probe(page)).position, WAIT).toBe(end.positions - 1);
    await page.close();
  });

  it('steps trial by trial for LM when asked, with λ and ρ changing in the formula', async () => {
    const page = await newPage(browser);
    // A far target from a stretched start makes LM reject trials: finer events than iterations.
    await openPlayground(page, site.url, 'chain=arm2&solver=lm&target=-1.2,-0.6,0&theta0=0.5,0.5&g=event');
    const p = await probe(page);
    expect(p.positions).toBeGreaterThan(p.iterations! + 1);
    await page.click('.playbar [data-action="start"]');
    await page.click('.playbar [data-action="forward"]');
    const a = await page.locator('.formula [data-key="lambda"]').innerText();
    await page.click('.playbar [data-action="forward"]');
    const b = await page.locator('.formula [data-key="lambda"]').innerText();
    expect(a).not.toBe(b);
    await page.close();
  });

  it('shows σ_min, cond(J) and a flattened manipulability ellipse where GN starts at the stretched arm', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await openPlayground(
      page,
      site.url,
      'chain=arm2&solver=gn&target=1.79,0.05,0&theta0=0.5,0.5&show=hinges,residual,ellipsoid&t=0',
    );
    const start = (await probe(page)).conditioning!;
    expect(start.cond).toBeGreaterThan(100);
    expect(start.sigmaMin).toBeLessThan(0.01);
    expect(start.ellipsoidShown).toBe(true);
    // Flattened: the short radius is a tiny fraction of the long one.
    expect(start.radii![1] / start.radii![0]).toBeLessThan(0.01);
    const condRow = page.locator('.formula [data-key="cond"]');
    await expect.poll(() => condRow.innerText(), WAIT).toContain('cond');
    const before = await condRow.innerText();
    // GN's first step from there jumps far: the next pose is bent and well conditioned.
    await page.click('.playbar [data-action="forward"]');
    const next = (await probe(page)).conditioning!;
    expect(next.cond).toBeLessThan(start.cond / 10);
    await expect.poll(() => condRow.innerText(), WAIT).not.toBe(before);
    // The toggle in "Show" hides the ellipse and keeps the numbers.
    await page.locator('.lil-gui .lil-title', { hasText: 'Show' }).click();
    await page.locator('.lil-gui .lil-controller', { hasText: 'manipulability ellipsoid' }).locator('input').uncheck();
    await expect.poll(async () => (await probe(page)).conditioning!.ellipsoidShown, WAIT).toBe(false);
    expect(await condRow.count()).toBe(1);
    expect(problems.filter((p) => !p.includes('GPU stall'))).toEqual([]);
    await page.close();
  });

  it('shows the θ-space of a 2-link arm beside the 3D view: the path follows the cursor and a click sets the start pose', async () => {
    const page = await newPage(browser, { width: 1280, height: 800 });
    const problems = watchProblems(page);
    await openPlayground(page, site.url, 'chain=arm2&solver=lm&target=-1.2,-0.6,0&theta0=0.5,0.5&g=event');
    await expect.poll(async () => (await probe(page)).thetaSpace?.state, WAIT).toBe('ready');
    const end = await probe(page);
    expect(end.thetaSpace!.pathPoints).toBe(end.eventIndex! + 1);
    await page.click('.playbar [data-action="start"]');
    await expect.poll(async () => (await probe(page)).thetaSpace!.pathPoints, WAIT).toBe(1);
    const at0 = (await probe(page)).thetaSpace!.cursorPx;
    await page.click('.playbar [data-action="forward"]');
    await page.click('.playbar [data-action="forward"]');
    const p2 = await probe(page);
    expect(p2.thetaSpace!.pathPoints).toBe(p2.eventIndex! + 1);
    expect(p2.thetaSpace!.cursorPx).not.toBe(at0);
    // The 3D view, the θ-space and the sidebar sit side by side without overlapping.
    const [stage, theta, side] = await Promise.all(
      ['.stage', '.theta-host', '.sidebar'].map(async (s) => (await page.locator(s).boundingBox())!),
    );
    expect(stage.x + stage.width).toBeLessThanOrEqual(theta.x + 1);
    expect(theta.x + theta.width).toBeLessThanOrEqual(side.x + 1);
    expect(theta.width).toBeGreaterThan(250);
    expect(stage.width).toBeGreaterThan(400);
    // A click on the landscape starts the solve there: θ₀ changes and the trace is recorded again.
    const map = (await page.locator('.ts-overlay').boundingBox())!;
    await page.mouse.click(map.x + map.width * 0.7, map.y + map.height * 0.3);
    await expect.poll(async () => (await probe(page)).theta0Deg.join(','), WAIT).not.toBe('0.5,0.5');
    const after = await probe(page);
    expect(after.position).toBe(after.positions - 1);
    expect(after.thetaSpace!.pathPoints).toBe(after.eventIndex! + 1);
    await expect.poll(() => page.evaluate(() => location.hash), WAIT).toContain(`theta0=${after.theta0Deg.join(',')}`);
    // FK mode has no trace to draw: the panel goes away and comes back with IK.
    await page.click('.modebar [data-mode="fk"]');
    expect((await probe(page)).thetaSpace).toBeNull();
    await page.click('.modebar [data-mode="ik"]');
    expect((await probe(page)).thetaSpace).not.toBeNull();
    expect(problems.filter((p) => !p.includes('GPU stall'))).toEqual([]);
    await page.close();
  });

  it('offers a θ-space slice for a longer chain only when asked (ts=on), over the DOFs the link names', async () => {
    const page = await newPage(browser, { width: 1280, height: 800 });
    await openPlayground(page, site.url, 'chain=arm3&solver=gd');
    expect((await probe(page)).thetaSpace).toBeNull();
    await openPlayground(page, site.url, 'chain=arm3&solver=gd&ts=on&dofs=1,2');
    await expect.poll(async () => (await probe(page)).thetaSpace?.state, WAIT).toBe('ready');
    expect(await page.locator('.theta-host .theta-note').innerText()).toContain('slice through the start pose');
    expect(await page.locator('.theta-space select').first().inputValue()).toBe('1');
    await page.close();
  });

  it('names the joints over the 3D view, beside each joint, only the base and the effector on a long chain, and not with show= without labels', async () => {
    const page = await newPage(browser);
    await openPlayground(page, site.url, 'chain=arm3');
    expect((await probe(page)).jointLabels).toEqual(['joint0', 'joint1', 'joint2', 'end']);
    // The effector's name sits just right of and above the effector on screen.
    const p = await probe(page);
    const canvas = await canvasBox(page);
    const label = (await page.locator('.joint-label.effector').boundingBox())!;
    expect(label.x - canvas.x - p.effectorOnScreen.x).toBeGreaterThan(0);
    expect(label.x - canvas.x - p.effectorOnScreen.x).toBeLessThan(40);
    expect(Math.abs(label.y - canvas.y - p.effectorOnScreen.y)).toBeLessThan(40);
    await openPlayground(page, site.url, 'chain=chain20');
    expect((await probe(page)).jointLabels).toEqual(['joint0', 'end']);
    await openPlayground(page, site.url, 'chain=arm3&show=hinges,residual');
    expect((await probe(page)).jointLabels).toEqual([]);
    await page.close();
  });

  it('reopens the same moment from a copied link', async () => {
    const page = await newPage(browser);
    await openPlayground(page, site.url, 'chain=arm3&solver=gd&target=0.4,1.3,0');
    await page.locator('.viewport-canvas').focus();
    await page.keyboard.press('ArrowLeft');
    await page.click('.playbar [data-action="start"]');
    for (let i = 0; i < 3; i++) await page.click('.playbar [data-action="forward"]');
    const want = await probe(page);
    const wantFormula = await formulaText(page);
    // The link is written a moment after the last change: wait for this cursor's.
    await expect
      .poll(() => page.evaluate(() => location.hash), WAIT)
      .toMatch(new RegExp(`[?&]t=${want.eventIndex}(&|$)`));
    const link = await page.evaluate(() => location.href);
    const other = await newPage(browser);
    await other.goto(link);
    await other.waitForFunction(() => document.querySelector('.formula .katex') !== null);
    const got = await probe(other);
    expect(got.solver).toBe('gd');
    expect(got.target).toEqual(want.target);
    expect(got.eventIndex).toBe(want.eventIndex);
    expect(got.error).toBe(want.error);
    expect(got.effector).toEqual(want.effector);
    expect(await formulaText(other)).toBe(wantFormula);
    await other.close();
    await page.close();
  });
});
