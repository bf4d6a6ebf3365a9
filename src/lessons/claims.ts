/**
 * Literal numbers in narration that read as claims about an outcome, so that
 * `lesson check` can ask for each one to be a live value, backed by the step's
 * `expect`, or marked as not a claim with `{{ !3 }}` (values.ts shows it as written).
 *
 * What counts (lessons/README.md states it for authors):
 *  - in prose, every number except one that is part of a name (l_1, θ2, 3D, GAMES-105,
 *    2nd, f(3)), a compound adjective (2-link, 3-DOF), a label (step 3, frames 0 and 18,
 *    lecture 3, equation 7, joint 2, …), a year (1900–2099 in parentheses or after
 *    "in"/"since" or a capitalised name) or a list marker;
 *  - in maths, a formula that is only a number ($1.0$, $124°$, $10^{-8}$), and the
 *    number right after ≈ (\approx, \sim): an approximate value is a computed result;
 *    exact relations, indices and sub- or superscripts are the formula's own business.
 * Code spans, fenced code, live values and link targets are never read.
 *
 * A number that restates one of the step's settings (settingNumbers) is not a claim.
 * A claim is covered when a number the step's expect asserts (a comparator's value or
 * bound, a count, a range end; not a tol), or the value a bound names, equals it to its
 * printed precision: within half a unit of its last digit, by value or by size (a
 * number also matches −v: prose gives magnitudes and mirror images). A number with ° is also
 * compared in degrees (expects hold radians), one with % also as a fraction.
 */
import type { Expect } from './schema';
import type { LessonTrace } from './trace';
import { lookupValue, parseValuePath } from './values';

export interface NumberClaim {
  /** The number as written, e.g. "100.9", "5.2e-10", "124°". */
  readonly text: string;
  readonly value: number;
  /** Half a unit of its last printed digit. */
  readonly halfUlp: number;
  readonly unit: '' | 'deg' | 'percent';
  /** 0-based line within the narration. */
  readonly line: number;
}

const LABELS =
  'steps?|lessons?|lectures?|figures?|fig\\.|equations?|eqs?\\.|sections?|§|chapters?|slides?|pages?' +
  '|parts?|items?|frames?|joints?|bones?|rows?|columns?|entries|entry|index|lines?|events?|trials?|#';
/** A label word and any list of numbers after it, right before the number. */
const LABEL_BEFORE = new RegExp(
  String.raw`(?:^|[^\p{L}])(?:${LABELS})\s*(?:\d+\s*(?:,|and|or|to|–|-|through)\s*)*$`,
  'iu',
);
const SUPER = '⁰¹²³⁴⁵⁶⁷⁸⁹';

export interface Segment {
  readonly start: number;
  readonly end: number;
  readonly math: boolean;
}

/** Every number in the narration that counts as a claim. */
export function findNumberClaims(markdown: string): NumberClaim[] {
  const text = blankFences(markdown);
  const claims: NumberClaim[] = [];
  const lineAt = (i: number) => text.slice(0, i).match(/\n/g)?.length ?? 0;
  for (const seg of segments(text)) {
    const body = text.slice(seg.start, seg.end);
    const found = seg.math ? mathNumbers(body) : proseNumbers(text, seg);
    for (const f of found) claims.push({ ...f, line: lineAt(seg.math ? seg.start : f.at) });
  }
  return claims;
}

