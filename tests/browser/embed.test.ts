/**
 * Embed mode in an iframe, as a slide deck would use it: one figure and a one-line
 * bar, no top bar, and the postMessage API (goto by number or id, play, pause, get)
 * answering and reporting each step change to the page around it.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Frame, Page } from 'playwright-core';
import { launch, watchProblems, type Site } from './helpers';
// @ts-expect-error: a plain .mjs script without types
import { serve } from '../../scripts/serve.mjs';

let site: Site;
let browser: Browser;
let page: Page;
let frame: Frame;

interface Message { type: string; step?: number; id?: string | null; count?: number; playing?: boolean; t?: number; message?: string; lesson?: string }

const messages = () => page.evaluate(() => (window as unknown as { got: unknown[] }).got) as Promise<Message[]>;
const send = (m: unknown) => page.evaluate((msg) => (document.querySelector('iframe') as HTMLIFrameElement).contentWindow!.postMessage(msg, '*'), m);
/** The newest message of a type, once it satisfies `ok`. */
async function received(type: string, ok: (m: Message) => boolean = () => true): Promise<Message> {
  let found: Message | undefined;
  await expect.poll(async () => {
    found = (await messages()).filter((m) => m.type === type).reverse().find(ok);
    return !!found;
  }, { timeout: 15_000 }).toBe(true);
  return found!;
}

beforeAll(async () => {
  [site, browser] = await Promise.all([serve({ dir: process.env.KINELAB_DIST ?? 'dist', base: '/sub/kinelab/', port: 0 }) as Promise<Site>, launch()]);
  page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
  // The host page listens before the frame loads, like a slide deck's script.
  await page.setContent(`<!doctype html><script>window.got = []; addEventListener('message', (e) => got.push(e.data));</script>
    <iframe src="${site.url}#/lesson/ccd/2?embed" width="800" height="500" title="Kinelab"></iframe>`);
  frame = page.frames().find((f) => f !== page.mainFrame())!;
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
});

describe('embed mode', () => {
  it('reports ready with its state, shows one figure without the top bar or narration', async () => {
    const problems = watchProblems(page);
    const ready = await received('kinelab:ready');
    expect(ready).toMatchObject({ lesson: 'ccd', step: 2, id: 'first-joint', count: 10, playing: false, t: 1 });
    expect(await frame.locator('.topbar').isHidden()).toBe(true);
    expect(await frame.locator('.lv-text').isHidden()).toBe(true);
    expect(await frame.locator('.viewport-canvas').isVisible()).toBe(true);
    expect(await frame.locator('.lv-open').getAttribute('href')).toMatch(/#\/lesson\/ccd\/2$/);
    expect(problems.filter((p) => !p.includes('GPU stall'))).toEqual([]);
  });

  it('goes to a step by number and by id, and reports each step change', async () => {
    await send({ type: 'kinelab:goto', step: 4 });
    expect(await received('kinelab:step', (m) => m.step === 4)).toMatchObject({ lesson: 'ccd', id: 'first-sweep' });
    await send({ type: 'kinelab:goto', step: 'second-joint' });
    expect((await received('kinelab:step', (m) => m.step === 3)).id).toBe('second-joint');
    await send({ type: 'kinelab:goto', step: 3, t: 0 });
    await send({ type: 'kinelab:get' });
    expect((await received('kinelab:state', (m) => m.t === 0)).step).toBe(3);
  });

  it('plays and pauses the trace on request, and says what it cannot do', async () => {
    await send({ type: 'kinelab:play' });
    await received('kinelab:state', (m) => m.playing === true);
    await page.waitForTimeout(700);
    await send({ type: 'kinelab:pause' });
    const paused = await received('kinelab:state', (m) => m.playing === false && (m.t ?? 0) > 0);
    expect(paused.t).toBeGreaterThan(0);
    await send({ type: 'kinelab:goto', step: 99 });
    expect((await received('kinelab:error')).message).toMatch(/no step 99 in ccd \(it has 10 steps\)/);
    await send({ type: 'kinelab:jump' });
    expect((await received('kinelab:error', (m) => /unknown request/.test(m.message ?? ''))).message).toMatch(/kinelab:jump/);
  });

  it('shows the θ-space panel as its one figure with embed=theta-space', async () => {
    await page.evaluate((src) => { (document.querySelector('iframe') as HTMLIFrameElement).src = src; }, `${site.url}#/lesson/gradient-descent/2?embed=theta-space`);
    await expect.poll(async () => {
      const f = page.frames().find((x) => x !== page.mainFrame())!;
      return f.locator('.theta-space[data-state="ready"]').count().catch(() => 0);
    }, { timeout: 20_000 }).toBe(1);
    const f = page.frames().find((x) => x !== page.mainFrame())!;
    expect(await f.locator('.lv-stage').isHidden()).toBe(true);
  }, 40_000);
});
