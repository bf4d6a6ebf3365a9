/**
 * How live values read in narration: numbers to 4 significant digits (or the
 * `| N` given), very small or large ones as a × 10ⁿ, vectors as (x, y, z),
 * matrices row by row; `deg` shows radians as degrees, `angle` and `axis` take a
 * quaternion [x, y, z, w] apart. Text mode is for prose, TeX mode for inside $…$.
 * In inline TeX (`inline`) a vector is a row (x, y, z) and a matrix a small one, so a
 * live value in a sentence does not stretch the line; display maths keeps columns.
 */
import type { LiveRef } from '../lessons/values';
import { isNums } from '../trace/fields';
import { valueWord, yesNo } from './words';

export type FormatMode = 'text' | 'tex';

const MISSING = { text: '—', tex: '\\text{—}' };
const SUPERSCRIPT: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

export function formatNumber(v: number, mode: FormatMode, digits = 4, sci = false): string {
  if (Number.isNaN(v)) return mode === 'tex' ? '\\text{NaN}' : 'NaN';
  if (!Number.isFinite(v)) return (v < 0 ? '−' : '') + (mode === 'tex' ? '\\infty' : '∞');
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (!sci && a >= 1e-3 && a < 1e5) {
    // Integers stay whole; others get `digits` significant digits without trailing zeros.
    const s = Number.isInteger(v) ? String(v) : String(Number(v.toPrecision(digits)));
    return s.replace('-', mode === 'tex' ? '-' : '−');
  }
  const [m, e] = v.toExponential(Math.max(0, digits - 1)).split('e');
  const mant = String(Number(m)).replace('-', mode === 'tex' ? '-' : '−');
  const exp = String(Number(e));
  if (mode === 'tex') return `${mant}\\times10^{${exp}}`;
  return `${mant}×10${[...exp].map((c) => SUPERSCRIPT[c] ?? c).join('')}`;
}

/** The rotation angle of a unit quaternion in degrees, 2 atan2(|v|, w), in [0, 180]. */
function quatAngleDeg(q: readonly number[]): number {
  const s = Math.hypot(q[0], q[1], q[2]);
  const angle = 2 * Math.atan2(s, Math.abs(q[3]));
  return (angle * 180) / Math.PI;
}

/** The unit axis of a quaternion (sign chosen so that w ≥ 0); [0, 0, 0] for no rotation. */
function quatAxis(q: readonly number[]): number[] {
  const s = Math.hypot(q[0], q[1], q[2]);
  if (!(s > 1e-15)) return [0, 0, 0];
  const sign = q[3] < 0 ? -1 : 1;
  return [(sign * q[0]) / s, (sign * q[1]) / s, (sign * q[2]) / s];
}

/** Below this fraction of the largest entry, an entry of a vector or matrix is rounding noise. */
const NOISE = 1e-12;

/** The largest finite |entry| of a vector or matrix (0 when there is none). */
function scaleOf(rows: readonly (readonly number[])[]): number {
  let max = 0;
  for (const r of rows) for (const x of r) if (Number.isFinite(x)) max = Math.max(max, Math.abs(x));
  return max;
}

/**
 * Entries of a vector that are rounding noise next to its largest entry (below 1e-12
 * of it) show as 0: (0, 0, 1), not (−7.3×10⁻¹⁷, 0, 1).
 */
function snapTiny(v: readonly number[], max = scaleOf([v])): number[] {
  return v.map((x) => (Math.abs(x) < NOISE * max ? 0 : x));
}

/** The same for a matrix, against the largest entry of the whole matrix (J's 3.3×10⁻¹⁶ shows as 0). */
function snapTinyMatrix(m: readonly (readonly number[])[]): number[][] {
  const max = scaleOf(m);
  return m.map((r) => snapTiny(r, max));
}

/** `inline`: the value sits in inline maths ($…$), so vectors are rows and matrices small (TeX mode only). */
export function formatValue(
  v: unknown,
  ref: Pick<LiveRef, 'filter' | 'digits'>,
  mode: FormatMode,
  inline = false,
): string {
  const digits = ref.digits ?? 4;
  const num = (x: number, deg = false) =>
    formatNumber(deg ? (x * 180) / Math.PI : x, mode, digits, ref.filter === 'sci') +
    (deg ? (mode === 'tex' ? '^\\circ' : '°') : '');
  if (v === undefined || v === null) return MISSING[mode];
  if (ref.filter === 'angle' || ref.filter === 'axis') {
    if (!isNums(v) || v.length !== 4) return MISSING[mode];
    if (ref.filter === 'angle') return formatNumber(quatAngleDeg(v), mode, digits) + (mode === 'tex' ? '^\\circ' : '°');
    return formatList(
      snapTiny(quatAxis(v)).map((x) => num(x)),
      mode,
      inline,
    );
  }
  const deg = ref.filter === 'deg';
  if (typeof v === 'number') return num(v, deg);
  // Words follow the page's language, inside maths too (KaTeX sets CJK in \\text).
  if (typeof v === 'boolean') return mode === 'tex' ? `\\text{${yesNo(v)}}` : yesNo(v);
  if (typeof v === 'string')
    return mode === 'tex' ? `\\text{${valueWord(v).replace(/[\\{}$&#^_%~]/g, '')}}` : valueWord(v);
  if (isNums(v))
    return formatList(
      snapTiny(v).map((x) => num(x, deg)),
      mode,
      inline,
    );
  if (Array.isArray(v) && v.every(isNums))
    return formatMatrix(
      snapTinyMatrix(v as number[][]).map((row) => row.map((x) => num(x, deg))),
      mode,
      inline,
    );
  return MISSING[mode];
}

function formatList(items: string[], mode: FormatMode, inline: boolean): string {
  const shown = items.length > 8 ? [...items.slice(0, 7), '…'] : items;
  if (mode === 'tex' && inline) return `(${shown.map((s) => (s === '…' ? '\\ldots' : s)).join(', ')})`;
  if (mode === 'tex')
    return `\\begin{pmatrix}${shown.map((s) => (s === '…' ? '\\vdots' : s)).join('\\\\')}\\end{pmatrix}`;
  return `(${shown.join(', ')})`;
}

function formatMatrix(rows: string[][], mode: FormatMode, inline: boolean): string {
  if (mode === 'tex' && inline)
    return `\\left[\\begin{smallmatrix}${rows.map((r) => r.join('&')).join('\\\\')}\\end{smallmatrix}\\right]`;
  if (mode === 'tex') return `\\begin{bmatrix}${rows.map((r) => r.join('&')).join('\\\\')}\\end{bmatrix}`;
  return `[${rows.map((r) => r.join(', ')).join('; ')}]`;
}
