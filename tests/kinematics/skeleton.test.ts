import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  ballJoint,
  clampToLimits,
  createFkState,
  createSkeleton,
  dofNames,
  findDof,
  findJoint,
  fixedJoint,
  forwardKinematics,
  freeJoint,
  hingeJoint,
  pathFromRoot,
  restPose,
  SkeletonError,
  stretchDof,
  stretchJoint,
  type JointSpec,
} from '../../src/kinematics';

const arm: JointSpec[] = [
  { name: 'Hips', parent: null, offset: [0, 1, 0], dofs: freeJoint('ZXY') },
  {
    name: 'RightArm',
    parent: 'Hips',
    offset: [0.2, 0.5, 0],
    dofs: ballJoint('ZXY', [{ min: -1, max: 1 }, undefined, { max: 0.5 }]),
  },
  {
    name: 'RightForeArm',
    parent: 1,
    offset: [0.3, 0, 0],
    dofs: stretchJoint([0.3, 0, 0], hingeJoint('Y', { min: 0, max: 2.5 })),
  },
  { name: 'RightHand', parent: 'RightForeArm', offset: [0.25, 0, 0], dofs: fixedJoint(), endSite: true },
];

describe('createSkeleton', () => {
  it('lays out θ in joint order with BVH-style names', () => {
    const sk = createSkeleton(arm);
    expect(sk.jointCount).toBe(4);
    expect(sk.dofCount).toBe(6 + 3 + 2);
    expect(dofNames(sk)).toEqual([
      'Hips.Xposition',
      'Hips.Yposition',
      'Hips.Zposition',
      'Hips.Zrotation',
      'Hips.Xrotation',
      'Hips.Yrotation',
      'RightArm.Zrotation',
      'RightArm.Xrotation',
      'RightArm.Yrotation',
      'RightForeArm.stretch',
      'RightForeArm.Yrotation',
    ]);
    expect(Array.from(sk.dofStart)).toEqual([0, 6, 9, 11, 11]);
    expect(Array.from(sk.dofJoint)).toEqual([0, 0, 0, 0, 0, 0, 1, 1, 1, 2, 2]);
    expect(Array.from(sk.parents)).toEqual([-1, 0, 1, 2]);
    expect(sk.roots).toEqual([0]);
    expect(sk.joints.map((j) => j.children)).toEqual([[1], [2], [3], []]);
  });

  it('infers the joint types from the DOFs', () => {
    const sk = createSkeleton(arm);
    expect(sk.joints.map((j) => j.kind)).toEqual(['free', 'ball', 'stretch', 'fixed']);
    const hinge = createSkeleton([{ name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint([0, 1, 1]) }]);
    expect(hinge.joints[0].kind).toBe('hinge');
    const custom = createSkeleton([
      {
        name: 'a',
        parent: null,
        offset: [1, 0, 0],
        dofs: [
          { kind: 'rotation', axis: 'X' },
          { kind: 'translation', axis: 'X' },
        ],
      },
    ]);
    expect(custom.joints[0].kind).toBe('custom');
  });

  it('keeps limits per DOF and the unlimited default', () => {
    const sk = createSkeleton(arm);
    expect(sk.dofs[6]).toMatchObject({ name: 'RightArm.Zrotation', min: -1, max: 1 });
    expect(sk.dofs[7]).toMatchObject({ min: -Infinity, max: Infinity });
    expect(sk.dofs[8]).toMatchObject({ min: -Infinity, max: 0.5 });
    // The stretch may shrink the bone to zero length but not below.
    expect(sk.dofs[9]).toMatchObject({ kind: 'translation', min: -0.3, max: Infinity });
    expect(sk.dofs[10]).toMatchObject({ min: 0, max: 2.5 });
    expect(Array.from(sk.dofMin.subarray(9))).toEqual([-0.3, 0]);
  });

  it('normalises a general axis and keeps the fast path only for +x, +y, +z', () => {
    const sk = createSkeleton([
      {
        name: 'a',
        parent: null,
        offset: [0, 0, 0],
        dofs: [...hingeJoint([0, 0, 2]), ...hingeJoint([-1, 0, 0]), ...hingeJoint([3, 4, 0])],
      },
    ]);
    expect(sk.dofs.map((d) => d.axis)).toEqual([
      [0, 0, 1],
      [-1, 0, 0],
      [0.6, 0.8, 0],
    ]);
    expect(Array.from(sk.dofPrincipal)).toEqual([2, -1, -1]);
    expect(dofNames(sk)).toEqual(['a.Zrotation', 'a.rotation', 'a.rotation2']);
  });

  it('numbers repeated DOF names of one joint', () => {
    const sk = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: [...hingeJoint('X'), ...hingeJoint('X')] },
    ]);
    expect(dofNames(sk)).toEqual(['a.Xrotation', 'a.Xrotation2']);
  });

  it('accepts several roots', () => {
    const sk = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0] },
      { name: 'b', parent: -1, offset: [1, 0, 0] },
      { name: 'c', parent: 'b', offset: [1, 0, 0] },
    ]);
    expect(sk.roots).toEqual([0, 1]);
    expect(sk.dofCount).toBe(0);
  });

  it('refuses bad input with an error that names the joint and the problem', () => {
    const bad: [string, unknown][] = [
      ['a skeleton needs at least one joint', []],
      ['joint 0: a joint needs a name', [{ name: '', parent: null, offset: [0, 0, 0] }]],
      [
        'joint 1 ("b"): parent "x" is not a joint listed before it',
        [
          { name: 'a', parent: null, offset: [0, 0, 0] },
          { name: 'b', parent: 'x', offset: [0, 0, 0] },
        ],
      ],
      [
        'joint 1 ("b"): parent 1 must be the index of a joint listed before it',
        [
          { name: 'a', parent: null, offset: [0, 0, 0] },
          { name: 'b', parent: 1, offset: [0, 0, 0] },
        ],
      ],
      [
        'joint 0 ("a"): parent must be a joint index, a joint name, or null for a root',
        [{ name: 'a', offset: [0, 0, 0] }],
      ],
      ['joint 0 ("a"): offset must be three finite numbers', [{ name: 'a', parent: null, offset: [0, NaN, 0] }]],
      ['joint 0 ("a"): offset must be three finite numbers', [{ name: 'a', parent: null, offset: [0, 0] }]],
      ['joint 0 ("a"): offset must be three finite numbers', [{ name: 'a', parent: null }]],
      [
        'joint 0 ("a"), DOF 0: kind must be "rotation" or "translation", got "spin"',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: [{ kind: 'spin', axis: 'X' }] }],
      ],
      [
        'joint 0 ("a"), DOF 0: unknown axis "W"',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: [{ kind: 'rotation', axis: 'W' }] }],
      ],
      [
        'joint 0 ("a"), DOF 0: a DOF axis must be a non-zero vector',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint([0, 0, 0]) }],
      ],
      [
        'joint 0 ("a"), DOF 0 ("a.Xrotation"): limits [1, -1] are not an interval',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint('X', { min: 1, max: -1 }) }],
      ],
      [
        'joint 0 ("a"), DOF 0 ("a.Xrotation"): limits [NaN, Infinity] are not an interval',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint('X', { min: NaN }) }],
      ],
      [
        'joint 1 ("a"), DOF 0: DOF name "a.Xrotation" is used twice',
        [
          { name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint('X') },
          { name: 'a', parent: 0, offset: [0, 0, 0], dofs: hingeJoint('X') },
        ],
      ],
      [
        'joint 0 ("a"): a hinge joint needs exactly one rotation, but it has 3 rotations and 0 translations',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: ballJoint(), kind: 'hinge' }],
      ],
      [
        'joint 0 ("a"): a fixed joint needs no DOFs, but it has 1 rotation and 0 translations',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint(), kind: 'fixed' }],
      ],
      ['joint 0 ("a"): unknown joint kind "elbow"', [{ name: 'a', parent: null, offset: [0, 0, 0], kind: 'elbow' }]],
      [
        'joint 0 ("a"): an End Site has no DOFs',
        [{ name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint(), endSite: true }],
      ],
    ];
    for (const [message, specs] of bad) {
      expect(() => createSkeleton(specs as JointSpec[]), message).toThrow(SkeletonError);
      expect(() => createSkeleton(specs as JointSpec[]), message).toThrow(message);
    }
  });

  it('allows a repeated joint name when only one of them has DOFs (End Sites)', () => {
    const sk = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint() },
      { name: 'a', parent: 0, offset: [1, 0, 0], endSite: true },
    ]);
    expect(findJoint(sk, 'a')).toBe(0);
  });
});

