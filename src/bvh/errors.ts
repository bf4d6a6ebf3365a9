/**
 * The one error a BVH reader throws. It carries the 1-based line and column of the
 * place where the file stops making sense, and a message that says what was expected
 * there and what was found, e.g.
 *   line 125, column 1: frame 6 has 56 values, expected 57
 */
export class BvhParseError extends Error {
  override name = 'BvhParseError';
  /** The message without the "line L, column C: " prefix. */
  readonly reason: string;
  constructor(
    reason: string,
    readonly line: number,
    readonly column: number,
  ) {
    super(`line ${line}, column ${column}: ${reason}`);
    this.reason = reason;
  }
}

/** A token quoted for an error message: JSON-escaped (so control bytes show) and cut short. */
export function quoteToken(token: string): string {
  const cut = token.length > 24 ? token.slice(0, 24) : token;
  const quoted = JSON.stringify(cut);
  return token.length > 24 ? `${quoted.slice(0, -1)}…"` : quoted;
}
