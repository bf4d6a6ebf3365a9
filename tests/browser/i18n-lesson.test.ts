/**
 * A lesson step in Chinese, in a real browser: `?lang=zh` opens the lesson with its
 * Chinese words (lessons/zh/), the playback bar and the status line in Chinese, and the
 * live region announcing in Chinese. The top bar's switch to English in the middle of
 * playback keeps the step and the cursor (the view writes `t=` into the link first).
 */
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, serveDist, watchProblems, type Site } from './helpers';
import { parseLesson } from '../../src/lessons';
import { readTranslation } from '../../src/lessons/translation';

let site: Site;
let browser: Browser;
let page: Page;
let problems: string[];

interface LessonProbe {
  lesson: string;
  step: number;
  count: number;
  ok: boolean;
  cursor: number;
  events: number;
  playing: boolean;
  announced: string;
  title: string | null;
}

const FILE = 'lessons/11-levenberg-marquardt.md';
const source = parseLesson(readFileSync(FILE, 'utf8'), FILE).lesson!;
const zhFile = 'lessons/zh/11-levenberg-marquardt.md';
const words = readTranslation(readFileSync(zhFile, 'utf8'), zhFile, source, 'zh');
/** Step 2, "A trial and its gain ratio": a Levenberg–Marquardt solve with trials to play, no question. */
const STEP = 2;
const stepId = source.steps[STEP - 1].id!;

const CJK = /[\u4e00-\u9fff]/;
/** A run of English words: two or more words of letters, as a sentence or a label would have. */
const ENGLISH = /\b[A-Za-z]{3,}\b[ ,]+\b[A-Za-z]{2,}\b/;

const probe = (p: Page) =>
  p.evaluate(() =>
    (window as unknown as { kinelab: { lesson: { probe(): unknown } } }).kinelab.lesson.probe(),
  ) as Promise<LessonProbe>;

