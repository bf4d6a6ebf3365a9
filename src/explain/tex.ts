/**
 * Numbers and matrices as TeX for the formula panel. Pure string building, so it is
 * tested without a browser. Colours are KaTeX's \color{#rrggbb}, which needs no
 * `trust` option.
 */

/** A number with `digits` significant digits; tiny and huge values in ×10ⁿ form; never "NaN". */
export function texNumber(x: number, digits = 3): string {
  if (Number.isNaN(x)) return '\\text{--}';
  if (!Number.isFinite(x)) return x > 0 ? '\\infty' : '-\\infty';
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e-3 && a < 1e5) {
    // Fixed notation with `digits` significant digits, trailing zeros kept short.
    const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(a)));
    let s = x.toFixed(Math.min(decimals, 8));
    if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
    return s === '-0' ? '0' : s;
  }
  const [m, e] = x.toExponential(digits - 1).split('e');
  return `${m.replace(/\.?0+$/, '')}\\times 10^{${Number(e)}}`;
}

/** Plain-text number for tables and labels, same rules as texNumber. */
export function textNumber(x: number, digits = 3): string {
  return texNumber(x, digits)
    .replace('\\times 10^{', 'e')
    .replace(/}$/, '')
    .replace('\\text{--}', '–')
    .replace('\\infty', '∞');
}

export const colored = (color: string, tex: string): string => `{\\color{${color}}${tex}}`;

/**
 * A column vector \begin{bmatrix}…\end{bmatrix}. More than `maxRows` entries are
 * elided in the middle with \vdots, so a 20-DOF Δθ still fits the panel.
 */
export function texVector(v: ArrayLike<number>, digits = 3, maxRows = 8): string {
  const rows = elide(Array.from(v), maxRows).map((x) => (x === null ? '\\vdots' : texNumber(x, digits)));
  return `\\begin{bmatrix}${rows.join('\\\\')}\\end{bmatrix}`;
}

/** A row-major m×n matrix, columns elided past `maxCols` and rows past `maxRows`. */
export function texMatrix(
  a: ArrayLike<number>,
  m: number,
  n: number,
  digits = 3,
  maxCols = 6,
  maxRows = 6,
  columnColor?: (k: number) => string | null,
): string {
  const rowIdx = elide(
    Array.from({ length: m }, (_, i) => i),
    maxRows,
  );
  const colIdx = elide(
    Array.from({ length: n }, (_, k) => k),
    maxCols,
  );
  const lines = rowIdx.map((i) =>
    colIdx
      .map((k) => {
        if (i === null) return k === null ? '\\ddots' : '\\vdots';
        if (k === null) return '\\cdots';
        const s = texNumber(a[i * n + k], digits);
        const c = columnColor?.(k);
        return c ? colored(c, s) : s;
      })
      .join('&'),
  );
  return `\\begin{bmatrix}${lines.join('\\\\')}\\end{bmatrix}`;
}

/** Keeps the first and last entries of a long list with a null marking the gap. */
function elide<T>(list: T[], max: number): (T | null)[] {
  if (list.length <= max) return list;
  const head = Math.ceil((max - 1) / 2),
    tail = Math.floor((max - 1) / 2);
  return [...list.slice(0, head), null, ...list.slice(list.length - tail)];
}

/** One row of a formula panel: TeX, or a line of text. */
export interface FormulaRow {
  /** TeX source; rendered in display style. */
  readonly tex?: string;
  /** Or a line of plain text (a caption above the formulas). */
  readonly text?: string;
  /** Plain text as a quiet hint rather than a caption. */
  readonly hint?: boolean;
  /** A stable key so the test suite and lessons can find a row ("update", "rho"). */
  readonly key?: string;
}
