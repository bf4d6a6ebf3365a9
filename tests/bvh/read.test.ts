import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { poseAtFrame, readBvh } from '../../src/bvh';
import { Scanner } from '../../src/bvh/scanner';
import { createFkState, forwardKinematics } from '../../src/kinematics';

const DATA = new URL('../fixtures/bvh/', import.meta.url);
const walkText = readFileSync(new URL('games105_walk60.bvh', DATA), 'utf8');

/** A small valid file; `body` replaces the hierarchy, `motion` the frame lines. */
function bvh(body: string, frames: string[], frameTime = '0.1'): string {
  return `HIERARCHY\n${body}\nMOTION\nFrames: ${frames.length}\nFrame Time: ${frameTime}\n${frames.join('\n')}\n`;
}

const twoJoints = `ROOT hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT spine
  {
    OFFSET 0 1 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 0.5 0
    }
  }
}`;

describe('readBvh', () => {
  it('reads the GAMES-105 walk: 20 joints, 5 End Sites, 63 channels, 182 frames', () => {
    const clip = readBvh(walkText);
    const { skeleton } = clip;
    expect(skeleton.jointCount).toBe(25);
    expect(skeleton.joints.filter((j) => j.endSite).length).toBe(5);
    expect(clip.channelCount).toBe(63);
    expect(skeleton.dofCount).toBe(63);
    expect(clip.frameCount).toBe(182);
    expect(clip.frameTime).toBeCloseTo(0.016667, 12);
    expect(clip.motion.length).toBe(182 * 63);
    expect(skeleton.joints[0].name).toBe('RootJoint');
    expect(skeleton.joints[5].name).toBe('lToeJoint_end');
    expect(skeleton.joints[5].endSite).toBe(true);
    expect(skeleton.joints[5].dofs.length).toBe(0);
    expect(skeleton.joints[1].offset).toEqual([0.1, -0.051395, 0]);
    // First and last values of the motion, as printed in the file.
    expect(clip.motion[0]).toBe(-0.001735);
    expect(clip.motion[1]).toBe(0.855388);
    expect(clip.motion[182 * 63 - 1]).toBe(Number(walkText.trimEnd().split(/\s+/).at(-1)));
    expect(clip.channelToDof).toEqual(Int32Array.from({ length: 63 }, (_, k) => k));
  });

  it('turns every CHANNELS line into DOFs with the lecture names and radians in θ', () => {
    const clip = readBvh(bvh(twoJoints, ['1 2 3 90 0 0 0 0 45']));
    expect(clip.skeleton.dofs.map((d) => d.name)).toEqual([
      'hips.Xposition',
      'hips.Yposition',
      'hips.Zposition',
      'hips.Zrotation',
      'hips.Xrotation',
      'hips.Yrotation',
      'spine.Zrotation',
      'spine.Xrotation',
      'spine.Yrotation',
    ]);
    expect(clip.rotationOrder).toEqual(['ZXY', 'ZXY', null]);
    expect(clip.channels[3]).toEqual({ name: 'Zrotation', joint: 0, dof: 3, kind: 'rotation', axis: 'Z' });
    const theta = poseAtFrame(clip, 0);
    expect(theta).toBeCloseToArray([1, 2, 3, Math.PI / 2, 0, 0, 0, 0, Math.PI / 4], 1e-15);
  });

  it('adds position channels to OFFSET in the parent frame, whatever their place in CHANNELS', () => {
    // Positions listed after the rotations still translate in the parent frame (three.js, Blender).
    const body = `ROOT a
{
  OFFSET 1 0 0
  CHANNELS 6 Zrotation Xrotation Yrotation Xposition Yposition Zposition
  End Site
  {
    OFFSET 1 0 0
  }
}`;
    const clip = readBvh(bvh(body, ['90 0 0 0 2 0']));
    expect(Array.from(clip.channelToDof)).toEqual([3, 4, 5, 0, 1, 2]);
    expect(clip.skeleton.dofs.map((d) => d.name).slice(0, 3)).toEqual(['a.Xposition', 'a.Yposition', 'a.Zposition']);
    const s = forwardKinematics(clip.skeleton, poseAtFrame(clip, 0), createFkState(clip.skeleton));
    // p_root = l + (0, 2, 0) = (1, 2, 0); the End Site is l_end = (1,0,0) turned 90° about z: (0, 1, 0).
    expect(s.p.subarray(0, 3)).toBeCloseToArray([1, 2, 0], 1e-15);
    expect(s.p.subarray(3, 6)).toBeCloseToArray([1, 3, 0], 1e-15);
  });

  it('reads a byte-order mark, CRLF, lone CR, tabs and keywords in any case', () => {
    const lf = bvh(twoJoints, ['1 2 3 4 5 6 7 8 9', '9 8 7 6 5 4 3 2 1']);
    const expected = readBvh(lf);
    const variants = [
      `\ufeff${lf}`,
      lf.replace(/\n/g, '\r\n'),
      lf.replace(/\n/g, '\r'),
      lf.replace(/ {2}/g, '\t').replace(/ /g, ' \t '),
      lf
        .replace('HIERARCHY', 'hierarchy')
        .replace('End Site', 'END SITE')
        .replace(/Xrotation/g, 'XROTATION')
        .replace('MOTION', 'Motion'),
    ];
    for (const text of variants) {
      const clip = readBvh(text);
      expect(clip.motion).toEqual(expected.motion);
      expect(clip.skeleton.joints.map((j) => j.name)).toEqual(['hips', 'spine', 'spine_end']);
      expect(clip.skeleton.dofs.map((d) => d.name)).toEqual(expected.skeleton.dofs.map((d) => d.name));
    }
  });

  it('reads every number form JavaScript reads', () => {
    const values = [
      '.0083',
      '1e-3',
      '-0',
      '+5',
      '1E+2',
      '5.',
      '-.5',
      '0x10',
      '123456789012345678901234',
      '2.2250738585072014e-308',
      '4.9e-324',
    ];
    const body = `ROOT r\n{\n OFFSET .5 -0 1e1\n CHANNELS ${values.length}${' Xrotation'.repeat(values.length)}\n}`;
    const clip = readBvh(bvh(body, [values.join(' ')]));
    expect(Array.from(clip.motion)).toEqual(values.map(Number));
    expect(Object.is(clip.motion[2], -0)).toBe(true);
    expect(clip.skeleton.joints[0].offset).toEqual([0.5, -0, 10]);
  });

  it('keeps joint names with spaces and colons, and a brace on the name line', () => {
    const body = `ROOT mixamorig:Hips {
 OFFSET 0 0 0
 CHANNELS 3 Xposition Yposition Zposition
 JOINT Left Upper Arm
 {
  OFFSET 1 0 0
  CHANNELS 1 Zrotation
  End Site
  {
   OFFSET 1 0 0
  }
 }
}`;
    const clip = readBvh(bvh(body, ['0 0 0 10']));
    expect(clip.skeleton.joints.map((j) => j.name)).toEqual(['mixamorig:Hips', 'Left Upper Arm', 'Left Upper Arm_end']);
    expect(clip.skeleton.dofs[3].name).toBe('Left Upper Arm.Zrotation');
  });

  it('names End Sites parent_end, made unique against names already in the file', () => {
    const body = `ROOT a
{
 OFFSET 0 0 0
 JOINT b
 {
  OFFSET 1 0 0
  End Site
  {
   OFFSET 1 0 0
  }
 }
 JOINT b_end
 {
  OFFSET 0 1 0
  End Site
  {
   OFFSET 0 1 0
  }
 }
 End Site
 {
  OFFSET 0 0 1
 }
 End Site
 {
  OFFSET 0 0 2
 }
}`;
    const clip = readBvh(bvh(body, []));
    expect(clip.skeleton.joints.map((j) => j.name)).toEqual([
      'a',
      'b',
      'b_end2',
      'b_end',
      'b_end_end',
      'a_end',
      'a_end2',
    ]);
    expect(clip.skeleton.parents).toEqual(Int32Array.from([-1, 0, 1, 0, 3, 0, 0]));
    expect(clip.frameCount).toBe(0);
    expect(clip.channelCount).toBe(0);
  });

  it('reads several ROOT hierarchies and six channels on any joint', () => {
    const six = 'CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation';
    const body = `ROOT a\n{\n OFFSET 0 0 0\n ${six}\n JOINT a1\n {\n  OFFSET 1 0 0\n  ${six}\n }\n}\nROOT b\n{\n OFFSET 5 0 0\n ${six}\n}`;
    const clip = readBvh(bvh(body, [Array.from({ length: 18 }, (_, k) => k).join(' ')]));
    expect(clip.skeleton.roots).toEqual([0, 2]);
    expect(clip.skeleton.parents).toEqual(Int32Array.from([-1, 0, -1]));
    expect(clip.skeleton.joints.map((j) => j.kind)).toEqual(['free', 'free', 'free']);
    expect(Array.from(poseAtFrame(clip, 0)).slice(12, 15)).toEqual([12, 13, 14]);
  });

  it('reads a 20,000-joint chain without recursion', () => {
    const depth = 20_000;
    const parts: string[] = ['HIERARCHY'];
    for (let i = 0; i < depth; i++)
      parts.push(`${i === 0 ? 'ROOT' : 'JOINT'} j${i}`, '{', 'OFFSET 0 1 0', 'CHANNELS 1 Zrotation');
    parts.push('End Site', '{', 'OFFSET 0 1 0', '}');
    for (let i = 0; i < depth; i++) parts.push('}');
    parts.push('MOTION', 'Frames: 1', 'Frame Time: 0.1', new Array(depth).fill('0').join(' '), '');
    const clip = readBvh(parts.join('\n'));
    expect(clip.skeleton.jointCount).toBe(depth + 1);
    expect(clip.skeleton.parents[depth]).toBe(depth - 1);
    expect(clip.skeleton.joints[depth].name).toBe(`j${depth - 1}_end`);
    const s = forwardKinematics(clip.skeleton, poseAtFrame(clip, 0), createFkState(clip.skeleton));
    // Every node sits one unit above its parent, the root included: p_end = (0, depth + 1, 0).
    expect(s.p[3 * depth + 1]).toBeCloseTo(depth + 1, 9);
  });
});

describe('Scanner.tokenNumber', () => {
  it('equals Number() for the shortest form of any double and for long decimal strings', () => {
    const read = (t: string): number => {
      const s = new Scanner(t);
      s.next();
      return s.tokenNumber();
    };
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (v) => {
        const t = String(v);
        expect(Object.is(read(t), Number(t))).toBe(true);
      }),
      { seed: 42, numRuns: 2000 },
    );
    fc.assert(
      fc.property(
        fc.boolean(),
        fc.stringMatching(/^[0-9]{1,20}$/),
        fc.stringMatching(/^[0-9]{0,20}$/),
        fc.integer({ min: -40, max: 40 }),
        (neg, whole, frac, e) => {
          const t = `${neg ? '-' : ''}${whole}.${frac}e${e}`;
          expect(Object.is(read(t), Number(t))).toBe(true);
        },
      ),
      { seed: 42, numRuns: 2000 },
    );
  });

  it('gives NaN for what is not a number', () => {
    for (const t of ['abc', '1.2.3', '-', '.', 'e5', '1e', '1_000', '--1', '1,5']) {
      const s = new Scanner(t);
      s.next();
      expect(s.tokenNumber()).toBeNaN();
    }
  });
});
