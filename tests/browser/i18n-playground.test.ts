/**
 * The playground side of the page in Chinese: #/playground, #/race, #/theta-space and
 * #/basin opened with ?lang=zh show their controls in Chinese (button labels, menu
 * option labels, aria-labels), and the top bar's English button remounts the view in
 * English with the link's chain, target and solver as they were.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { launch, newPage, probe, serveDist, TEST_TIMEOUT, WAIT, watchProblems, type Site } from './helpers';

let site: Site;
let browser: Browser;

beforeAll(async () => {
  [site, browser] = await Promise.all([serveDist(), launch()]);
}, TEST_TIMEOUT);
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/** The hash's query as key → value. */
function hashQuery(page: Page): Promise<Record<string, string>> {
  return page.evaluate(() => {
    const h = location.hash;
    return Object.fromEntries(new URLSearchParams(h.includes('?') ? h.slice(h.indexOf('?') + 1) : ''));
  });
}

const attr = (page: Page, selector: string, name: string) => page.$eval(selector, (e, n) => e.getAttribute(n), name);
const text = (page: Page, selector: string) => page.$eval(selector, (e) => e.textContent?.trim() ?? '');
const optionLabels = (page: Page, selector: string) =>
  page.$$eval(`${selector} option`, (os) => os.map((o) => o.textContent?.trim() ?? ''));

/** Clicks the top bar's English button and waits until `selector` reads `english`. */
async function toEnglish(page: Page, selector: string, english: string): Promise<void> {
  await page.click('.lang-switch button[data-lang=en]');
  await page.waitForFunction(
    ([s, want]) => document.querySelector(s!)?.textContent?.trim() === want,
    [selector, english],
    WAIT,
  );
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('en');
}