async function waitForStep(p: Page, lang: string): Promise<LessonProbe> {
  await p.waitForFunction(
    ([step, l]) => {
      const v = (window as unknown as { kinelab?: { lesson?: { probe(): { step: number; ok: boolean } } } }).kinelab
        ?.lesson;
      return document.documentElement.lang === l && v?.probe().step === step && v.probe().ok;
    },
    [STEP, lang] as const,
  );
  return probe(p);
}

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist(), launch()]);
  page = await browser.newPage({ viewport: { width: 1280, height: 720 }, locale: 'en-GB' });
  problems = watchProblems(page);
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('a lesson step in Chinese', () => {
  it('shows the title, the narration, the playback bar and the status line in Chinese', async () => {
    expect(words.issues).toEqual([]);
    await page.goto(`${site.url}?lang=zh#/lesson/levenberg-marquardt/${STEP}`);
    const shown = await waitForStep(page, 'zh-CN');
    const zhStep = words.texts!.steps.get(stepId)!;
    expect(shown.title).toBe(zhStep.title);
    expect(await page.textContent('.lv-step-title')).toBe(zhStep.title);
    expect(await page.textContent('.lv-lesson-title')).toBe(words.texts!.title);
    const narration = (await page.textContent('.lv-narration')) ?? '';
    expect(narration).toMatch(CJK);
    // Numbers and live values are written into the Chinese narration too.
    expect(narration).not.toMatch(/\{\{/);

    const bar = await page.evaluate(() => {
      const b = document.querySelector('.lv-playbar')!;
      return {
        label: b.getAttribute('aria-label') ?? '',
        buttons: [...b.querySelectorAll('button')].map((x) => x.getAttribute('aria-label') ?? ''),
        text: (b as HTMLElement).innerText,
        options: [...b.querySelectorAll('option')].map((o) => o.textContent ?? ''),
      };
    });
    expect(bar.label).toBe('回放记录下的求解过程');
    for (const label of bar.buttons) expect(label).toMatch(CJK);
    expect(bar.text).toMatch(/速度/);
    expect(bar.text).toMatch(/第 \d+ 次迭代/);
    expect(bar.options).toContain('迭代');
    for (const t of [bar.text, ...bar.options]) expect(t).not.toMatch(ENGLISH);

    const status = (await page.textContent('.lv-stage .status')) ?? '';
    expect(status).toMatch(/^列文伯格-马夸尔特法（LM） · 误差 /);
    expect(problems).toEqual([]);
  });

  it('announces the step and the cursor in Chinese on the live region', async () => {
    await page.waitForFunction(() => document.querySelector('[data-announcer]')?.textContent !== '');
    const region = await page.evaluate(() => {
      const r = document.querySelector('[data-announcer]')!;
      return { text: r.textContent ?? '', live: r.getAttribute('aria-live') };
    });
    expect(region.live).toBe('polite');
    expect(region.text).toMatch(new RegExp(`^第 ${STEP} 步，共 ${source.steps.length} 步：`));
    expect(region.text).toMatch(/（事件 \d+ \/ \d+）$/);
    expect(region.text).not.toMatch(ENGLISH);
    // A move of the cursor is announced in Chinese too.
    await page.keyboard.press('Shift+ArrowRight');
    await page.waitForFunction(
      (before) => document.querySelector('[data-announcer]')?.textContent !== before,
      region.text,
    );
    const moved = (await probe(page)).announced;
    expect(moved).toMatch(/^第 \d+ 次迭代：/);
  });

  it('keeps the step and the cursor when the top bar switches to English during playback', async () => {
    await page.goto(`${site.url}?lang=zh#/lesson/levenberg-marquardt/${STEP}`);
    const start = await waitForStep(page, 'zh-CN');
    await page.click('.lv-playbar button[data-action="start"]');
    await page.click('.lv-playbar button[data-action="play"]');
    await page.waitForFunction(() => {
      const p = (
        window as unknown as { kinelab: { lesson: { probe(): { cursor: number; playing: boolean } } } }
      ).kinelab.lesson.probe();
      return p.playing && p.cursor >= 2;
    });
    // Read the cursor and click in the same task: playback cannot move between the two.
    const at = await page.evaluate(() => {
      const p = (
        window as unknown as { kinelab: { lesson: { probe(): { cursor: number; playing: boolean } } } }
      ).kinelab.lesson.probe();
      document.querySelector<HTMLButtonElement>('.lang-switch button[data-lang="en"]')!.click();
      return p;
    });
    expect(at.playing).toBe(true);
    expect(at.cursor).toBeLessThan(start.events - 1);
    const after = await waitForStep(page, 'en');
    expect(after.step).toBe(STEP);
    expect(after.cursor).toBe(at.cursor);
    expect(page.url()).toMatch(new RegExp(`[?&]t=${at.cursor}\\b`));
    expect(page.url()).toMatch(/[?&]lang=en\b/);
    expect(await page.textContent('.lv-step-title')).toBe(source.steps[STEP - 1].title);
    expect(await page.getAttribute('.lv-playbar', 'aria-label')).toBe('Playback of the recorded solve');
    expect(await page.textContent('.lv-narration')).not.toMatch(CJK);
    expect(problems).toEqual([]);
  });

  it("switches the presenter's other window too: every open window follows the switch", async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, locale: 'en-GB' });
    const [lecture, presenter] = [await context.newPage(), await context.newPage()];
    for (const p of [lecture, presenter]) {
      await p.goto(`${site.url}?lang=zh#/lesson/levenberg-marquardt/${STEP}`);
      await waitForStep(p, 'zh-CN');
    }
    await lecture.click('.lang-switch button[data-lang="en"]');
    const after = await waitForStep(presenter, 'en');
    expect(after.step).toBe(STEP);
    expect(await presenter.textContent('.lv-step-title')).toBe(source.steps[STEP - 1].title);
    expect(await presenter.getAttribute('.lang-switch button[data-lang="en"]', 'aria-pressed')).toBe('true');
    await context.close();
  });
});
