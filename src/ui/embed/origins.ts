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

/** The trust an embed's link asks for: `parent` from its query, when it is an origin. */
export function readEmbedTrust(query: URLSearchParams): EmbedTrust {
  const raw = query.get('parent');
  if (raw === null) return { parent: null, problem: null };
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