/** Fenced code blocks as blanks (newlines kept, so lines still count). */
export function blankFences(s: string): string {
  const lines = s.split('\n');
  let fence: string | undefined;
  return lines
    .map((l) => {
      const m = /^ {0,3}(`{3,}|~{3,})/.exec(l);
      if (fence) {
        if (m && m[1][0] === fence[0] && m[1].length >= fence.length && l.trim() === m[1]) fence = undefined;
        return '';
      }
      if (m) {
        fence = m[1];
        return '';
      }
      return l;
    })
    .join('\n');
}

/** Prose and maths, with code spans, live values and link targets left out. */
export function segments(s: string): Segment[] {
  const out: Segment[] = [];
  let prose = 0;
  const cut = (from: number, to: number, next: number, math?: Segment) => {
    if (from > prose) out.push({ start: prose, end: from, math: false });
    if (math) out.push(math);
    prose = next;
    return next;
  };
  for (let i = 0; i < s.length;) {
    const c = s[i];
    if (c === '\\') {
      i += 2;
      continue;
    }
    if (c === '`') {
      const run = /^`+/.exec(s.slice(i))![0];
      const close = s.indexOf(run, i + run.length);
      i = close < 0 ? i + run.length : cut(i, close, close + run.length);
      continue;
    }
    if (s.startsWith('{{', i)) {
      const close = s.indexOf('}}', i + 2);
      i = close < 0 || s.slice(i, close).includes('\n') ? i + 2 : cut(i, close, close + 2);
      continue;
    }
    if (s.startsWith('](', i)) {
      const close = s.indexOf(')', i);
      i = close < 0 ? i + 2 : cut(i + 1, close, close + 1);
      continue;
    }
    if (c === '$') {
      const end = mathEnd(s, i);
      if (end) {
        i = cut(i, end.close, end.close + end.open, { start: i + end.open, end: end.close, math: true });
        continue;
      }
    }
    i++;
  }
  if (prose < s.length) out.push({ start: prose, end: s.length, math: false });
  return out;
}

/** Where $…$ or $$…$$ at `i` closes, by the narration renderer's rules; undefined if it is a plain $. */
function mathEnd(s: string, i: number): { close: number; open: number } | undefined {
  const display = s[i + 1] === '$';
  const open = display ? 2 : 1;
  const start = i + open;
  if (start >= s.length || (!display && /\s/.test(s[start]))) return undefined;
  for (let end = start; ;) {
    end = s.indexOf(display ? '$$' : '$', end);
    if (end < 0) return undefined;
    if (/\n\s*\n/.test(s.slice(start, end)) && !display) return undefined;
    if (s[end - 1] === '\\') {
      end++;
      continue;
    }
    if (!display && (/\s/.test(s[end - 1]) || /\d/.test(s[end + 1] ?? ''))) {
      end++;
      continue;
    }
    return end === start ? undefined : { close: end, open };
  }
}

interface Found extends Omit<NumberClaim, 'line'> {
  readonly at: number;
}

/** A superscript exponent, ⁻⁶. */
const SUP_EXP = '[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+';
/** 12, 0.5, 1,000, 5.2e-10, 2×10⁻⁴, 10⁻⁶, with a sign. */
const PROSE_NUMBER = new RegExp(
  String.raw`[-−]?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?(?:[eE][-+−]?\d+|\s?[×x]\s?10${SUP_EXP}|${SUP_EXP})?`,
  'gu',
);
const PARSED_NUMBER = new RegExp(
  String.raw`^(-?)(\d+)(?:\.(\d+))?(?:[eE]([-+]?\d+)|\s?[×x]\s?10(${SUP_EXP})|(${SUP_EXP}))?$`,
  'u',
);

function proseNumbers(text: string, seg: Segment): Found[] {
  const out: Found[] = [];
  const body = text.slice(seg.start, seg.end);
  for (const m of body.matchAll(PROSE_NUMBER)) {
    let raw = m[0];
    let at = seg.start + m.index!;
    // A hyphen is a minus only after a space or an opening bracket.
    if (/^[-−]/.test(raw) && /[\p{L}\p{N}_)\]]/u.test(text[at - 1] ?? ' ')) {
      raw = raw.slice(1);
      at++;
    }
    const before = text[at - 1] ?? ' ',
      after = text[at + raw.length] ?? ' ';
    if (/[\p{L}\p{N}_.^]/u.test(before) || SUPER.includes(before)) continue;
    if (/[-–(]/.test(before) && /[\p{L}\p{N}]/u.test(text[at - 2] ?? ' ')) continue;
    if (/[\p{L}_]/u.test(after) || (/[-–]/.test(after) && /\p{L}/u.test(text[at + raw.length + 1] ?? ''))) continue;
    const lineStart = text.lastIndexOf('\n', at - 1) + 1;
    const lead = text.slice(lineStart, at);
    if (/^\s*$/.test(lead) && /^[.)]\s/.test(text.slice(at + raw.length, at + raw.length + 2))) continue;
    if (LABEL_BEFORE.test(text.slice(Math.max(0, at - 40), at))) continue;
    if (isYear(raw, text, at)) continue;
    const parsed = parseNumber(raw);
    if (!parsed) continue;
    const tail = text.slice(at + raw.length, at + raw.length + 12);
    out.push({ ...parsed, text: raw + unitText(tail), unit: unitOf(tail), at });
  }
  return out;
}

function isYear(raw: string, text: string, at: number): boolean {
  if (!/^(19|20)\d\d$/.test(raw)) return false;
  const before = text.slice(Math.max(0, at - 12), at);
  return /\($/.test(before) || /^\)/.test(text.slice(at + 4)) || /(?:\bin|\bsince|\p{Lu}\p{Ll}+)\s$/u.test(before);
}

function unitOf(after: string): NumberClaim['unit'] {
  if (/^\s?(°|\^\\circ|\^\{\\circ\})/.test(after)) return 'deg';
  return /^\s?(\\?%|per ?cent)/.test(after) ? 'percent' : '';
}
const unitText = (after: string) => /^\s?(°|%)/.exec(after)?.[0].trim() ?? '';

/** `12`, `0.5`, `1,000`, `5.2e-10`, `2×10⁻⁴`, `10⁻⁶` → its value and half a unit of its last digit. */
export function parseNumber(raw: string): { value: number; halfUlp: number } | undefined {
  const s = raw.replace(/−/g, '-').replace(/,/g, '');
  const m = PARSED_NUMBER.exec(s);
  if (!m) return undefined;
  const digit = (c: string) => (c === '⁻' ? '-' : c === '⁺' ? '' : String(SUPER.indexOf(c)));
  const fromSuper = (t: string) => Number([...t].map(digit).join(''));
  const decimals = m[3]?.length ?? 0;
  let mantissa = `${m[1]}${m[2]}${m[3] ? `.${m[3]}` : ''}`;
  let exp = 0;
  if (m[4] !== undefined) exp = Number(m[4]);
  else if (m[5] !== undefined) exp = fromSuper(m[5]);
  else if (m[6] !== undefined) {
    // 10⁻⁶: the digits before the superscript are the base, not a mantissa.
    if (m[2] !== '10' || m[3] !== undefined) return undefined;
    mantissa = m[1] ? '-1' : '1';
    exp = fromSuper(m[6]);
  }
  // Through the decimal text, so that 5.2e-10 is the double 5.2e-10 and not 5.2 · 10⁻¹⁰.
  return { value: Number(`${mantissa}e${exp}`), halfUlp: 0.5 * 10 ** (exp - decimals) };
}

/** A number in TeX: 10^{-8}, 0.5, 3 \times 10^{-4}; then a unit, ° or %. */
const TEX_NUMBER = String.raw`10\^\{?-?\d+\}?|-?\s*\d+(?:\.\d+)?(?:\s*\\times\s*10\^\{?-?\d+\}?)?`;
const TEX_UNIT = String.raw`(\^\\circ|\^\{\\circ\}|°|\\%)?`;
const TEX_ONLY_NUMBER = new RegExp(String.raw`^\s*(${TEX_NUMBER})\s*${TEX_UNIT}\s*$`);
/** The number after ≈ (\approx, \sim), past thin spaces. */
const TEX_APPROX = new RegExp(
  String.raw`(?:\\approx|≈|\\sim)\s*(?:\\[,;:!]\s*)*(${TEX_NUMBER})(?![\d.^])\s*${TEX_UNIT}`,
  'g',
);

/** Numbers in maths: a formula that is only a number, and the number after ≈. */
function mathNumbers(tex: string): Found[] {
  const t = tex.replace(/\{\{[^{}]*\}\}/g, ' ');
  const out: Found[] = [];
  const only = TEX_ONLY_NUMBER.exec(t);
  const add = (num: string, unit: string | undefined) => {
    const parsed = parseTexNumber(num);
    if (!parsed) return;
    const percent = unit === '\\%';
    const kind: NumberClaim['unit'] = !unit ? '' : percent ? 'percent' : 'deg';
    out.push({ ...parsed, text: num.trim() + (unit ? (percent ? '%' : '°') : ''), unit: kind, at: 0 });
  };
  if (only) {
    add(only[1], only[2]);
    return out;
  }
  for (const m of t.matchAll(TEX_APPROX)) add(m[1], m[2]);
  return out;
}

function parseTexNumber(tex: string): { value: number; halfUlp: number } | undefined {
  const s = tex.replace(/\s+/g, '');
  const m = /^(?:(-?\d+(?:\.\d+)?)\\times)?10\^\{?(-?\d+)\}?$/.exec(s);
  if (m) {
    const mant = m[1] ?? '1';
    const decimals = mant.split('.')[1]?.length ?? 0;
    const exp = Number(m[2]);
    return { value: Number(`${mant}e${exp}`), halfUlp: 0.5 * 10 ** (exp - decimals) };
  }
  return /^-?\d+(\.\d+)?$/.test(s) ? parseNumber(s) : undefined;
}

/** The numbers a step's expect asserts: every number in it but a tol, and the values its bounds name. */
export function assertedNumbers(expect: Expect | undefined, trace: LessonTrace, cursor: number): number[] {
  const out: number[] = [];
  const walk = (v: unknown, key?: string) => {
    if (key === 'tol') return;
    if (typeof v === 'number') {
      if (Number.isFinite(v)) out.push(v);
      return;
    }
    if (typeof v === 'string' && key !== undefined && ['below', 'above', 'atMost', 'atLeast', 'near'].includes(key)) {
      const path = parseValuePath(v);
      const r = path && lookupValue(trace, cursor, path);
      if (r && r.found) walk(r.value);
      return;
    }
    if (Array.isArray(v)) {
      v.forEach((x) => walk(x));
      return;
    }
    if (v && typeof v === 'object') for (const [k, x] of Object.entries(v)) walk(x, k);
  };
  walk(expect);
  return out;
}

/**
 * The step's own settings, which a number in the narration may restate without an
 * expect (the YAML is their source): every number of its resolved state (bone lengths,
 * the pose in degrees, the target, solver and race options) and the solver's options
 * with their defaults. A restated setting goes stale when the YAML changes, and then
 * the check finds it.
 */
export function settingNumbers(state: unknown, trace: LessonTrace): number[] {
  const out: number[] = [];
  const walk = (v: unknown) => {
    if (typeof v === 'number') {
      if (Number.isFinite(v)) out.push(v);
      return;
    }
    if (Array.isArray(v)) {
      v.forEach(walk);
      return;
    }
    if (v && typeof v === 'object') Object.values(v).forEach(walk);
  };
  walk(state);
  walk(trace.summary.options);
  // A race's contestants, each with its solver's defaults.
  trace.race?.entries.forEach((e) => walk(e.trace.options));
  return out;
}

/** Whether a claim equals one of the numbers to its printed precision. */
export function isCovered(claim: Pick<NumberClaim, 'value' | 'halfUlp' | 'unit'>, numbers: readonly number[]): boolean {
  // Prose gives magnitudes ("bends back by 40°", "0.94 below the hips"), so a value counts by its size too.
  const near = (v: number) => Math.abs(v - claim.value) <= claim.halfUlp * (1 + 1e-9) + 1e-15 * Math.abs(claim.value);
  const within = (v: number) => near(v) || near(-v);
  return numbers.some(
    (v) =>
      within(v) ||
      (claim.unit === 'deg' && within((v * 180) / Math.PI)) ||
      (claim.unit === 'percent' && within(v * 100)),
  );
}
