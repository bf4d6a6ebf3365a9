import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  createFkState,
  dofNames,
  forwardKinematics,
  mixedChain,
  planarArm,
  serialChain,
  SkeletonError,
  type LinkSpec,
} from '../../src/kinematics';

describe('planarArm', () => {
  it('is a chain of z hinges with bones along x and an end joint', () => {
    const arm = planarArm([1, 2], { min: -1, max: 1 });
    expect(arm.joints.map((j) => [j.name, j.parent, j.offset, j.kind])).toEqual([
      ['joint0', -1, [0, 0, 0], 'hinge'],
      ['joint1', 0, [1, 0, 0], 'hinge'],
      ['end', 1, [2, 0, 0], 'fixed'],
    ]);
    expect(arm.dofs.map((d) => [d.name, d.axis, d.min, d.max])).toEqual([
      ['joint0.Zrotation', [0, 0, 1], -1, 1],
      ['joint1.Zrotation', [0, 0, 1], -1, 1],
    ]);
  });
});

describe('serialChain', () => {
  it('builds ball chains along y with the limits on every axis and custom names', () => {
    const sk = serialChain({
      lengths: [0.5, 0.4],
      joint: 'ball',
      order: 'YXZ',
      direction: 'Y',
      limits: { min: -2, max: 2 },
      names: ['shoulder', 'elbow', 'hand'],
    });
    expect(sk.joints.map((j) => [j.name, j.offset])).toEqual([
      ['shoulder', [0, 0, 0]],
      ['elbow', [0, 0.5, 0]],
      ['hand', [0, 0.4, 0]],
    ]);
    expect(dofNames(sk).slice(0, 3)).toEqual(['shoulder.Yrotation', 'shoulder.Xrotation', 'shoulder.Zrotation']);
    expect(sk.dofs.every((d) => d.min === -2 && d.max === 2)).toBe(true);
  });
});

describe('mixedChain', () => {
  const links: LinkSpec[] = [
    { type: 'free', bone: 0.2, name: 'pelvis' },
    { type: 'ball', order: 'XYZ', bone: [0, 0.3, 0], name: 'shoulder', limits: [{ min: -1, max: 1 }] },
    { type: 'hinge', axis: [0, 0, 1], bone: 0.25, stretch: { max: 0.1 }, name: 'elbow' },
    { type: 'fixed', bone: 0.1, name: 'wrist' },
  ];

  it('puts each joint at the tip of the previous bone, stretch first on the next joint', () => {
    const sk = mixedChain(links, { endName: 'tip', base: [0, 1, 0] });
    expect(sk.joints.map((j) => [j.name, j.parent, j.offset, j.kind])).toEqual([
      ['pelvis', -1, [0, 1, 0], 'free'],
      ['shoulder', 0, [0.2, 0, 0], 'ball'],
      ['elbow', 1, [0, 0.3, 0], 'hinge'],
      ['wrist', 2, [0.25, 0, 0], 'stretch'],
      ['tip', 3, [0.1, 0, 0], 'fixed'],
    ]);
    expect(dofNames(sk)).toEqual([
      'pelvis.Xposition',
      'pelvis.Yposition',
      'pelvis.Zposition',
      'pelvis.Zrotation',
      'pelvis.Xrotation',
      'pelvis.Yrotation',
      'shoulder.Xrotation',
      'shoulder.Yrotation',
      'shoulder.Zrotation',
      'elbow.Zrotation',
      'wrist.stretch',
    ]);
    expect(sk.dofs[6]).toMatchObject({ min: -1, max: 1 });
    expect(sk.dofs[10]).toMatchObject({ min: -0.25, max: 0.1 });
  });

  it('gives hand-derived positions: a stretched forearm after a 90° elbow', () => {
    const sk = mixedChain([
      { type: 'hinge', bone: 1 },
      { type: 'hinge', bone: 1, stretch: true },
    ]);
    const s = forwardKinematics(sk, [0, Math.PI / 2, 0.5], createFkState(sk));
    // Joint 1 at (1, 0, 0); its bone (1, 0, 0) stretched to 1.5 and turned to +y.
    expect(s.p.subarray(6, 9)).toBeCloseToArray([1, 1.5, 0], 1e-15);
  });

  it('refuses bad links with the link index', () => {
    expect(() => mixedChain([])).toThrow('a chain needs at least one link');
    expect(() => mixedChain([{ type: 'hinge', bone: NaN }])).toThrow(
      'link 0: bone length must be a finite number, got NaN',
    );
    expect(() =>
      mixedChain([
        { type: 'hinge', bone: 1 },
        { type: 'hinge', bone: [1, 2] as never },
      ]),
    ).toThrow('link 1: bone must be a length or three finite numbers');
    expect(() => mixedChain([{ type: 'hinge', bone: 0, stretch: true }])).toThrow(
      'link 0: a stretchable bone needs a non-zero length',
    );
    expect(() => mixedChain([{ type: 'elbow', bone: 1 } as never])).toThrow(SkeletonError);
    expect(() => mixedChain([{ type: 'elbow', bone: 1 } as never])).toThrow('link 0: unknown joint type "elbow"');
    expect(() => mixedChain([{ type: 'hinge', bone: 1 }], { direction: 'W' as never })).toThrow(
      'chain direction must be X, Y or Z, got "W"',
    );
  });
});
