/**
 * The narration sanitiser in a real DOM. DOMPurify needs one and the unit tests run
 * in Node without jsdom, so this test bundles src/ui/lesson/narration.ts and runs it
 * in headless Chromium (Debian's /usr/bin/chromium; skipped, and says so, without it).
 * It checks the DOM a hostile lesson produces, and that the page neither runs its
 * script nor requests anything from the network.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { existsSync } from 'node:fs';
import { build } from 'esbuild';
import { chromium, type Browser, type Page } from 'playwright-core';

const CHROMIUM = '/usr/bin/chromium';
const ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
const haveChromium = existsSync(CHROMIUM);

const HOSTILE = [
  '<script>window.__pwned = 1</script>',
  '<img src=x onerror="window.__pwned = 2">',
  '<iframe src="https://evil.example/"></iframe>',
  '[a](javascript:window.__pwned=3)',
  '[b](data:text/html;base64,PHNjcmlwdD5hbGVydCgxKTwvc2NyaXB0Pg==)',
  '![c](https://evil.example/track.png)',
  '![d](//evil.example/track.png)',
  '$\\href{javascript:window.__pwned=4}{e}$',
  '$\\includegraphics{https://evil.example/f.png}$',
  '$\\htmlStyle{background:url(https://evil.example/g)}{g}$',
  '<svg onload="window.__pwned=5"></svg>',
  '<style>@import url(https://evil.example/h.css)</style>',
  '{{ <img src=x onerror=window.__pwned=6> }}',
  '$\\lambda = {{ lambda }}$ and {{ error }}',
].join('\n\n');

describe.skipIf(!haveChromium)('renderNarration in Chromium', () => {
  let browser: Browser;
  let page: Page;
  const requests: string[] = [];

  beforeAll(async () => {
    const bundle = await build({
      stdin: { contents: "export * from './src/ui/lesson/narration';", resolveDir: process.cwd(), loader: 'ts' },
      bundle: true,
      format: 'iife',
      globalName: 'narration',
      write: false,
      platform: 'browser',
      logLevel: 'error',
    });
    browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS, headless: true });
    page = await browser.newPage();
    page.on('request', (r) => {
      if (!r.url().startsWith('data:') && r.url() !== 'about:blank') requests.push(r.url());
    });
    await page.setContent('<!doctype html><html><body><div id="n"></div></body></html>');
    await page.addScriptTag({ content: bundle.outputFiles[0].text });
  }, 60_000);

  afterAll(async () => {
    await browser?.close();
  });

  it('renders hostile narration with no script, handler, remote URL or url() style, and runs nothing', async () => {
    const report = await page.evaluate(async (md) => {
      const w = window as unknown as { narration: typeof import('../../src/ui/lesson/narration'); __pwned?: number };
      const el = document.getElementById('n')!;
      const view = w.narration.mountNarration(el, md);
      view.update((ref) => (({ lambda: 0.25, error: 1e-7 }) as Record<string, number>)[String(ref.path[0])]);
      await new Promise((r) => setTimeout(r, 200));
      const all = Array.from(el.querySelectorAll('*'));
      return {
        pwned: w.__pwned ?? null,
        tags: [...new Set(all.map((e) => e.tagName.toLowerCase()))],
        handlers: all.flatMap((e) =>
          Array.from(e.attributes)
            .filter((a) => a.name.startsWith('on'))
            .map((a) => a.name),
        ),
        urls: all.flatMap((e) =>
          ['href', 'src', 'xlink:href'].map((a) => e.getAttribute(a)).filter((v): v is string => v !== null),
        ),
        styles: all.map((e) => e.getAttribute('style') ?? '').filter((s) => /url\(/i.test(s)),
        live: Array.from(el.querySelectorAll('[data-live]')).map((e) => e.textContent),
        liveMath: el.querySelector('.kl-live-math annotation')?.textContent ?? null,
      };
    }, HOSTILE);
    expect(report.pwned).toBeNull();
    for (const t of ['script', 'iframe', 'style', 'object', 'embed', 'img', 'foreignobject'])
      expect(report.tags).not.toContain(t);
    expect(report.handlers).toEqual([]);
    for (const u of report.urls) expect(u).not.toMatch(/^(javascript|data|vbscript):|^(https?:)?\/\/evil/i);
    expect(report.styles).toEqual([]);
    expect(report.live).toEqual(['1×10⁻⁷']);
    expect(report.liveMath).toBe('\\lambda = 0.25');
    expect(requests).toEqual([]);
  });

  it('strips what DOMPurify must catch even if the Markdown stage let it through', async () => {
    const out = await page.evaluate(() => {
      const w = window as unknown as { narration: typeof import('../../src/ui/lesson/narration') };
      return w.narration.sanitizeNarrationHtml(
        '<img src="https://evil.example/a.png" onerror="x()"><img src="img/ok.png"><a href="javascript:x()">j</a>' +
          '<a href="https://ok.example/" target="_blank">k</a><span style="background:url(https://evil.example/b)">s</span>' +
          '<span style="height:1.2em">t</span><script>x()</script><iframe src="https://evil.example"></iframe>',
      );
    });
    expect(out).toBe(
      '<img><img src="img/ok.png"><a>j</a><a href="https://ok.example/" target="_blank" rel="noopener noreferrer">k</a>' +
        '<span>s</span><span style="height:1.2em">t</span>',
    );
  });
});

describe.skipIf(haveChromium)('renderNarration in Chromium (skipped)', () => {
  it('needs /usr/bin/chromium (apt-get install -y chromium) to test the sanitiser in a real DOM', () => {
    expect(haveChromium).toBe(false);
  });
});
