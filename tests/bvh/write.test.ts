import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MAX_COORDINATE } from '../../src/kinematics/magnitudes';
import {
  CHANNEL_NAMES,
  makeClip,
  readBvh,
  writeBvh,
  type BvhClip,
  type BvhJointSpec,
  type ChannelName,
} from '../../src/bvh';

const DATA = new URL('../fixtures/bvh/', import.meta.url);

/** Everything that makes two clips the same clip. */
function expectSameClip(a: BvhClip, b: BvhClip): void {
  expect(b.skeleton.joints.map((j) => [j.name, j.parent, j.offset, j.endSite, j.dofs.map((d) => d.name)])).toEqual(
    a.skeleton.joints.map((j) => [j.name, j.parent, j.offset, j.endSite, j.dofs.map((d) => d.name)]),
  );
  expect(b.channels).toEqual(a.channels);
  expect(b.channelToDof).toEqual(a.channelToDof);
  expect(b.rotationOrder).toEqual(a.rotationOrder);
  expect(b.frameCount).toBe(a.frameCount);
  expect(b.frameTime).toBe(a.frameTime);
  // toEqual compares with Object.is, so −0 and 0 count as different and NaN cannot sneak in.
  expect(b.motion).toEqual(a.motion);
}

const nameChar = fc.constantFrom(...'abcXYZ019 :_-.é'.split(''));
const finite = fc.double({ noNaN: true, noDefaultInfinity: true });
/** Offsets and position channels stay within ±MAX_COORDINATE (bvh/limits.ts); rotations may be any finite angle. */
const coordinate = fc.double({ min: -MAX_COORDINATE, max: MAX_COORDINATE, noNaN: true });

/** A random depth-first hierarchy: each node hangs under some node on the current path, or starts a new ROOT. */
const hierarchy = fc
  .array(
    fc.record({
      up: fc.nat(),
      newRoot: fc.boolean(),
      endSite: fc.boolean(),
      name: fc.string({ unit: nameChar, maxLength: 6 }),
      offset: fc.tuple(coordinate, coordinate, coordinate),
      channels: fc.shuffledSubarray([...CHANNEL_NAMES] as ChannelName[]),
    }),
    { minLength: 1, maxLength: 8 },
  )
  .map((nodes) => {
    const specs: BvhJointSpec[] = [];
    const path: number[] = [];
    nodes.forEach((n, i) => {
      let parent = -1;
      if (i > 0 && path.length > 0 && !(n.newRoot && n.up % 4 === 0)) {
        path.length = Math.max(1, path.length - (n.up % path.length));
        parent = path[path.length - 1];
      } else path.length = 0;
      const endSite = n.endSite && parent >= 0;
      // Names start with a letter and end with the index, so they are trimmed and unique.
      specs.push(
        endSite
          ? { parent, offset: n.offset, endSite: true }
          : { name: `j${n.name}${i}`, parent, offset: n.offset, channels: n.channels },
      );
      if (!endSite) path.push(i);
    });
    return specs;
  });

const clipArb = hierarchy.chain((specs) => {
  const kinds = specs.flatMap((s) => (s.channels ?? []).map((c) => (c.endsWith('rotation') ? finite : coordinate)));
  return fc
    .record({
      frames: fc.array(fc.tuple(...kinds), { maxLength: 4 }),
      frameTime: fc.double({ min: 1e-6, max: 10, noNaN: true }),
    })
    .map(({ frames, frameTime }) => makeClip(specs, Float64Array.from(frames.flat()), frames.length, frameTime));
});

