/**
 * The page around an embed, as a slide deck would be: it frames `?src=` and records
 * every message it receives (window.got: [{ origin, data }]). Served by its own server on
 * another port of 127.0.0.1, so it is another origin than the site, or returned by
 * hostPageHtml() for a playwright route on the site's own origin.
 */
import { createServer, type Server } from 'node:http';

export interface HostServer {
  readonly origin: string;
  pageFor(src: string): string;
  close(): Promise<void>;
}

export function hostPageHtml(): string {
  return `<!doctype html><meta charset="utf-8"><title>Deck</title>
<script>
  window.got = [];
  addEventListener('message', (e) => got.push({ origin: e.origin, data: e.data }));
  addEventListener('DOMContentLoaded', () => {
    const f = document.createElement('iframe');
    Object.assign(f, { width: 800, height: 500, title: 'Kinelab' });
    f.src = new URLSearchParams(location.search).get('src');
    document.body.append(f);
  });
</script>`;
}

export function serveHostPage(): Promise<HostServer> {
  const server: Server = createServer((_req, res) => {
    res.writeHead(200, { 'content-type': 'text/html; charset=utf-8', 'cache-control': 'no-store' }).end(hostPageHtml());
  });
  return new Promise((ok) =>
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as { port: number };
      const origin = `http://127.0.0.1:${port}`;
      ok({
        origin,
        pageFor: (src) => `${origin}/deck.html?src=${encodeURIComponent(src)}`,
        close: () => new Promise((done) => server.close(() => done())),
      });
    }),
  );
}
