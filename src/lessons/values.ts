/**
 * Named values at a trace cursor, shared by `expect` and the narration's live values
 * ({{ lambda }}, {{ theta[2] }}, {{ p[1] }}): a name is a field of the event at the
 * cursor, or else of the whole trace (status, iterations, …), followed by any number
 * of `.field` or `[index]` (indices from 0, as in the trace's arrays).
 */
import type { LessonTrace } from './trace';

export type ValuePath = readonly (string | number)[];

const SEGMENT = /^(?:\.?([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\])/;

/** `theta[2]` → ['theta', 2]; undefined if the text is not a value name. */
export function parseValuePath(text: string): ValuePath | undefined {
  const s = text.trim();
  const head = /^[A-Za-z_][A-Za-z0-9_]*/.exec(s);
  if (!head) return undefined;
  const out: (string | number)[] = [head[0]];
  let rest = s.slice(head[0].length);
  while (rest.length > 0) {
    const m = SEGMENT.exec(rest);
    if (!m || (m[1] !== undefined && !rest.startsWith('.'))) return undefined;
    out.push(m[1] !== undefined ? m[1] : Number(m[2]));
    rest = rest.slice(m[0].length);
  }
  return out;
}

export interface Lookup {
  readonly found: boolean;
  readonly value?: unknown;
  /** When not found: why (an unknown name, or an index past the end). */
  readonly reason?: string;
}

/**
 * The head of a literal's path: `{{ !3 }}` is the text "3" shown as written, an
 * author's mark that a number in the narration is not a claim (claims.ts). No value
 * name starts with "!", so a literal never shadows one.
 */
export const LITERAL = '!';

/** The value a path names at event `cursor` of the trace. */
export function lookupValue(trace: LessonTrace, cursor: number, path: ValuePath): Lookup {
  if (path[0] === LITERAL) return { found: true, value: String(path[1] ?? '') };
  const event = trace.events[cursor] as Record<string, unknown> | undefined;
  const name = path[0] as string;
  let v: unknown;
  if (event && Object.prototype.hasOwnProperty.call(event, name)) v = event[name];
  else if (Object.prototype.hasOwnProperty.call(trace.summary, name)) v = trace.summary[name];
  else
    return {
      found: false,
      reason: `no value "${name}" at the cursor (there are: ${valueNames(trace, cursor).join(', ')})`,
    };
  for (let i = 1; i < path.length; i++) {
    const seg = path[i];
    if (typeof seg === 'number') {
      if (!Array.isArray(v) && !ArrayBuffer.isView(v))
        return { found: false, reason: `${showPath(path.slice(0, i))} is not a list` };
      const arr = v as ArrayLike<unknown>;
      if (seg >= arr.length)
        return {
          found: false,
          reason: `${showPath(path.slice(0, i))} has ${arr.length} entries, so [${seg}] is past its end`,
        };
      v = arr[seg];
    } else {
      if (typeof v !== 'object' || v === null || !Object.prototype.hasOwnProperty.call(v, seg)) {
        return { found: false, reason: `${showPath(path.slice(0, i))} has no field "${seg}"` };
      }
      v = (v as Record<string, unknown>)[seg];
    }
  }
  return { found: true, value: v };
}

/** The names available at a cursor: the event's fields, then the trace's. */
export function valueNames(trace: LessonTrace, cursor: number): string[] {
  const event = trace.events[cursor] as Record<string, unknown> | undefined;
  const names = new Set<string>(event ? Object.keys(event) : []);
  for (const k of Object.keys(trace.summary)) names.add(k);
  return [...names].sort();
}

export function showPath(path: ValuePath): string {
  return path.map((s, i) => (typeof s === 'number' ? `[${s}]` : i === 0 ? s : `.${s}`)).join('');
}

/** How a live value is shown: `deg` radians as degrees, `angle`/`axis` of a quaternion, `sci`, or a digit count. */
export const LIVE_FILTERS = ['deg', 'angle', 'axis', 'sci'] as const;
export type LiveFilter = (typeof LIVE_FILTERS)[number];

export interface LiveRef {
  readonly path: ValuePath;
  readonly filter?: LiveFilter;
  /** Significant digits, from `| 3`. */
  readonly digits?: number;
}

/**
 * `theta[2] | deg` → { path: ['theta', 2], filter: 'deg' }; `!3` → { path: ['!', '3'] },
 * a literal shown as written; a string says what is wrong.
 */
export function parseLiveRef(text: string): LiveRef | string {
  const trimmed = text.trim();
  if (trimmed.startsWith(LITERAL)) {
    const literal = trimmed.slice(LITERAL.length).trim();
    if (literal === '') return '"{{ ! }}" marks nothing: write the number after the !, e.g. {{ !3 }}';
    return { path: [LITERAL, literal] };
  }
  const [head, ...filters] = text.split('|').map((s) => s.trim());
  const path = parseValuePath(head);
  if (!path) return `"${head}" is not a value name (e.g. error, lambda, theta[2], p[1])`;
  let filter: LiveFilter | undefined;
  let digits: number | undefined;
  for (const f of filters) {
    if (/^\d+$/.test(f) && Number(f) >= 1 && Number(f) <= 15) digits = Number(f);
    else if ((LIVE_FILTERS as readonly string[]).includes(f)) filter = f as LiveFilter;
    else return `unknown format "${f}" (expected ${LIVE_FILTERS.join(', ')} or a number of digits 1–15)`;
  }
  return { path, filter, digits };
}
