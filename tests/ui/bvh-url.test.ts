import { describe, expect, it } from 'vitest';
import { BAD_PORTS, describeHttpStatus, fetchBvh, refuseBvhUrl } from '../../src/views/motion/bvh-url';

const PAGE = 'https://kinelab.example/sub/index.html#/motion';
const LOCAL_PAGE = 'http://127.0.0.1:4173/sub/';

describe('refuseBvhUrl', () => {
  it('does accept http(s) URLs and paths relative to the page', () => {
    expect(refuseBvhUrl('https://data.example/walk.bvh', PAGE)).toBeNull();
    expect(refuseBvhUrl('walk.bvh', PAGE)).toBeNull();
    expect(refuseBvhUrl('/files/walk.bvh', PAGE)).toBeNull();
    expect(refuseBvhUrl('http://127.0.0.1:8080/walk.bvh', LOCAL_PAGE)).toBeNull();
  });

  it('does name the scheme of javascript:, file:, data:, blob: and other URLs', () => {
    expect(refuseBvhUrl('javascript:alert(1)', PAGE)).toMatch(/^a javascript: URL is not a file/);
    expect(refuseBvhUrl('file:///home/me/walk.bvh', PAGE)).toMatch(/may not read file: URLs.*Open BVH file/);
    expect(refuseBvhUrl('data:text/plain,HIERARCHY', PAGE)).toMatch(/^a data: URL is not accepted/);
    expect(refuseBvhUrl('blob:https://kinelab.example/5f1c', PAGE)).toMatch(/^a blob: URL belongs to the page/);
    expect(refuseBvhUrl('ftp://files.example/walk.bvh', PAGE)).toMatch(/^the ftp: scheme is not supported/);
  });

  it("does refuse the Fetch standard's bad ports before any request, and only those", () => {
    expect(refuseBvhUrl('http://127.0.0.1:6000/walk.bvh', LOCAL_PAGE)).toMatch(/refuse to fetch from port 6000/);
    expect(refuseBvhUrl('https://data.example:22/walk.bvh', PAGE)).toMatch(/port 22/);
    expect(refuseBvhUrl('https://data.example:8443/walk.bvh', PAGE)).toBeNull();
    // The default port is written out, and URL drops it: never a bad port.
    expect(refuseBvhUrl('https://data.example:443/walk.bvh', PAGE)).toBeNull();
    expect(BAD_PORTS.has(10080)).toBe(true);
    expect(BAD_PORTS.has(8080)).toBe(false);
  });

  it('does refuse credentials, mixed content and text that is no URL', () => {
    expect(refuseBvhUrl('https://me:pw@data.example/walk.bvh', PAGE)).toMatch(/user name or password/);
    expect(refuseBvhUrl('http://data.example/walk.bvh', PAGE)).toMatch(/mixed content/);
    expect(refuseBvhUrl('http://localhost:8000/walk.bvh', PAGE)).toBeNull();
    expect(refuseBvhUrl('http://[::1', PAGE)).toMatch(/is not a URL/);
  });
});

describe('describeHttpStatus', () => {
  it('does give the status, its text and what it means', () => {
    expect(describeHttpStatus(404, 'Not Found')).toBe(
      'the server answered HTTP 404 Not Found: no file at this address',
    );
    expect(describeHttpStatus(403, '')).toBe('the server answered HTTP 403: the server refuses access');
    expect(describeHttpStatus(418, "I'm a teapot")).toMatch(/HTTP 418 I'm a teapot: the server refused the request$/);
    expect(describeHttpStatus(599, '')).toMatch(/the server failed$/);
  });
});

/** A fetch stand-in: `cors` answers the normal request, `probe` the no-cors one; null = a TypeError. */
function fakeFetch(cors: Response | null, probe: { type: ResponseType } | null) {
  const calls: { url: string; mode?: RequestMode }[] = [];
  const fn = (async (input: RequestInfo | URL, init?: RequestInit) => {
    calls.push({ url: String(input), mode: init?.mode });
    const answer = init?.mode === 'no-cors' ? probe : cors;
    if (!answer) throw new TypeError('Failed to fetch');
    return answer;
  }) as typeof fetch;
  return { fn, calls };
}

describe('fetchBvh', () => {
  it('does return the response of a file that loads', async () => {
    const { fn, calls } = fakeFetch(new Response('HIERARCHY', { status: 200 }), null);
    const r = await fetchBvh('walk.bvh', PAGE, fn);
    expect(r.ok).toBe(true);
    expect(calls).toEqual([{ url: 'https://kinelab.example/sub/walk.bvh', mode: undefined }]);
  });

  it('does blame CORS only when a no-cors probe shows that the server answered', async () => {
    const { fn, calls } = fakeFetch(null, { type: 'opaque' });
    const r = await fetchBvh('https://data.example/walk.bvh', PAGE, fn);
    const cors = /^data\.example answered but does not let other sites read.*CORS/;
    expect(r).toEqual({ ok: false, message: expect.stringMatching(cors) });
    expect(calls.map((c) => c.mode)).toEqual([undefined, 'no-cors']);
  });

  it('does report a network failure when the probe reaches no server either', async () => {
    const { fn } = fakeFetch(null, null);
    const r = await fetchBvh('https://down.example:8443/walk.bvh', PAGE, fn);
    const unreachable = /^no server answered at down\.example:8443 \(Failed to fetch\)/;
    expect(r).toEqual({ ok: false, message: expect.stringMatching(unreachable) });
    expect(r.ok || r.message).not.toMatch(/CORS/);
  });

  it('does not probe a same-origin failure, which is never CORS', async () => {
    const { fn, calls } = fakeFetch(null, { type: 'opaque' });
    const r = await fetchBvh('walk.bvh', PAGE, fn);
    expect(r.ok || r.message).toMatch(/^no server answered at kinelab\.example/);
    expect(calls).toHaveLength(1);
  });

  it('does give the HTTP status of an answer that is not a file, and fetches nothing for a refused URL', async () => {
    const { fn, calls } = fakeFetch(new Response('nope', { status: 404, statusText: 'Not Found' }), null);
    expect(await fetchBvh('walk.bvh', PAGE, fn)).toEqual({ ok: false, message: describeHttpStatus(404, 'Not Found') });
    expect(await fetchBvh('javascript:alert(1)', PAGE, fn)).toEqual({
      ok: false,
      message: expect.stringMatching(/javascript:/),
    });
    expect(calls).toHaveLength(1);
  });
});
