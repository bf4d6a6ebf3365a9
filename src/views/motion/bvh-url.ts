/**
 * Why a `?bvh=` URL cannot be opened, in words that name the cause: a scheme the page
 * cannot fetch, a port browsers block, an https page asking for http, an HTTP status,
 * a host that does not allow cross-origin reads (CORS), or no server at all.
 *
 * `refuseBvhUrl` and `describeHttpStatus` are pure (tested in Node); `fetchBvh` runs
 * the fetch with a fetch function passed in, so its reasoning is tested with fakes. The words
 * are the page's language (the motion area's url messages).
 */
import { t } from '../../i18n';

/**
 * The Fetch standard's bad ports (fetch.spec.whatwg.org, "port blocking"): ports of
 * mail, ssh, IRC and similar services, which every browser refuses to fetch http(s)
 * from. The fetch fails with a bare TypeError ("Failed to fetch"), the same one a CORS
 * refusal gives, so the page must recognise the port before it asks.
 */
export const BAD_PORTS: ReadonlySet<number> = new Set([
  0, 1, 7, 9, 11, 13, 15, 17, 19, 20, 21, 22, 23, 25, 37, 42, 43, 53, 69, 77, 79, 87, 95, 101, 102, 103, 104, 109, 110,
  111, 113, 115, 117, 119, 123, 135, 137, 139, 143, 161, 179, 389, 427, 465, 512, 513, 514, 515, 526, 530, 531, 532,
  540, 548, 554, 556, 563, 587, 601, 636, 989, 990, 993, 995, 1719, 1720, 1723, 2049, 3659, 4045, 4190, 5060, 5061,
  6000, 6566, 6665, 6666, 6667, 6668, 6669, 6679, 6697, 10080,
]);

/**
 * Why the page will not fetch `raw` (resolved against `page`, the page's own URL), or
 * null when it may try. Only http(s) is fetched: a relative path resolves to the page's
 * own scheme. data: is refused too although fetch could read it: a link should name a
 * file on a host, and the page's Content-Security-Policy lets it connect to http(s) only.
 */
export function refuseBvhUrl(raw: string, page: string): string | null {
  const w = t().motion.url;
  let url: URL;
  try {
    url = new URL(raw, page);
  } catch {
    return w.notUrl(raw, w.takes);
  }
  const scheme = url.protocol;
  if (scheme === 'file:') return w.file;
  if (scheme === 'blob:') return w.blob;
  if (scheme === 'javascript:') return w.javascript(w.takes);
  if (scheme === 'data:') return w.data(w.takes);
  if (scheme !== 'http:' && scheme !== 'https:') return w.scheme(scheme, w.takes);
  if (url.username || url.password) return w.credentials;
  // URL leaves the port empty when it is the scheme's default (80, 443), which is never a bad port.
  if (url.port !== '' && BAD_PORTS.has(Number(url.port))) return w.badPort(url.port);
  if (url.protocol === 'http:' && new URL(page).protocol === 'https:' && !isLoopback(url.hostname)) return w.mixed;
  return null;
}

/** Hosts a browser treats as potentially trustworthy over http (no mixed-content block). */
function isLoopback(host: string): boolean {
  return host === 'localhost' || host.endsWith('.localhost') || host === '[::1]' || /^127\.\d+\.\d+\.\d+$/.test(host);
}

/** "HTTP 404 Not Found: no file at this address" (HTTP/2 has no status text: the reason stands alone). */
export function describeHttpStatus(status: number, statusText: string): string {
  const w = t().motion.url;
  const head = `HTTP ${status}${statusText ? ` ${statusText}` : ''}`;
  const reason = w.reasons[status] ?? (status >= 500 ? w.serverFailed : status >= 400 ? w.serverRefused : '');
  return reason ? w.answeredBecause(head, reason) : w.answered(head);
}

export type FetchBvhResult =
  { readonly ok: true; readonly response: Response } | { readonly ok: false; readonly message: string };

/**
 * Fetches `raw` for reading, or says why it cannot. A cross-origin fetch that the host
 * does not allow (no Access-Control-Allow-Origin) and one that reaches no server (refused
 * connection, unknown name, host down) fail alike, with a TypeError that by design tells
 * the page nothing more. A second request with mode 'no-cors' tells them apart: it does not
 * need the host's permission, so it resolves, with an opaque response whose status and
 * body stay hidden, exactly when a server answered; when it rejects too, nothing answered.
 * The probe reads nothing the page may not read (an opaque response has no body), and it
 * is a plain GET of the same URL, as the first request was. A same-origin failure is never
 * CORS, so it needs no probe. What the probe cannot see: a server that answers the probe
 * but drops the first request would be reported as CORS; that needs two different answers
 * to the same GET within moments, which a file host does not give.
 */
export async function fetchBvh(raw: string, page: string, fetcher: typeof fetch = fetch): Promise<FetchBvhResult> {
  const refused = refuseBvhUrl(raw, page);
  if (refused) return { ok: false, message: refused };
  const url = new URL(raw, page);
  let response: Response;
  try {
    response = await fetcher(url.href);
  } catch (err) {
    const detail = err instanceof Error && err.message ? ` (${err.message})` : '';
    const host = url.host;
    const w = t().motion.url;
    const unreachable = w.unreachable(host, detail);
    if (url.origin === new URL(page).origin) return { ok: false, message: unreachable };
    const answered = await fetcher(url.href, { mode: 'no-cors', cache: 'no-store' }).then(
      (r) => r.type === 'opaque',
      () => false,
    );
    return {
      ok: false,
      message: answered ? w.cors(host) : unreachable,
    };
  }
  if (!response.ok) return { ok: false, message: describeHttpStatus(response.status, response.statusText) };
  return { ok: true, response };
}