describe('writeBvh', () => {
  it('writes text that reads back to the same clip, for random skeletons and motions', () => {
    fc.assert(
      fc.property(clipArb, (clip) => {
        const text = writeBvh(clip);
        const back = readBvh(text);
        expectSameClip(clip, back);
        // Writing the clip that was read gives the same text again.
        expect(writeBvh(back)).toBe(text);
      }),
      { seed: 42, numRuns: 300 },
    );
  });

  it('round-trips every file in tests/fixtures/bvh', () => {
    for (const f of ['games105_walk60', 'games105_idle', 'games105_run_forward', 'fairmotion_sinusoidal']) {
      const clip = readBvh(readFileSync(new URL(`${f}.bvh`, DATA), 'utf8'));
      expectSameClip(clip, readBvh(writeBvh(clip)));
    }
  });

  it('writes the BVH layout: nested braces, End Site, CHANNELS, one frame a line, −0 kept', () => {
    const clip = makeClip(
      [
        { name: 'hips', parent: -1, offset: [0, 0, 0], channels: ['Xposition', 'Yposition', 'Zposition', 'Zrotation'] },
        { name: 'Left Leg', parent: 0, offset: [0.1, -1, 0], channels: ['Xrotation'] },
        { parent: 1, offset: [0, -0.5, 0], endSite: true },
      ],
      Float64Array.from([1, 2, 3, -0, 45, 0.5, 1e-7, 3, 4, 5]),
      2,
      1 / 30,
    );
    expect(writeBvh(clip)).toBe(
      [
        'HIERARCHY',
        'ROOT hips',
        '{',
        '\tOFFSET 0 0 0',
        '\tCHANNELS 4 Xposition Yposition Zposition Zrotation',
        '\tJOINT Left Leg',
        '\t{',
        '\t\tOFFSET 0.1 -1 0',
        '\t\tCHANNELS 1 Xrotation',
        '\t\tEnd Site',
        '\t\t{',
        '\t\t\tOFFSET 0 -0.5 0',
        '\t\t}',
        '\t}',
        '}',
        'MOTION',
        'Frames: 2',
        'Frame Time: 0.03333333333333333',
        '1 2 3 -0 45',
        '0.5 1e-7 3 4 5',
        '',
      ].join('\n'),
    );
  });

  it('keeps a 20,000-joint chain linear in size by capping the indentation', () => {
    const depth = 20_000;
    const specs: BvhJointSpec[] = Array.from({ length: depth }, (_, i) => ({
      name: `j${i}`,
      parent: i - 1,
      offset: [0, 1, 0],
      channels: ['Zrotation'],
    }));
    const clip = makeClip(specs, new Float64Array(depth), 1, 0.1);
    const text = writeBvh(clip);
    // Full indentation would take about 4 · depth² characters (1.6e9 here); capped, it is about 200 a joint.
    expect(text.length).toBeLessThan(300 * depth);
    expect(readBvh(text).skeleton.parents[depth - 1]).toBe(depth - 2);
  });
});

describe('makeClip', () => {
  it('refuses what a BVH file cannot say', () => {
    const leaf = { parent: 0, offset: [0, 1, 0] as [number, number, number] };
    expect(() => makeClip([], new Float64Array(0), 0, 1)).toThrow('a clip needs at least one joint');
    expect(() =>
      makeClip(
        [
          { name: 'a', parent: -1, offset: [0, 0, 0] },
          { ...leaf, name: 'a' },
        ],
        new Float64Array(0),
        0,
        1,
      ),
    ).toThrow('node 1: joint name "a" is already used by node 0');
    expect(() => makeClip([{ name: 'a{', parent: -1, offset: [0, 0, 0] }], new Float64Array(0), 0, 1)).toThrow(
      'node 0: a joint name cannot contain a brace',
    );
    expect(() => makeClip([{ name: ' a', parent: -1, offset: [0, 0, 0] }], new Float64Array(0), 0, 1)).toThrow(
      'cannot start or end with whitespace',
    );
    // b hangs under a, c under root r, then d under a again: not depth-first.
    expect(() =>
      makeClip(
        [
          { name: 'r', parent: -1, offset: [0, 0, 0] },
          { name: 'a', parent: 0, offset: [0, 0, 0] },
          { name: 'b', parent: -1, offset: [0, 0, 0] },
          { name: 'd', parent: 1, offset: [0, 0, 0] },
        ],
        new Float64Array(0),
        0,
        1,
      ),
    ).toThrow('node 3 ("d"): nodes must be listed depth-first');
    expect(() =>
      makeClip([{ name: 'a', parent: -1, offset: [0, 0, 0], channels: ['Xrotation'] }], new Float64Array(3), 2, 1),
    ).toThrow('motion has 3 values, expected 2 frames × 1 channels = 2');
    expect(() => makeClip([{ name: 'a', parent: -1, offset: [0, 0, 0] }], new Float64Array(0), 0, 0)).toThrow(
      'frame time must be a positive number',
    );
    expect(() =>
      makeClip(
        [{ name: 'a', parent: -1, offset: [0, 0, 0], channels: ['Wrotation' as ChannelName] }],
        new Float64Array(0),
        0,
        1,
      ),
    ).toThrow('node 0: unknown channel "Wrotation"');
  });
});
