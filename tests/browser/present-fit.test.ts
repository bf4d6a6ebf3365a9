/**
 * Presenter mode on a 1280 × 720 projector: every step of every lesson fits the
 * screen with nothing scrolled or cut off. The page does not scroll, no panel (the
 * header, the text column, the scene, θ-space, the plots, the playback bar) scrolls,
 * and no element of the lesson leaves the screen or the panel it belongs to. The text
 * column gets there by shrinking its type (ui/presenter/fit.ts), never below the floor
 * a room can read, and wide formulas wrap. In English and in Chinese.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, newPage, serveDist, TEST_TIMEOUT, watchProblems, type Site } from './helpers';
import { parseLesson } from '../../src/lessons';

/** Every lesson's id and number of steps, read from lessons/ as the page bundles them. */
const LESSONS = readdirSync('lessons')
  .filter((f) => f.endsWith('.md') && f !== 'README.md')
  .sort()
  .flatMap((f) => {
    const lesson = parseLesson(readFileSync(`lessons/${f}`, 'utf8'), `lessons/${f}`).lesson;
    return lesson ? [{ id: lesson.meta.id, steps: lesson.steps.length }] : [];
  });

let site: Site;
let browser: Browser;
let page: Page;
let problems: string[];

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist(), launch()]);
  page = await newPage(browser, { width: 1280, height: 720 });
  problems = watchProblems(page);
}, TEST_TIMEOUT);
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/** Waits for step `n` on screen, its motion loaded, its formula typeset and the fit settled. */
async function settle(p: Page, n: number): Promise<void> {
  await p.waitForFunction((s) => {
    const w = window as unknown as { kinelab?: { lesson?: { probe(): { step: number } } } };
    const status = document.querySelector('.lv-stage .status')?.textContent ?? '';
    return w.kinelab?.lesson?.probe().step === s && !status.includes('loading');
  }, n);
  // The formula panel typesets once KaTeX has loaded (after the first paint).
  await p
    .waitForFunction(
      () => {
        const box = document.querySelector<HTMLElement>('.lv-formula');
        return !box || box.hidden || (box.querySelector('.formula')?.childElementCount ?? 0) > 0;
      },
      undefined,
      { timeout: 5000 },
    )
    .catch(() => undefined);
  // The fit runs in the frame after a size change: let two such rounds pass.
  await p.evaluate(
    () =>
      new Promise<void>((resolve) => {
        let frames = 6;
        const tick = () => (--frames === 0 ? resolve() : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
  );
}

/** What does not fit the screen: scrolling panels, and elements outside the screen or their panel. */
function overflows(p: Page): Promise<string[]> {
  return p.evaluate(() => {
    const out: string[] = [];
    const vw = innerWidth;
    const vh = innerHeight;
    const page = document.scrollingElement!;
    if (page.scrollHeight > page.clientHeight || page.scrollWidth > page.clientWidth) {
      out.push(`the page scrolls: ${page.scrollWidth} × ${page.scrollHeight}`);
    }
    const PANELS = '.lv-head, .lv-text, .lv-stage, .lv-theta, .lv-plots, .lv-race-plot, .lv-playbar';
    const name = (e: Element) => `${e.tagName.toLowerCase()}.${String(e.className).split(' ')[0]}`;
    for (const panel of document.querySelectorAll<HTMLElement>(PANELS)) {
      if (panel.getClientRects().length === 0) continue;
      if (panel.scrollHeight > panel.clientHeight + 1 || panel.scrollWidth > panel.clientWidth + 1) {
        out.push(
          `${name(panel)} scrolls: ${panel.scrollWidth} × ${panel.scrollHeight} in ${panel.clientWidth} × ${panel.clientHeight}`,
        );
      }
    }
    for (const e of document.querySelectorAll('.lesson-view *')) {
      // Labels over the scene follow 3D points and are clipped by it; MathML is for screen readers.
      if (e.closest('.lv-labels, .katex-mathml, .sr-only, svg *') || e.matches('.sr-only')) continue;
      const b = e.getBoundingClientRect();
      if (b.width === 0 || b.height === 0) continue;
      if (b.bottom > vh + 1 || b.right > vw + 1 || b.left < -1 || b.top < -1) {
        out.push(`${name(e)} leaves the screen`);
        continue;
      }
      const panel = e.closest(PANELS);
      if (!panel || panel === e) continue;
      const pb = panel.getBoundingClientRect();
      if (b.bottom > pb.bottom + 1 || b.right > pb.right + 1 || b.top < pb.top - 1 || b.left < pb.left - 1) {
        out.push(`${name(e)} leaves ${name(panel)}`);
      }
    }
    return [...new Set(out)];
  });
}

/** Whether the text column fits (on a screen lower than a projector's only the text column is fitted). */
const textFits = (p: Page) =>
  p.evaluate(() => {
    const t = document.querySelector<HTMLElement>('.lv-text')!;
    return t.scrollHeight <= t.clientHeight + 1 && t.scrollWidth <= t.clientWidth + 1;
  });

const fitFactor = (p: Page) =>
  p.evaluate(() => Number(document.querySelector<HTMLElement>('.lv-text')?.style.getPropertyValue('--fit') || 1));

describe('presenter mode at 1280 × 720', () => {
  it('finds the lessons to check', () => {
    expect(LESSONS.length).toBeGreaterThanOrEqual(12);
  });

  // In both languages: Chinese sets the same formulas beside other words.
  for (const lang of ['en', 'zh'] as const)
    for (const { id, steps } of LESSONS) {
      it(
        `fits every step of ${id} on the screen in ${lang}: narration, formula and scene, nothing scrolls`,
        async () => {
          await page.goto(`${site.url}?lang=${lang}#/lesson/${id}/1?present`);
          const misfits: string[] = [];
          for (let n = 1; n <= steps; n++) {
            if (n > 1) await page.keyboard.press('ArrowRight');
            await settle(page, n);
            const found = await overflows(page);
            if (found.length > 0) misfits.push(`${id}/${n}: ${found.slice(0, 6).join('; ')}`);
            // The type shrinks to fit, but never below what a room can read.
            expect(await fitFactor(page)).toBeGreaterThanOrEqual(0.66);
          }
          expect(misfits.join('\n')).toBe('');
          expect(problems).toEqual([]);
        },
        TEST_TIMEOUT,
      );
    }

  it(
    'folds the formula behind a toggle (M) when even the smallest type does not fit, and swaps it with the text',
    async () => {
      const small = await newPage(browser, { width: 1280, height: 560 });
      const smallProblems = watchProblems(small);
      // Newton's step has the tallest formula panel (the Hessian and both steps) beside a short narration.
      const gn = parseLesson(readFileSync('lessons/10-gauss-newton.md', 'utf8'), 'gn.md').lesson!;
      const n = gn.steps.findIndex((s) => s.id === 'newton') + 1;
      expect(n).toBeGreaterThan(0);
      await small.goto(`${site.url}#/lesson/gauss-newton/${n}?present`);
      await settle(small, n);
      const state = () =>
        small.evaluate(() => ({
          folded: document.querySelector('.lesson-view')!.classList.contains('lv-fold-formula'),
          narration: document.querySelector('.lv-narration')!.getClientRects().length > 0,
          formula: document.querySelector('.lv-formula')!.getClientRects().length > 0,
          toggle: document.querySelector<HTMLElement>('.lv-formula-toggle')!.innerText,
        }));
      expect(await state()).toEqual({ folded: true, narration: true, formula: false, toggle: 'Show the formula (M)' });
      await small.keyboard.press('m');
      await settle(small, n);
      expect(await state()).toEqual({
        folded: true,
        narration: false,
        formula: true,
        toggle: '← Back to the text (M)',
      });
      expect(await textFits(small)).toBe(true);
      await small.keyboard.press('m');
      await settle(small, n);
      expect((await state()).narration).toBe(true);
      expect(await textFits(small)).toBe(true);
      expect(smallProblems).toEqual([]);
      await small.close();
    },
    TEST_TIMEOUT,
  );
});
