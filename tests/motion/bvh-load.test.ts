import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import '../test-utils';
import { readBvh } from '../../src/bvh/read';
import { motionFromClip } from '../../src/motion/bvh-motion';
import { describeFailure, failureOf, motionFromPayload, parseBvhPayload } from '../../src/motion/bvh-load';

const walkText = readFileSync('tests/fixtures/bvh/games105_walk60.bvh', 'utf8');

describe('parseBvhPayload', () => {
  it('gives the same motion as reading the clip and converting it, through plain specs', () => {
    const m = motionFromPayload(structuredClone(parseBvhPayload(walkText, 'walk60.bvh')));
    const ref = motionFromClip(readBvh(walkText), 'walk60.bvh');
    expect(m.theta).toBeCloseToArray(ref.theta, 0);
    expect(m.skeleton.dofs.map((d) => d.name)).toEqual(ref.skeleton.dofs.map((d) => d.name));
    expect(m.frameTime).toBe(ref.frameTime);
  });

  it('moves values to their DOFs when a joint lists rotations before positions', () => {
    const text =
      'HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 4 Zrotation Xposition Yposition Zposition\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n90 1 2 3\n';
    const m = motionFromPayload(parseBvhPayload(text, 'mixed.bvh'));
    // DOFs: translations first, then the rotation in radians.
    expect(Array.from(m.theta)).toBeCloseToArray([1, 2, 3, Math.PI / 2], 1e-15);
  });
});

describe('failureOf', () => {
  it('keeps the file name, line and column of a parse error', () => {
    const lines = walkText.split('\n');
    lines[129] = lines[129].trim().split(/\s+/).slice(0, -1).join(' ');
    let f;
    try {
      parseBvhPayload(lines.join('\n'), 'broken.bvh');
    } catch (e) {
      f = failureOf('broken.bvh', e);
    }
    expect(f?.line).toBe(130);
    expect(describeFailure(f!)).toMatch(/^broken\.bvh:130:\d+: frame 5 has 62 values, expected 63$/);
    expect(describeFailure({ name: 'x.bvh', message: 'could not fetch it: HTTP 404' })).toBe(
      'x.bvh: could not fetch it: HTTP 404',
    );
  });
});
