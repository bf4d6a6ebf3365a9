/**
 * What every language's version of one narration must share: its live values
 * (`{{ error }}`), its formulas (`$…$`, `$$…$$`) and the numbers in its prose. Two
 * translations may order their words differently, so these are compared as sets: the
 * same values and formulas, and no number the source does not write somewhere.
 */
import { blankFences, segments } from './claims';

export interface NarrationInvariants {
  /** The text inside each `{{ … }}` outside maths and code, trimmed. */
  readonly live: ReadonlySet<string>;
  /** Each formula as written, delimiters included. */
  readonly math: ReadonlySet<string>;
  /** Each literal number in prose, as written. */
  readonly numbers: ReadonlySet<string>;
}

const CODE_SPAN = /(`+)[\s\S]*?\1/g;
const LIVE = /\{\{([^\n]*?)\}\}/g;
const NUMBER = /\d+(?:\.\d+)?/g;

export function narrationInvariants(markdown: string): NarrationInvariants {
  const text = blankFences(markdown);
  const live = new Set<string>();
  const math = new Set<string>();
  const numbers = new Set<string>();
  let prose = '';
  let at = 0;
  for (const seg of segments(text)) {
    if (!seg.math) continue;
    // A formula's segment is its body; its delimiters are the $ or $$ just outside it.
    const open = text[seg.start - 2] === '$' && text[seg.end + 1] === '$' ? 2 : 1;
    math.add(text.slice(seg.start - open, seg.end + open));
    prose += text.slice(at, seg.start - open) + ' ';
    at = seg.end + open;
  }
  prose += text.slice(at);
  prose = prose.replace(CODE_SPAN, ' ');
  for (const m of prose.matchAll(LIVE)) live.add(m[1].trim());
  for (const m of prose.replace(LIVE, ' ').matchAll(NUMBER)) numbers.add(m[0]);
  return { live, math, numbers };
}

/** What `other` lacks of `source`'s live values and formulas, and what it has that `source` does not. */
export function compareInvariants(
  source: NarrationInvariants,
  other: NarrationInvariants,
  sourceText: string,
): { missing: string[]; extra: string[] } {
  const missing: string[] = [];
  const extra: string[] = [];
  for (const v of source.live) if (!other.live.has(v)) missing.push(`{{ ${v} }}`);
  for (const v of other.live) if (!source.live.has(v)) extra.push(`{{ ${v} }}`);
  for (const f of source.math) if (!other.math.has(f)) missing.push(f);
  for (const f of other.math) if (!source.math.has(f)) extra.push(f);
  // A number may move between prose and maths across languages, but it must be the source's.
  for (const n of other.numbers) if (!source.numbers.has(n) && !sourceText.includes(n)) extra.push(n);
  return { missing, extra };
}
