/**
 * Flag parsing shared by every subcommand: node:util's parseArgs in strict mode, with
 * its errors turned into UsageErrors (exit 2) that name the flag, plus helpers that
 * read a flag's value (a choice, a number, x,y,z, a frame range) or say exactly
 * what is wrong with it.
 */
import { parseArgs, type ParseArgsConfig } from 'node:util';
import { coordinateProblem } from '../bvh/limits';
import { isCoordinate } from '../kinematics/magnitudes';
import { UsageError } from './errors';

export type FlagSpec = NonNullable<ParseArgsConfig['options']>;

export interface ParsedFlags {
  readonly values: Record<string, string | boolean | (string | boolean)[] | undefined>;
  readonly positionals: string[];
}

/**
 * Parses `args` against `options`. `positionals` names the positional arguments the
 * command takes (e.g. ['FILE.bvh']); `extraPositionals` allows more after them.
 */
export function parseFlags(
  args: string[],
  options: FlagSpec,
  positionals: readonly string[] = [],
  extraPositionals = false,
): ParsedFlags {
  let parsed: ParsedFlags & { tokens: readonly { kind: string; name?: string; rawName?: string }[] };
  try {
    const all = joinNegativeValues(args, options);
    parsed = parseArgs({ args: all, options, strict: true, allowPositionals: true, tokens: true });
  } catch (err) {
    throw new UsageError(describeParseArgsError(err, options));
  }
  // A flag given twice would silently take its last value: only the flags that take a list may repeat.
  const seen = new Set<string>();
  for (const t of parsed.tokens) {
    if (t.kind !== 'option' || t.name === undefined || options[t.name]?.multiple) continue;
    if (seen.has(t.name)) throw new UsageError(`${t.rawName ?? `--${t.name}`} is given twice: give it once`);
    seen.add(t.name);
  }
  const got = parsed.positionals;
  if (got.length < positionals.length) throw new UsageError(`missing ${positionals.slice(got.length).join(' ')}`);
  if (!extraPositionals && got.length > positionals.length) {
    throw new UsageError(
      `unexpected argument "${got[positionals.length]}"${positionals.length ? ` after ${positionals.join(' ')}` : ''}`,
    );
  }
  return parsed;
}

/**
 * parseArgs refuses `--target -0.3,1,0` as ambiguous (the value starts with "-"), yet
 * negative coordinates are everyday input here. A value-taking flag followed by a word
 * that reads as a number (or a list starting with one) is joined as `--target=-0.3,1,0`.
 */
function joinNegativeValues(args: readonly string[], options: FlagSpec): string[] {
  const out: string[] = [];
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    const name = a.startsWith('--') ? a.slice(2) : undefined;
    const next = args[i + 1];
    if (name && options[name]?.type === 'string' && next !== undefined && /^-(\d|\.\d)/.test(next)) {
      out.push(`${a}=${next}`);
      i++;
    } else out.push(a);
  }
  return out;
}

/** parseArgs' messages, reworded to name the flag and what it takes. */
function describeParseArgsError(err: unknown, options: FlagSpec): string {
  const e = err as { code?: string; message?: string };
  const message = e?.message ?? String(err);
  const flag = /'(-{1,2}[^' ]+)/.exec(message)?.[1];
  switch (e?.code) {
    case 'ERR_PARSE_ARGS_UNKNOWN_OPTION': {
      const known = Object.keys(options)
        .map((k) => `--${k}`)
        .join(', ');
      return `unknown flag ${flag ?? message}${known ? ` (flags: ${known})` : ''}`;
    }
    case 'ERR_PARSE_ARGS_INVALID_OPTION_VALUE':
      if (!flag) return message;
      // "ambiguous": the next word starts with "-", so it may be a flag rather than the value.
      return /ambiguous/.test(message)
        ? `${flag} needs a value (to give one that starts with "-", write ${flag}=VALUE)`
        : `${flag} needs a value`;
    default:
      return message;
  }
}

/** The value of a string flag, or `fallback` if it was not given. */
export function stringFlag(flags: ParsedFlags, name: string, fallback: string): string;
export function stringFlag(flags: ParsedFlags, name: string): string | undefined;
export function stringFlag(flags: ParsedFlags, name: string, fallback?: string): string | undefined {
  const v = flags.values[name];
  if (Array.isArray(v)) return String(v[v.length - 1]);
  return typeof v === 'string' ? v : fallback;
}

