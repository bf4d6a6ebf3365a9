import { describe, expect, it } from 'vitest';
import {
  BvhClipError,
  BvhParseError,
  clipBounds,
  clipSpecs,
  makeClip,
  readBvh,
  writeBvh,
  frameTimeProblem,
  MAX_FRAME_TIME,
  MIN_FRAME_TIME,
} from '../../src/bvh';
import { createFkState, forwardKinematics } from '../../src/kinematics/fk';
import { poseAtFrame } from '../../src/bvh/sample';

/** One root with a position and a rotation channel, one child, one frame. */
const file = ({ offset = '0 1 0', frame = '0.5 30', frameTime = '0.1' } = {}): string =>
  [
    'HIERARCHY',
    'ROOT hips',
    '{',
    '  OFFSET 0 0 0',
    '  CHANNELS 2 Xposition Zrotation',
    '  JOINT leg',
    '  {',
    `    OFFSET ${offset}`,
    '    CHANNELS 1 Xrotation',
    '    End Site',
    '    {',
    '      OFFSET 0 -1 0',
    '    }',
    '  }',
    '}',
    'MOTION',
    'Frames: 1',
    `Frame Time: ${frameTime}`,
    `${frame} 10`,
    '',
  ].join('\n');

const errorOf = (text: string): BvhParseError => {
  try {
    readBvh(text);
  } catch (err) {
    if (err instanceof BvhParseError) return err;
    throw err;
  }
  throw new Error('expected a BvhParseError');
};

describe('readBvh', () => {
  it('refuses an OFFSET beyond ±1e9 at its column, naming the limit', () => {
    expect(errorOf(file({ offset: '1e308 0 0' })).message).toBe(
      'line 8, column 12: an OFFSET number: "1e308" is beyond ±1e9, the largest coordinate kinelab accepts',
    );
    expect(errorOf(file({ offset: '0 0 -1000000001' })).message).toMatch(
      /^line 8, column 16: .*"-1000000001" is beyond ±1e9/,
    );
    expect(readBvh(file({ offset: '0 1e9 -1e9' })).skeleton.joints[1].offset).toEqual([0, 1e9, -1e9]);
  });

  it('refuses a position channel beyond ±1e9 at its column, naming the channel and the limit', () => {
    expect(errorOf(file({ frame: '1e308 30' })).message).toBe(
      'line 19, column 1: frame 0, value 1 (hips.Xposition): "1e308" is beyond ±1e9,' +
        ' the largest coordinate kinelab accepts',
    );
    expect(errorOf(file({ frame: '  -2e9   30' })).message).toMatch(
      /^line 19, column 3: frame 0, value 1 \(hips\.Xposition\)/,
    );
  });

  it('accepts any finite rotation, and FK and the bounds of such a clip stay finite', () => {
    const clip = readBvh(file({ frame: '1e9 1e308' }));
    expect(clip.motion[1]).toBe(1e308);
    const p = forwardKinematics(clip.skeleton, poseAtFrame(clip, 0), createFkState(clip.skeleton)).p;
    expect(Array.from(p).every(Number.isFinite)).toBe(true);
    const b = clipBounds(clip);
    expect([...b.min, ...b.max, ...b.allMin, ...b.allMax].every(Number.isFinite)).toBe(true);
  });

  it(`refuses a Frame Time outside ${MIN_FRAME_TIME} … ${MAX_FRAME_TIME} s, naming the range`, () => {
    for (const t of ['1e-320', '1e308', '1e-7', '3601']) {
      const e = errorOf(file({ frameTime: t }));
      expect(e.message).toBe(
        `line 18, column 13: the frame time "${t}" is outside 1e-6 … 3600 s, the frame times kinelab accepts`,
      );
    }
    expect(readBvh(file({ frameTime: '1e-6' })).frameTime).toBe(1e-6);
    expect(readBvh(file({ frameTime: '3600' })).frameTime).toBe(3600);
  });
});

describe('frameTimeProblem', () => {
  it('says why a frame time is refused, or null', () => {
    expect(frameTimeProblem(1 / 30)).toBeNull();
    expect(frameTimeProblem(0)).toMatch(/outside 1e-6 … 3600 s/);
    expect(frameTimeProblem(Number.NaN)).toMatch(/NaN is outside/);
  });
});

describe('makeClip', () => {
  it('refuses offsets beyond ±1e9 and frame times out of range, as the reader does', () => {
    const spec = (offset: [number, number, number]) => [{ name: 'a', parent: -1, offset, channels: [] }];
    expect(() => makeClip(spec([0, 1e10, 0]), new Float64Array(0), 0, 0.1)).toThrow(
      'node 0 ("a"): OFFSET y: 10000000000 is beyond ±1e9',
    );
    expect(() => makeClip(spec([0, 0, 0]), new Float64Array(0), 0, 1e308)).toThrow(BvhClipError);
  });
});

describe('writeBvh', () => {
  const clip = readBvh(file());
  const withFrame = (values: number[]) => makeClip(clipSpecs(clip), Float64Array.from(values), 1, clip.frameTime);

  it('refuses, before writing, a value the reader would refuse', () => {
    expect(() => writeBvh(withFrame([Number.NaN, 0, 0]))).toThrow(
      'frame 0, hips.Xposition: NaN is not a finite number',
    );
    expect(() => writeBvh(withFrame([0, Infinity, 0]))).toThrow(
      'frame 0, hips.Zrotation: Infinity is not a finite number',
    );
    expect(() => writeBvh(withFrame([2e9, 0, 0]))).toThrow('frame 0, hips.Xposition: 2000000000 is beyond ±1e9');
  });

  it('writes what it accepts as text the reader reads back', () => {
    const text = writeBvh(withFrame([1e9, 1e300, -1e300]));
    expect(Array.from(readBvh(text).motion)).toEqual([1e9, 1e300, -1e300]);
  });
});
