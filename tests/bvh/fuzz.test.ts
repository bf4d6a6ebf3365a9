/**
 * A seeded property-based fuzz test of the BVH path that `kinelab fk` and `bvh info`
 * take: real files mutated (lines deleted, duplicated or swapped; tokens flipped; huge
 * numbers; NaN and Infinity text; truncation; BOM and CRLF; bytes that are not UTF-8;
 * deep nesting), decoded as the CLI decodes a file, then readBvh, FK over every frame
 * and bvh info's bounds and summary. Every mutant must be accepted with finite numbers
 * throughout, or refused with a BvhParseError at a line and column of the text and a
 * one-line message. Anything else counts as failed, and one failure fails the test.
 *
 * KINELAB_FUZZ_RUNS raises the number of mutants for an offline sweep, e.g.
 *   KINELAB_FUZZ_RUNS=3000 npx vitest run --project unit tests/bvh/fuzz.test.ts
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { BvhParseError, clipBounds, clipDuration, poseAtFrame, readBvh } from '../../src/bvh';
import { createFkState, forwardKinematics } from '../../src/kinematics/fk';
import { infoJson, infoText } from '../../src/cli/commands/bvh-info';

/** A BVH file from the test fixtures. */
function bvhFixture(name: string): Buffer {
  return readFileSync(new URL(`../fixtures/bvh/${name}`, import.meta.url));
}

const RUNS = Number(process.env.KINELAB_FUZZ_RUNS ?? 400);

interface Base {
  readonly name: string;
  readonly bytes: Buffer;
  readonly text: string;
  readonly lines: string[];
  /** [start, end) of every token, and of the tokens that are numbers. */
  readonly tokens: [number, number][];
  readonly numbers: [number, number][];
}
const bases: Base[] = ['games105_walk60.bvh', 'fairmotion_sinusoidal.bvh'].map((name) => {
  const bytes = bvhFixture(name);
  const text = bytes.toString('utf8');
  const tokens: [number, number][] = [];
  for (const m of text.matchAll(/\S+/g)) tokens.push([m.index, m.index + m[0].length]);
  const numbers = tokens.filter(([a, b]) => Number.isFinite(Number(text.slice(a, b))));
  return { name, bytes, text, lines: text.split('\n'), tokens, numbers };
});

const pick = <T>(list: readonly T[], k: number): T => list[k % list.length];
const splice = (text: string, [a, b]: [number, number], by: string): string =>
  `${text.slice(0, a)}${by}${text.slice(b)}`;
const utf8 = (text: string): Buffer => Buffer.from(text, 'utf8');

const WORDS = [
  '{',
  '}',
  'ROOT',
  'JOINT',
  'End',
  'Site',
  'OFFSET',
  'CHANNELS',
  'MOTION',
  'Frames:',
  'Frame',
  'Time:',
  'HIERARCHY',
  'Xrotation',
  'Zposition',
  'Wrotation',
  '6',
  '3',
  '0',
  '-1',
  '1.5',
  '1e3',
  'x',
  '',
  '{}',
  'Frames:-1',
  'Time:0',
  '2.5.1',
];
const HUGE = [
  '1e308',
  '-1e308',
  '1e400',
  '-1e400',
  '1000000001',
  '-2e9',
  '1e9',
  '5e-324',
  '1e-320',
  '9007199254740993',
  '1e21',
  '-1.7976931348623157e308',
];
const NOT_FINITE = [
  'NaN',
  '-NaN',
  'nan',
  'Infinity',
  '-Infinity',
  '+Infinity',
  'inf',
  '-inf',
  'INF',
  '1/0',
  '0x',
  'NaN0',
];
const BYTES = [
  [0xff],
  [0xc3, 0x28],
  [0x80],
  [0xe2, 0x82],
  [0xfe, 0xff],
  [0x00],
  [0xef, 0xbb, 0xbf],
  [0xed, 0xa0, 0x80],
  [0xf4, 0x90, 0x80, 0x80],
];

/** Each class: a mutant of the base file from two arbitrary naturals and an arbitrary choice. */
type Mutate = (b: Base, i: number, j: number, k: number) => Buffer;
const CLASSES: Record<string, Mutate> = {
  'line deleted': (b, i) => utf8(b.lines.filter((_, n) => n !== i % b.lines.length).join('\n')),
  'line duplicated': (b, i) => {
    const l = [...b.lines];
    l.splice(i % l.length, 0, l[i % l.length]);
    return utf8(l.join('\n'));
  },
  'lines swapped': (b, i, j) => {
    const l = [...b.lines],
      x = i % l.length,
      y = j % l.length;
    [l[x], l[y]] = [l[y], l[x]];
    return utf8(l.join('\n'));
  },
  'token flipped': (b, i, _j, k) => utf8(splice(b.text, pick(b.tokens, i), pick(WORDS, k))),
  'huge number': (b, i, j, k) => {
    if (j % 2 === 0) return utf8(splice(b.text, pick(b.numbers, i), pick(HUGE, k)));
    // Every number on one line (an OFFSET, a frame) at once, so that sums of them overflow unless refused.
    const l = [...b.lines],
      n = i % l.length;
    l[n] = l[n].replace(/\S+/g, (t) => (Number.isFinite(Number(t)) ? pick(HUGE, k) : t));
    return utf8(l.join('\n'));
  },
  'NaN or Infinity text': (b, i, _j, k) => utf8(splice(b.text, pick(b.numbers, i), pick(NOT_FINITE, k))),
  truncated: (b, i) => b.bytes.subarray(0, i % b.bytes.length),
  'BOM and line ends': (b, _i, _j, k) => {
    const eol = pick(['\r\n', '\r', '\n', '\r\n', '\n\r'], k);
    return utf8(`${k % 2 === 0 ? '\ufeff' : ''}${b.text.replace(/\n/g, eol)}`);
  },
  'bytes not UTF-8': (b, i, _j, k) => {
    const at = i % b.bytes.length;
    return Buffer.concat([b.bytes.subarray(0, at), Buffer.from(pick(BYTES, k)), b.bytes.subarray(at)]);
  },
  'deep nesting': (b, i, j, k) => {
    // A chain of `depth` joints, with or without a channel each, put in at a line boundary.
    const depth = 1 + (j % 3000),
      channels = k % 3 === 0 ? 'CHANNELS 1 Zrotation' : 'CHANNELS 0';
    const open = Array.from({ length: depth }, (_, n) => `JOINT fuzz${n}\n{\nOFFSET 0 0.1 0\n${channels}`).join('\n');
    const l = [...b.lines];
    // Half of them right after a CHANNELS line of the hierarchy, where a joint may begin.
    const joints = l.flatMap((line, n) => (/^\s*CHANNELS/.test(line) ? [n + 1] : []));
    const at = k % 2 === 0 ? pick(joints, i) : i % l.length;
    l.splice(at, 0, `${open}\n${'}\n'.repeat(k % 5 === 0 ? depth - 1 : depth)}`);
    return utf8(l.join('\n'));
  },
};
const NAMES = Object.keys(CLASSES);

