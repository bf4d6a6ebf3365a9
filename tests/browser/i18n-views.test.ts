/**
 * The home, motion, exercise and notation views in Chinese (`?lang=zh` before the hash): their
 * headings, controls and accessible names come from the zh catalogue, the notation's meanings are
 * the Chinese ones and still typeset, and a failing check on the exercise page says its first
 * failure in Chinese, with the numbers the grader gives.
 */
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, newPage, serveDist, TEST_TIMEOUT, watchProblems, type Site } from './helpers';
import { exerciseById } from '../../src/exercises/catalog';
import { drawCases, gradeSubmission } from '../../src/exercises/grade';
import { nodeSandbox } from '../../src/cli/exercise/node-sandbox';
import { NOTATION } from '../../src/explain/notation';
import { useLanguage } from '../../src/i18n';
import { failureSentence } from '../../src/views/exercise/failure-words';

let site: Site;
let browser: Browser;
let page: Page;
let problems: string[];

const open = async (route: string, ready: string) => {
  await page.goto(`${site.url}?lang=zh#/${route}`);
  await page.waitForSelector(ready);
};
const texts = (selector: string) => page.locator(selector).allTextContents();

describe('the views in Chinese', { timeout: TEST_TIMEOUT }, () => {
  beforeAll(async () => {
    [site, browser] = await Promise.all([serveDist(), launch()]);
    page = await newPage(browser, { width: 1280, height: 720 });
    problems = watchProblems(page);
  }, TEST_TIMEOUT);
  afterAll(async () => {
    await browser?.close();
    await site?.close();
  });

  it('shows the home page’s headings, starting points and exercise links in Chinese', async () => {
    await open('', '.exercises-slot li');
    expect(await page.getAttribute('html', 'lang')).toBe('zh-CN');
    const headings = await texts('.home > h2, .home-section > h2');
    expect(headings).toEqual(expect.arrayContaining(['从这里开始', '课程', '练习', '动作']));
    expect(await page.textContent('.card h2')).toBe('拖动三连杆手臂');
    expect(await page.locator('.exercise-lesson').first().textContent()).toBe('课程');
    expect(await page.locator('a[href="#/motion"]', { hasText: '打开动作视图' }).count()).toBe(1);
  });

  it('shows the motion view’s toolbar, panels and the 3D view’s keys in Chinese', async () => {
    await open('motion', '.motion-hierarchy h3');
    expect(await page.textContent('button.motion-open')).toBe('打开 BVH 文件…');
    expect(await page.textContent('button[data-action="undo"]')).toBe('撤销');
    expect(await page.textContent('button[data-action="export"]')).toBe('导出 BVH');
    expect(await texts('.motion-sidebar h3')).toEqual(
      expect.arrayContaining(['角色 IK', '整段动作上的目标', expect.stringMatching(/^层级 · \d+ 个关节/)]),
    );
    expect(await page.getAttribute('.motion-stage canvas', 'aria-label')).toMatch(/^角色的 3D 视图/);
    expect(await page.locator('.motion-ik .ik-status').textContent()).toMatch(/^拖动 \S+；/);
  });

  it('shows the exercise page’s controls in Chinese and says a failing check’s first failure in Chinese', async () => {
    await open('exercise/fk-chain', '.cm-content');
    expect(await page.textContent('button.ex-check')).toBe('检查');
    expect(await texts('.ex-statement h2')).toEqual(['提示']);
    expect(await page.textContent('.ex-hint-button')).toMatch(/^显示提示（第 1 条，共 \d 条）$/);
    const mistake = readFileSync('lessons/exercises/fk-chain/mistakes/r-q-order.js', 'utf8');
    await page.click('.cm-content');
    await page.keyboard.press('Control+A');
    await page.keyboard.insertText(mistake);
    await page.click('button.ex-check');
    await page.waitForFunction(() => document.querySelector<HTMLElement>('.ex-result')?.dataset.state === 'failed');
    const def = exerciseById('fk-chain')!;
    const grade = await gradeSubmission(def, 'submission.js', mistake, drawCases(def), nodeSandbox);
    useLanguage('zh');
    const expected = failureSentence(grade.first!);
    useLanguage('en');
    expect(expected).toMatch(/^Q_1 第 0 行：应为 \(.+\)，实际为 \(.+\)$/);
    expect(await page.textContent('.ex-first-message')).toBe(expected);
    expect(await page.textContent('.ex-summary')).toMatch(/^未通过：\d+ 个用例中有 \d+ 个失败。$/);
    expect(await page.getAttribute('.ex-cases', 'aria-label')).toBe('全部用例');
    // Leave the student's code as it was for the next visit.
    await page.evaluate(() => localStorage.removeItem('kinelab:exercise:fk-chain'));
  });

  it('shows the notation’s headings and meanings in Chinese, every symbol typeset', async () => {
    await open('notation', '.nt-symbols tbody tr');
    expect(await page.textContent('h1')).toBe('符号表');
    expect(await texts('.nt-symbols th')).toEqual(['课上', '课程', '含义', '代码中', '参见']);
    expect(await page.locator('.nt-symbols tbody tr').nth(0).innerText()).toContain(NOTATION[0].meaning.zh);
    expect(await page.locator('.nt-symbols tbody tr td:first-child .katex').count()).toBe(NOTATION.length);
    expect(await page.locator('.nt-table .katex-error').count()).toBe(0);
    expect(await page.title()).toBe('符号表 · Kinelab');
    expect(problems).toEqual([]);
  });
});
