import { describe, expect, it } from 'vitest';
import { parseFlags, parseVec3, stringFlag } from '../../src/cli/args';
import { UsageError } from '../../src/cli/errors';

const options = {
  target: { type: 'string' as const, multiple: true },
  frame: { type: 'string' as const },
  verbose: { type: 'boolean' as const },
};

describe('parseFlags', () => {
  it('takes a negative number as the value of a flag, not as another flag', () => {
    const flags = parseFlags(['walk.bvh', '--target', '-0.3,1,0', '--frame', '-1'], options, ['FILE.bvh']);
    expect(flags.values.target).toEqual(['-0.3,1,0']);
    expect(stringFlag(flags, 'frame')).toBe('-1');
    expect(parseVec3('--target', '-0.3,1,0')).toEqual([-0.3, 1, 0]);
  });

  it('still refuses an unknown flag after a value-taking one, naming it', () => {
    expect(() => parseFlags(['walk.bvh', '--target', '--bogus'], options, ['FILE.bvh'])).toThrow(UsageError);
    expect(() => parseFlags(['walk.bvh', '--nope'], options, ['FILE.bvh'])).toThrow(/unknown flag --nope/);
  });
});
