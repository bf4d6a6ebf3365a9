/**
 * `#/motion?bvh=URL` failures in Chromium, each named by its cause in the view's error
 * banner: a 404, a host without CORS, a port where nothing listens, a port browsers block,
 * and the schemes a link cannot fetch (javascript:, file:, data:, blob:).
 */
import { createServer, type Server } from 'node:http';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser } from 'playwright-core';
import { launch, newPage, serveDist, type Site } from './helpers';

interface Host {
  readonly url: string;
  readonly port: number;
  close(): Promise<void>;
}

/** A server on a free port of 127.0.0.1 that answers every request with `status` (and CORS if asked). */
function serveStatus(status: number, cors: boolean): Promise<Host> {
  const server: Server = createServer((_req, res) => {
    const headers: Record<string, string> = { 'content-type': 'text/plain', 'cache-control': 'no-store' };
    if (cors) headers['access-control-allow-origin'] = '*';
    res.writeHead(status, headers).end(status === 200 ? 'HIERARCHY\nROOT Hips\n' : 'not found');
  });
  return new Promise((ok) =>
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as { port: number };
      ok({ url: `http://127.0.0.1:${port}/`, port, close: () => new Promise((done) => server.close(() => done())) });
    }),
  );
}

describe('motion view, ?bvh= errors', () => {
  let site: Site;
  let browser: Browser;
  let missing: Host;
  let noCors: Host;
  let closedPort: number;

  beforeAll(async () => {
    [site, browser, missing, noCors] = await Promise.all([
      serveDist(),
      launch(),
      serveStatus(404, true),
      serveStatus(200, false),
    ]);
    // A port that was free a moment ago: nothing listens there now.
    const gone = await serveStatus(200, true);
    closedPort = gone.port;
    await gone.close();
  });

  afterAll(async () => {
    await browser?.close();
    await Promise.all([site?.close(), missing?.close(), noCors?.close()]);
  });

  /** Opens `#/motion?bvh=<url>` and returns the error banner's text once it shows. */
  async function bannerFor(bvh: string, screenshot?: string): Promise<string> {
    const page = await newPage(browser, { width: 1100, height: 720 });
    await page.goto(`${site.url}#/motion?bvh=${encodeURIComponent(bvh)}`);
    const banner = page.locator('.motion-error-text');
    await banner.waitFor();
    const text = (await banner.textContent()) ?? '';
    if (screenshot) await page.screenshot({ path: screenshot });
    await page.close();
    return text;
  }

  it('names a 404 by its HTTP status', async () => {
    expect(await bannerFor(`${missing.url}walk.bvh`)).toBe(
      'walk.bvh: the server answered HTTP 404 Not Found: no file at this address',
    );
  });

  it('blames CORS only on a host that answered without allowing the read', async () => {
    const text = await bannerFor(`${noCors.url}walk.bvh`, 'test-results/bvh-url-cors.png');
    expect(text).toMatch(/^walk\.bvh: 127\.0\.0\.1:\d+ answered but does not let other sites read the file/);
    expect(text).toMatch(/CORS/);
  });

  it('reports a port where no server listens as unreachable, not as CORS', async () => {
    const text = await bannerFor(`http://127.0.0.1:${closedPort}/walk.bvh`);
    expect(text).toMatch(new RegExp(`^walk\\.bvh: no server answered at 127\\.0\\.0\\.1:${closedPort}`));
    expect(text).not.toMatch(/CORS/);
  });

  it('names a port that browsers block before fetching from it', async () => {
    expect(await bannerFor('http://127.0.0.1:6000/walk.bvh')).toMatch(
      /^walk\.bvh: browsers refuse to fetch from port 6000/,
    );
  });

  it('names the scheme of javascript:, file:, data: and blob: URLs', async () => {
    expect(await bannerFor('javascript:alert(1)')).toMatch(
      /: a javascript: URL is not a file: \?bvh= takes an http\(s\)/,
    );
    expect(await bannerFor('file:///tmp/walk.bvh')).toMatch(/^walk\.bvh: a web page may not read file: URLs/);
    expect(await bannerFor('data:text/plain,HIERARCHY')).toMatch(/: a data: URL is not accepted/);
    expect(await bannerFor(`blob:${new URL(site.url).origin}/1b2c`)).toMatch(/: a blob: URL belongs to the page/);
  });
});
