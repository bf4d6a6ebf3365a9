import { describe, expect, it } from 'vitest';
import { BvhParseError, readBvh } from '../../src/bvh';

/** The error readBvh throws for a text (fails the test if it throws anything else or nothing). */
function errorOf(text: string): BvhParseError {
  try {
    readBvh(text);
  } catch (err) {
    if (err instanceof BvhParseError) return err;
    throw new Error(`expected a BvhParseError, got ${String(err)}`, { cause: err });
  }
  throw new Error('expected readBvh to refuse the file');
}

const HEAD = `HIERARCHY
ROOT hips
{
  OFFSET 0 0 0
  CHANNELS 3 Xposition Yposition Zrotation
  JOINT leg
  {
    OFFSET 0 -1 0
    CHANNELS 1 Xrotation
    End Site
    {
      OFFSET 0 -1 0
    }
  }
}`;
// HEAD is lines 1–15; MOTION is line 16, Frames 17, Frame Time 18, frames from line 19.
const good = (frames: string[], count = frames.length): string =>
  `${HEAD}\nMOTION\nFrames: ${count}\nFrame Time: 0.5\n${frames.join('\n')}\n`;

describe('readBvh errors', () => {
  it('accepts the base file the other cases break', () => {
    expect(readBvh(good(['1 2 3 4', '5 6 7 8'])).frameCount).toBe(2);
  });

  it('refuses an empty file', () => {
    expect(errorOf('').message).toBe('line 1, column 1: the file is empty, expected HIERARCHY');
    expect(errorOf('\ufeff').message).toBe('line 1, column 1: the file holds only whitespace, expected HIERARCHY');
    expect(errorOf(' \n\t\r\n').message).toBe('line 3, column 1: the file holds only whitespace, expected HIERARCHY');
  });

  it('refuses binary garbage and says it is not text', () => {
    const e = errorOf('\u0000\u0001\u0002PK\u0003\u0004 junk');
    expect(e.message).toBe(
      'line 1, column 1: expected HIERARCHY, found "\\u0000\\u0001\\u0002PK\\u0003\\u0004" (binary data, not BVH text)',
    );
    // A megabyte of garbage with no whitespace: quoted short, found in linear time.
    const big = errorOf('\u00ff'.repeat(1 << 20));
    expect(big.reason.length).toBeLessThan(80);
    expect(big.line).toBe(1);
  });

  it('refuses a file without HIERARCHY or ROOT', () => {
    expect(errorOf('ROOT hips\n{').message).toBe('line 1, column 1: expected HIERARCHY, found "ROOT"');
    expect(errorOf('HIERARCHY\nJOINT x').message).toBe('line 2, column 1: expected ROOT, found "JOINT"');
    expect(errorOf('HIERARCHY\n').message).toBe('line 2, column 1: the file ends before MOTION: expected ROOT');
  });

  it('refuses a file without MOTION', () => {
    expect(errorOf(`${HEAD}\n`).message).toBe(
      'line 16, column 1: the file ends before MOTION: expected ROOT or MOTION',
    );
    expect(errorOf(`${HEAD}\nFrames: 1`).message).toBe('line 16, column 1: expected ROOT or MOTION, found "Frames:"');
  });

  it('refuses a missing opening brace', () => {
    expect(
      errorOf(HEAD.replace('  {\n    OFFSET 0 -1 0\n    CHANNELS', '    OFFSET 0 -1 0\n    CHANNELS')).message,
    ).toBe('line 7, column 5: expected { after JOINT leg, found "OFFSET"');
  });

  it('refuses a missing closing brace, naming the joint left open', () => {
    const text = good(['1 2 3 4']).replace(/\n}\nMOTION/, '\nMOTION');
    expect(errorOf(text).message).toBe(
      'line 15, column 1: found MOTION while joint "hips" (opened at line 2) is still open: expected }',
    );
    expect(errorOf(HEAD.slice(0, HEAD.lastIndexOf('}'))).message).toBe(
      'line 15, column 1: the file ends inside joint "hips" (opened at line 2): expected }',
    );
  });

  it('refuses an extra closing brace', () => {
    expect(errorOf(good(['1 2 3 4']).replace('}\nMOTION', '}\n}\nMOTION')).message).toBe(
      'line 16, column 1: found an extra } after the last joint was closed: expected ROOT or MOTION',
    );
  });

  it('refuses an unknown channel, listing the known ones', () => {
    expect(errorOf(good(['1 2 3 4']).replace('Zrotation', 'Zscale')).message).toBe(
      'line 5, column 34: unknown channel "Zscale": expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation',
    );
  });

  it('refuses a CHANNELS count that does not match its names', () => {
    expect(errorOf(good(['1 2 3 4']).replace('CHANNELS 3', 'CHANNELS 4')).message).toBe(
      'line 5, column 43: expected 4 channel names after CHANNELS 4, found 3',
    );
    expect(errorOf(good(['1 2 3 4']).replace('CHANNELS 3', 'CHANNELS 2')).message).toBe(
      'line 5, column 34: CHANNELS 2 lists more than 2 channel names: expected end of line, found "Zrotation"',
    );
    expect(errorOf(good(['1 2 3 4']).replace('CHANNELS 3', 'CHANNELS -3')).reason).toBe(
      'expected the number of channels (a whole number ≥ 0) after CHANNELS, found "-3"',
    );
    expect(errorOf(good(['1 2 3 4']).replace('CHANNELS 3', 'CHANNELS 1e9')).reason).toBe(
      'expected 1000000000 channel names after CHANNELS 1000000000, found 3',
    );
  });

  it('refuses a bad OFFSET', () => {
    expect(errorOf(HEAD.replace('OFFSET 0 -1 0\n    CHANNELS', 'OFFSET 0 -1\n    CHANNELS')).message).toBe(
      'line 8, column 16: OFFSET needs 3 numbers, found 2',
    );
    expect(errorOf(HEAD.replace('OFFSET 0 -1 0\n    CHANNELS', 'OFFSET 0 -1 0 7\n    CHANNELS')).message).toBe(
      'line 8, column 19: OFFSET has more than 3 numbers: expected end of line, found "7"',
    );
    expect(errorOf(HEAD.replace('OFFSET 0 0 0', 'OFFSET 0 abc 0')).message).toBe(
      'line 4, column 12: expected an OFFSET number, found "abc"',
    );
    expect(errorOf(HEAD.replace('OFFSET 0 0 0', 'OFFSET 0 NaN 0')).message).toBe(
      'line 4, column 12: an OFFSET number: "NaN" is not a finite number',
    );
    expect(errorOf(HEAD.replace('OFFSET 0 0 0', 'CHANNELS 0')).message).toBe(
      'line 4, column 3: expected OFFSET in "hips", found "CHANNELS"',
    );
  });

  it('refuses an End Site with channels or children', () => {
    expect(
      errorOf(HEAD.replace('OFFSET 0 -1 0\n    }', 'OFFSET 0 -1 0\n      CHANNELS 1 Xrotation\n    }')).message,
    ).toBe('line 13, column 7: expected } to close the End Site (an End Site holds only an OFFSET), found "CHANNELS"');
    expect(errorOf(HEAD.replace('End Site', 'End Sight')).message).toBe(
      'line 10, column 9: expected Site after End, found "Sight"',
    );
  });

  it('refuses a joint without a name, and a name used twice', () => {
    expect(errorOf(HEAD.replace('JOINT leg', 'JOINT')).message).toBe(
      'line 6, column 8: expected a joint name after JOINT, found end of line',
    );
    expect(errorOf(HEAD.replace('JOINT leg', 'JOINT hips')).message).toBe(
      'line 6, column 9: joint name "hips" is already used at line 2: every joint needs its own name',
    );
  });

  it('refuses a bad Frames: line', () => {
    expect(errorOf(`${HEAD}\nMOTION\nFrame Time: 0.5\n`).message).toBe(
      'line 17, column 1: expected Frames: after MOTION, found "Frame"',
    );
    expect(errorOf(good([], -1)).message).toBe(
      'line 17, column 9: expected the number of frames (a whole number ≥ 0), found "-1"',
    );
    expect(errorOf(good([]).replace('Frames: 0', 'Frames: 2.5')).reason).toBe(
      'expected the number of frames (a whole number ≥ 0), found "2.5"',
    );
    expect(errorOf(good([]).replace('Frames: 0', 'Frames: many')).reason).toBe(
      'expected the number of frames (a whole number ≥ 0), found "many"',
    );
    expect(errorOf(good([]).replace('Frames: 0', 'Frames:')).reason).toBe(
      'expected the number of frames after Frames:, found end of line',
    );
  });

  it('refuses a lying frame count before allocating for it', () => {
    const e = errorOf(good(['1 2 3 4'], 1e12));
    expect(e.message).toBe(
      'line 20, column 1: the file ends after 1 frame, expected 1000000000000 (Frames: 1000000000000 at line 17)',
    );
    const none = `HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n}\nMOTION\nFrames: 1e9\nFrame Time: 1\n\n`;
    expect(errorOf(none).message).toBe(
      'line 7, column 9: Frames: 1000000000 cannot fit: the skeleton has no channels, so each frame is an empty line, and the file has room for 2',
    );
    expect(errorOf(good(['1 2 3 4'], 2 ** 53)).reason).toBe(
      'expected the number of frames (a whole number ≥ 0), found "9007199254740992"',
    );
  });

  it('refuses a bad Frame Time: line', () => {
    expect(errorOf(good(['1 2 3 4']).replace('Frame Time: 0.5', 'Time: 0.5')).message).toBe(
      'line 18, column 1: expected Frame Time: after Frames:, found "Time:"',
    );
    expect(errorOf(good(['1 2 3 4']).replace('Frame Time: 0.5', 'Frame Time: 0')).reason).toBe(
      'expected the frame time (seconds, a number > 0), found "0"',
    );
    expect(errorOf(good(['1 2 3 4']).replace('Frame Time: 0.5', 'Frame Time: Infinity')).reason).toBe(
      'expected the frame time (seconds, a number > 0), found "Infinity"',
    );
  });

  it('refuses a frame with too few or too many values, saying which frame and line', () => {
    expect(errorOf(good(['1 2 3 4', '1 2 3'])).message).toBe('line 20, column 1: frame 1 has 3 values, expected 4');
    expect(errorOf(good(['1 2 3 4 5', '1 2 3 4'])).message).toBe('line 19, column 1: frame 0 has 5 values, expected 4');
    // Two frames on one line are two frames' worth of values in one frame.
    expect(errorOf(good(['1 2 3 4 1 2 3 4', ''], 2)).message).toBe(
      'line 19, column 1: frame 0 has 8 values, expected 4',
    );
  });

  it('refuses values that are not finite numbers, naming the channel', () => {
    expect(errorOf(good(['1 2 3 4', '1 NaN 3 4'])).message).toBe(
      'line 20, column 3: frame 1, value 2 (hips.Yposition): "NaN" is not a finite number',
    );
    expect(errorOf(good(['1 2 3 -Infinity'])).message).toBe(
      'line 19, column 7: frame 0, value 4 (leg.Xrotation): "-Infinity" is not a finite number',
    );
    expect(errorOf(good(['1 2 1e999 4'])).message).toBe(
      'line 19, column 5: frame 0, value 3 (hips.Zrotation): "1e999" is not a finite number',
    );
    expect(errorOf(good(['1 2 3,5 4'])).message).toBe(
      'line 19, column 5: frame 0, value 3 (hips.Zrotation): expected a number, found "3,5"',
    );
  });

  it('refuses truncated motion', () => {
    expect(errorOf(good(['1 2 3 4', '1 2 3 4'], 3)).message).toBe(
      'line 21, column 1: the file ends after 2 frames, expected 3 (Frames: 3 at line 17)',
    );
    expect(errorOf(good(['1 2 3 4', '1 2'], 2).trimEnd()).message).toBe(
      'line 20, column 1: frame 1 has 2 values, expected 4',
    );
  });

  it('refuses more frames than Frames: says', () => {
    expect(errorOf(good(['1 2 3 4', '1 2 3 4'], 1)).message).toBe(
      'line 20, column 1: expected end of file after 1 frames (Frames: 1 at line 17), found more frame data',
    );
    expect(errorOf(`${good(['1 2 3 4'])}garbage`).message).toBe(
      'line 20, column 1: expected end of file after 1 frames (Frames: 1 at line 17), found "garbage"',
    );
  });
});