describe('hingeJoint', () => {
  it('is one rotation about the axis with the limits', () => {
    expect(hingeJoint('Y', { min: -1, max: 2 })).toEqual([{ kind: 'rotation', axis: 'Y', min: -1, max: 2 }]);
  });
});

describe('ballJoint', () => {
  it('lists three rotations in the Euler order, limits per axis', () => {
    expect(ballJoint('YXZ', [undefined, { min: -0.5, max: 0.5 }])).toEqual([
      { kind: 'rotation', axis: 'Y', min: undefined, max: undefined },
      { kind: 'rotation', axis: 'X', min: -0.5, max: 0.5 },
      { kind: 'rotation', axis: 'Z', min: undefined, max: undefined },
    ]);
  });

  it('refuses an order that is not one of the six', () => {
    expect(() => ballJoint('XXY' as never)).toThrow(
      'a ball joint needs an Euler order (one of XYZ, XZY, YXZ, YZX, ZXY, ZYX), got "XXY"',
    );
  });
});

describe('freeJoint', () => {
  it('translates first, then rotates in the order', () => {
    const sk = createSkeleton([{ name: 'root', parent: null, offset: [0, 0, 0], dofs: freeJoint('ZYX') }]);
    expect(dofNames(sk)).toEqual([
      'root.Xposition',
      'root.Yposition',
      'root.Zposition',
      'root.Zrotation',
      'root.Yrotation',
      'root.Xrotation',
    ]);
    expect(sk.joints[0].kind).toBe('free');
  });
});