/** One of a fixed set of words, e.g. --format json|csv. */
export function parseChoice<T extends string>(flag: string, value: string, choices: readonly T[]): T {
  if ((choices as readonly string[]).includes(value)) return value as T;
  throw new UsageError(
    `${flag} must be ${choices.slice(0, -1).join(', ')}${choices.length > 1 ? ' or ' : ''}${choices[choices.length - 1]}, not "${value}"`,
  );
}

export interface NumberRule {
  readonly min?: number;
  readonly max?: number;
  readonly integer?: boolean;
}

/** A finite number (optionally a whole number, within [min, max]). */
export function parseNumber(flag: string, value: string, rule: NumberRule = {}): number {
  const v = value.trim() === '' ? Number.NaN : Number(value);
  const what = rule.integer ? 'a whole number' : 'a number';
  if (!Number.isFinite(v) || (rule.integer && !Number.isSafeInteger(v)))
    throw new UsageError(`${flag} must be ${what}, not "${value}"`);
  if (rule.min !== undefined && v < rule.min)
    throw new UsageError(`${flag} must be at least ${rule.min}, not ${value}`);
  if (rule.max !== undefined && v > rule.max) throw new UsageError(`${flag} must be at most ${rule.max}, not ${value}`);
  return v;
}

/** "x,y,z" as three numbers within ±MAX_COORDINATE, e.g. --target 0.3,1.2,0. */
export function parseVec3(flag: string, value: string): [number, number, number] {
  const parts = value.split(',');
  if (parts.length !== 3) throw new UsageError(`${flag} must be three numbers x,y,z, not "${value}"`);
  const v = parts.map((p) => (p.trim() === '' ? Number.NaN : Number(p)));
  const bad = v.findIndex((x) => !Number.isFinite(x));
  if (bad >= 0) throw new UsageError(`${flag}: "${parts[bad]}" in "${value}" is not a number (expected x,y,z)`);
  const big = v.findIndex((x) => !isCoordinate(x));
  if (big >= 0) throw new UsageError(`${flag}: ${coordinateProblem(`"${parts[big]}" in "${value}"`)}`);
  return [v[0], v[1], v[2]];
}

/**
 * A frame selection, counting from 0: "all", "N" (one frame), or "A:B" (frames A to
 * B − 1, like a Python slice; either end may be left out: "A:" to the end, ":B" from 0).
 * Checked against the clip by resolveFrameRange.
 */
export type FrameRange =
  | { readonly kind: 'all' }
  | { readonly kind: 'range'; readonly start: number; readonly end?: number; readonly text: string };

export function parseFrameRange(flag: string, value: string): FrameRange {
  const text = value.trim();
  if (text === 'all') return { kind: 'all' };
  const frame = (part: string): number => {
    if (!/^\d+$/.test(part))
      throw new UsageError(`${flag} must be all, N or A:B with frame numbers counted from 0, not "${value}"`);
    return Number(part);
  };
  const colon = text.indexOf(':');
  if (colon < 0) {
    const k = frame(text);
    return { kind: 'range', start: k, end: k + 1, text };
  }
  const a = text.slice(0, colon),
    b = text.slice(colon + 1);
  const start = a === '' ? 0 : frame(a);
  const end = b === '' ? undefined : frame(b);
  if (end !== undefined && end <= start)
    throw new UsageError(
      `${flag} ${value} selects no frames (A:B means frames A to B − 1, so B must be greater than A)`,
    );
  return { kind: 'range', start, end, text };
}

/** [start, end) of the frames a range selects in a clip of `frameCount` frames. */
export function resolveFrameRange(flag: string, range: FrameRange, frameCount: number): [number, number] {
  if (range.kind === 'all') return [0, frameCount];
  const last = `the clip has ${frameCount} frame${frameCount === 1 ? '' : 's'}${frameCount > 0 ? `, 0 to ${frameCount - 1}` : ''}`;
  const end = range.end ?? frameCount;
  if (range.start >= frameCount || end > frameCount) throw new UsageError(`${flag} ${range.text}: ${last}`);
  return [range.start, end];
}