describe('the playground side in Chinese', { timeout: TEST_TIMEOUT }, () => {
  it('#/playground: buttons, panel, menus, labels in Chinese; English keeps chain, target and solver', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await page.goto(`${site.url}?lang=zh#/playground?chain=arm2&solver=gn&target=1.2,0.7,0`);
    await page.waitForFunction(() => !!(window as { kinelab?: { playground?: unknown } }).kinelab?.playground, WAIT);
    expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
    expect(await text(page, '.modebar button[data-mode=ik]')).toBe('IK：拖动目标点');
    expect(await text(page, '.modebar button[data-mode=fk]')).toBe('FK：设置关节');
    expect(await text(page, '.rotate-toggle')).toBe('旋转目标（R）');
    expect(await attr(page, '.stage', 'aria-label')).toBe('3D 视图');
    expect(await attr(page, '.modebar', 'aria-label')).toBe('模式');
    expect(await text(page, '.lil-gui > .lil-title')).toBe('参数');
    const menus = await page.$$eval('.gui-host select', (ss) =>
      ss.map((s) => [...(s as HTMLSelectElement).options].map((o) => o.textContent)),
    );
    expect(menus.flat()).toEqual(
      expect.arrayContaining(['平面机械臂，2 节', '高斯-牛顿法', '列文伯格-马夸尔特法（LM）']),
    );
    expect(await text(page, '.bone-editor summary')).toBe('搭建自己的关节链');
    expect(await attr(page, '.bone-editor [data-key="b0-length"]', 'aria-label')).toBe('第 1 根骨骼的长度（m）');
    expect(await optionLabels(page, '.bone-editor [data-key="b0-type"]')).toEqual(['铰链', '球', '固定']);
    // The option values stay the link's words.
    expect(
      await page.$$eval('.bone-editor [data-key="b0-type"] option', (os) =>
        os.map((o) => (o as HTMLOptionElement).value),
      ),
    ).toEqual(['hinge', 'ball', 'fixed']);
    expect(await text(page, '.status')).toMatch(/^高斯-牛顿法 · 误差 [\d.e-]+ · 已收敛/);
    const before = await probe(page);

    await toEnglish(page, '.modebar button[data-mode=ik]', 'IK: drag the target');
    expect(await attr(page, '.stage', 'aria-label')).toBe('3D view');
    const after = await probe(page);
    expect({ chain: after.chain, solver: after.solver, target: after.target }).toEqual({
      chain: 'arm2',
      solver: 'gn',
      target: before.target,
    });
    expect(await hashQuery(page)).toMatchObject({ chain: 'arm2', solver: 'gn', target: '1.2,0.7,0' });
    expect(problems).toEqual([]);
    await page.close();
  });

  it('#/race: menus, step buttons and table heads in Chinese; English keeps chain, target, methods', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await page.goto(`${site.url}?lang=zh#/race?chain=arm3&target=1.1,1,0&methods=gn,lm`);
    await page.waitForSelector('.race-table tbody tr', WAIT);
    expect(await attr(page, '.race-bar select:nth-of-type(1)', 'aria-label')).toBe('布局');
    expect(await optionLabels(page, '.race-bar label:nth-of-type(1) select')).toEqual([
      '同一视图中叠加显示',
      '并排显示',
    ]);
    expect(await optionLabels(page, '.race-bar label:nth-of-type(2) select')).toEqual([
      '迭代次数',
      '雅可比矩阵求值次数',
      '函数求值次数',
    ]);
    expect(await attr(page, '.race-scrubber', 'aria-label')).toBe('所有方法共用的进度位置');
    expect(await page.$$eval('.race-bar button', (bs) => bs.map((b) => (b as HTMLButtonElement).title))).toEqual([
      '后退一步（←）',
      '播放 / 暂停（空格）',
      '前进一步（→）',
    ]);
    expect(await page.$$eval('.race-table thead th', (ths) => ths.map((th) => th.textContent))).toEqual([
      '方法',
      '状态',
      '迭代次数',
      'f 求值',
      'J 求值',
      '最终误差',
      '当前误差',
    ]);
    expect(await text(page, '.race-batch-run')).toBe('批量运行');

    await toEnglish(page, '.race-table thead th', 'method');
    expect(await attr(page, '.race-bar label:nth-of-type(1) select', 'aria-label')).toBe('Layout');
    expect(await hashQuery(page)).toMatchObject({ chain: 'arm3', target: '1.1,1,0', methods: 'gn,lm' });
    expect(await page.$$eval('.race-table tbody tr', (rs) => rs.map((r) => (r as HTMLElement).dataset.method))).toEqual(
      ['gn', 'lm'],
    );
    expect(problems).toEqual([]);
    await page.close();
  });

  it('#/theta-space: menus, axis pickers and scrubber in Chinese; English keeps chain, target, solver', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await page.goto(`${site.url}?lang=zh#/theta-space?chain=arm2&solver=gn&target=0.9,1.1,0`);
    await page.waitForSelector('.theta-space[data-state=ready]', WAIT);
    expect(await text(page, '.theta-head h2')).toBe('平面机械臂，2 节的 θ 空间：高斯-牛顿法');
    expect(await attr(page, '.theta-controls select', 'aria-label')).toBe('求解器');
    expect(await optionLabels(page, '.theta-controls label:nth-of-type(1) select')).toEqual([
      '列文伯格-马夸尔特法（LM）',
      '高斯-牛顿法',
      '梯度下降',
      '循环坐标下降（CCD）',
    ]);
    expect(await optionLabels(page, '.theta-controls label:nth-of-type(2) select')).toEqual([
      '阻尼（λ 自适应）',
      '信赖域 ‖DΔθ‖ ≤ μ',
    ]);
    expect(await attr(page, '.theta-scrubber', 'aria-label')).toBe('求解过程中的位置');
    expect(await attr(page, '.ts-bar label:nth-of-type(1) select', 'aria-label')).toBe('横轴上的自由度');
    expect(await text(page, '.ts-legend')).toContain('点击：从该姿态开始');

    await toEnglish(page, '.theta-head h2', 'θ-space of Planar arm, 2 links: Gauss–Newton');
    expect(await hashQuery(page)).toMatchObject({ chain: 'arm2', solver: 'gn', target: '0.9,1.1,0' });
    expect(problems).toEqual([]);
    await page.close();
  });

  it('#/basin: menus, cancel button and map labels in Chinese; English keeps chain, target, solvers', async () => {
    const page = await newPage(browser);
    const problems = watchProblems(page);
    await page.goto(`${site.url}?lang=zh#/basin?chain=arm2&target=1,1,0&a=gd&b=lm&res=20`);
    await page.waitForSelector('.basin-side[data-state=ready] + .basin-side[data-state=ready]', WAIT);
    expect(await page.$$eval('.basin-head select', (ss) => ss.map((s) => s.getAttribute('aria-label')))).toEqual([
      '第 1 张图的求解器',
      '第 2 张图的求解器',
    ]);
    expect(await optionLabels(page, '.basin-side:nth-of-type(1) .basin-head select')).toEqual([
      '循环坐标下降（CCD）',
      '梯度下降',
      '高斯-牛顿法',
      '列文伯格-马夸尔特法（LM）',
    ]);
    expect(await attr(page, '.basin-side:nth-of-type(2) canvas', 'aria-label')).toBe(
      '列文伯格-马夸尔特法（LM）：从每个起始姿态出发收敛所需的迭代次数',
    );
    expect(await text(page, '.basin-cancel')).toBe('取消');
    expect(await text(page, '.basin-side:nth-of-type(2) .basin-status')).toMatch(/^[\d.]+ % 收敛/);

    await toEnglish(page, '.basin-cancel', 'Cancel');
    expect(await hashQuery(page)).toMatchObject({ chain: 'arm2', target: '1,1,0', a: 'gd', b: 'lm' });
    expect(await page.$$eval('.basin-head select', (ss) => ss.map((s) => (s as HTMLSelectElement).value))).toEqual([
      'gd',
      'lm',
    ]);
    expect(problems).toEqual([]);
    await page.close();
  });
});