describe('stretchDof', () => {
  it('translates along the bone so that |l| becomes |l| + θ', () => {
    const sk = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: hingeJoint('Z') },
      { name: 'b', parent: 0, offset: [0, 2, 0], dofs: [stretchDof([0, 2, 0])] },
    ]);
    const s = forwardKinematics(sk, [Math.PI / 2, 0.5], createFkState(sk));
    // The bone (0, 2.5, 0) turned by 90° about z points along −x.
    expect(s.p.subarray(3, 6)).toBeCloseToArray([-2.5, 0, 0], 1e-15);
  });

  it('refuses a zero-length bone', () => {
    expect(() => stretchDof([0, 0, 0])).toThrow('a stretchable bone needs a non-zero offset to stretch along');
  });
});

describe('findJoint', () => {
  it('finds a joint by name or gives −1', () => {
    const sk = createSkeleton(arm);
    expect(findJoint(sk, 'RightForeArm')).toBe(2);
    expect(findJoint(sk, 'Nope')).toBe(-1);
  });
});

describe('findDof', () => {
  it('finds a DOF by its pose name or gives −1', () => {
    const sk = createSkeleton(arm);
    expect(findDof(sk, 'RightArm.Zrotation')).toBe(6);
    expect(findDof(sk, 'RightArm.Wrotation')).toBe(-1);
  });
});

describe('restPose', () => {
  it('is θ = 0 moved into the limits', () => {
    const sk = createSkeleton([
      {
        name: 'a',
        parent: null,
        offset: [0, 0, 0],
        dofs: [...hingeJoint('X', { min: 0.2, max: 1 }), ...hingeJoint('Y', { max: -0.1 }), ...hingeJoint('Z')],
      },
    ]);
    expect(Array.from(restPose(sk))).toEqual([0.2, -0.1, 0]);
  });
});

describe('clampToLimits', () => {
  it('clamps every entry in place and returns θ', () => {
    const sk = createSkeleton(arm);
    const theta = new Float64Array(sk.dofCount).fill(3);
    expect(clampToLimits(sk, theta)).toBe(theta);
    expect(theta[6]).toBe(1);
    expect(theta[8]).toBe(0.5);
    expect(theta[10]).toBe(2.5);
    expect(theta[0]).toBe(3);
  });
});

describe('pathFromRoot', () => {
  it('lists the joints from the root down to k', () => {
    const sk = createSkeleton(arm);
    expect(pathFromRoot(sk, 3)).toEqual([0, 1, 2, 3]);
    expect(pathFromRoot(sk, 0)).toEqual([0]);
    expect(() => pathFromRoot(sk, 4)).toThrow('no joint 4: the skeleton has 4 joints');
  });
});