type Outcome = 'accepted' | 'refused' | 'failed';

/**
 * What `kinelab fk` and `bvh info` compute from a file's bytes; 'failed', with the reason,
 * for anything but a finite result or a located refusal.
 */
function outcome(bytes: Buffer): { outcome: Outcome; why?: string } {
  const text = bytes.toString('utf8');
  let clip;
  try {
    clip = readBvh(text);
  } catch (err) {
    if (!(err instanceof BvhParseError)) return { outcome: 'failed', why: `threw ${String(err)}` };
    const lines = text.split(/\r\n|\r|\n/).length;
    const located =
      Number.isInteger(err.line) &&
      err.line >= 1 &&
      err.line <= lines &&
      Number.isInteger(err.column) &&
      err.column >= 1;
    if (!located || /[\r\n]/.test(err.message)) {
      return { outcome: 'failed', why: `not a located one-line error: ${JSON.stringify(err.message)}` };
    }
    return { outcome: 'refused' };
  }
  const { skeleton } = clip;
  const state = createFkState(skeleton);
  const theta = new Float64Array(skeleton.dofCount);
  for (let f = 0; f < clip.frameCount; f++) {
    forwardKinematics(skeleton, poseAtFrame(clip, f, theta), state);
    if (!state.p.every(Number.isFinite)) return { outcome: 'failed', why: `FK of frame ${f} is not finite` };
  }
  const bounds = clipBounds(clip);
  const numbers = [
    ...bounds.min,
    ...bounds.max,
    ...bounds.allMin,
    ...bounds.allMax,
    clipDuration(clip),
    1 / clip.frameTime,
    clip.frameCount * clip.frameTime,
  ];
  if (!numbers.every(Number.isFinite)) return { outcome: 'failed', why: 'the bounds, duration or fps are not finite' };
  const json = JSON.stringify(infoJson('fuzz.bvh', clip, bounds));
  // Outside its strings (a joint may be named NaN), the JSON holds no NaN or Infinity.
  if (/NaN|Infinity/.test(json.replace(/"(?:[^"\\]|\\.)*"/g, '""'))) {
    return { outcome: 'failed', why: 'bvh info JSON holds NaN or Infinity' };
  }
  infoText('fuzz.bvh', clip, bounds);
  return { outcome: 'accepted' };
}

describe('readBvh, FK and bvh info on mutated real files', () => {
  it('accept each mutant with finite output or refuse it with a located one-line error', () => {
    const counts = new Map(NAMES.map((n) => [n, { accepted: 0, refused: 0, failed: 0 }]));
    const failures: string[] = [];
    const mutant = fc.record({
      cls: fc.constantFrom(...NAMES),
      base: fc.nat(bases.length - 1),
      i: fc.nat(),
      j: fc.nat(),
      k: fc.nat(),
    });
    fc.assert(
      fc.property(mutant, ({ cls, base, i, j, k }) => {
        const r = outcome(CLASSES[cls](bases[base], i, j, k));
        counts.get(cls)![r.outcome]++;
        if (r.outcome === 'failed') failures.push(`${cls} of ${bases[base].name} (i=${i}, j=${j}, k=${k}): ${r.why}`);
        return r.outcome !== 'failed';
      }),
      { seed: 20261222, numRuns: RUNS, endOnFailure: true },
    );
    const cell = (v: number, w: number): string => String(v).padStart(w);
    const rows = [...counts].map(
      ([cls, c]) =>
        `| ${cls.padEnd(20)} | ${cell(c.accepted + c.refused + c.failed, 5)}` +
        ` | ${cell(c.accepted, 8)} | ${cell(c.refused, 7)} | ${cell(c.failed, 6)} |`,
    );
    console.log(
      [
        `BVH fuzz, ${RUNS} mutants (seed 20261222):`,
        '| class                | tried | accepted | refused | failed |',
        '|----------------------|------:|---------:|--------:|-------:|',
        ...rows,
      ].join('\n'),
    );
    expect(failures).toEqual([]);
  });
});
