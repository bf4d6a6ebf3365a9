/**
 * Whom an embed obeys and tells: the one origin named by `parent=` in its link
 * (`#/lesson/ccd/2?embed&parent=https://slides.example.org`), or else its own origin.
 * Messages from any other origin are ignored, and reports are posted with that origin
 * as the target, never '*', so a page elsewhere that frames a lesson can neither drive
 * it nor read its state.
 *
 * One parent, not a list: an iframe has one parent window, and the reports it posts
 * unasked (ready, each step change) name one target origin; a list would mean one post
 * per origin, all but one refused by the browser. A deck shown from two hosts gives
 * each copy its own link. `parent=*` is refused for the same reason replies never go to '*'.
 */

export interface EmbedTrust {
  /** The origin the link names, normalised ("https://slides.example.org"); null: the embed's own origin. */
  readonly parent: string | null;
  /** Why `parent=` was not used, when it was given but is not an origin. */
  readonly problem: string | null;
}

const EXPECTED = 'expected an origin such as https://slides.example.org (scheme://host[:port], no path)';

/** The normalised origin `raw` names, or why it names none. A lone trailing "/" is allowed. */
export function parseOrigin(raw: string): { readonly origin: string } | { readonly problem: string } {
  const problem = { problem: `parent: ${EXPECTED}, got "${raw}"` };
  if (!/^https?:\/\/[^/?#@\\\s]+\/?$/i.test(raw)) return problem;
  let url: URL;
  try {
    url = new URL(raw);
  } catch {
    return problem;
  }
  return url.pathname === '/' && !url.search && !url.hash ? { origin: url.origin } : problem;
}

/**
 * Every `parent=` of the link: the hash's own when its query has any (the hash's query wins
 * over the page's, as in route.ts), else the page's. Kept apart from parseRoute's merged
 * query, which holds one value a key, so that a repeated parent= is seen and refused.
 */
export function parentQuery(hash: string, search: string): URLSearchParams {
  const h = hash.replace(/^#/, '');
  const q = h.indexOf('?');
  const fromHash = q < 0 ? [] : new URLSearchParams(h.slice(q + 1)).getAll('parent');
  const values = fromHash.length > 0 ? fromHash : new URLSearchParams(search).getAll('parent');
  return new URLSearchParams(values.map((v) => ['parent', v]));
}

/** The trust an embed's link asks for: `parent` from its query, when it is an origin. */
export function readEmbedTrust(query: URLSearchParams): EmbedTrust {
  const all = query.getAll('parent');
  if (all.length === 0) return { parent: null, problem: null };
  // Two parents would mean the last one silently wins: refused, as a bad one is, so the link gets fixed.
  if (all.length > 1) {
    const given = all.map((p) => `"${p}"`).join(', ');
    return { parent: null, problem: `parent: given ${all.length} times (${given}): give one origin` };
  }
  const raw = all[0];
  const parsed = parseOrigin(raw.trim());
  return 'origin' in parsed ? { parent: parsed.origin, problem: null } : { parent: null, problem: parsed.problem };
}

/** The origin whose messages the embed obeys; null when none may (a page with an opaque origin, such as file:). */
export function trustedOrigin(trust: EmbedTrust, own: string): string | null {
  if (trust.parent) return trust.parent;
  return own === 'null' ? null : own;
}

/**
 * A hash of the embed with its `parent=` kept, so that the link the embed rewrites on
 * each step still names whom it trusts when the frame reloads.
 */
export function withParent(hash: string, trust: EmbedTrust): string {
  if (!trust.parent) return hash;
  // ':' and '/' are legal in a query value and keep the origin readable in a slide's source.
  const value = encodeURIComponent(trust.parent).replace(/%3A/gi, ':').replace(/%2F/gi, '/');
  return `${hash}${hash.includes('?') ? '&' : '?'}parent=${value}`;
}
