import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  describePoseLayout,
  hingeJoint,
  mixedChain,
  namedPose,
  poseFromNamed,
  poseLayout,
  SkeletonError,
} from '../../src/kinematics';

const chain = mixedChain([
  { type: 'ball', bone: 1, order: 'ZXY', limits: [{ min: -1, max: 1 }] },
  { type: 'hinge', axis: 'Z', bone: 0.5, stretch: { max: 0.2 } },
]);

describe('poseLayout', () => {
  it('describes every entry of θ with its joint, kind, axis, limits and unit', () => {
    const layout = poseLayout(chain);
    expect(layout.map((e) => e.name)).toEqual([
      'joint0.Zrotation',
      'joint0.Xrotation',
      'joint0.Yrotation',
      'joint1.Zrotation',
      'end.stretch',
    ]);
    expect(layout[0]).toEqual({
      index: 0,
      name: 'joint0.Zrotation',
      joint: 'joint0',
      jointIndex: 0,
      kind: 'rotation',
      axis: [0, 0, 1],
      min: -1,
      max: 1,
      unit: 'rad',
    });
    expect(layout[4]).toMatchObject({
      index: 4,
      joint: 'end',
      jointIndex: 2,
      kind: 'translation',
      axis: [1, 0, 0],
      min: -0.5,
      max: 0.2,
      unit: 'm',
    });
  });
});

describe('describePoseLayout', () => {
  it('prints one aligned line per DOF', () => {
    expect(describePoseLayout(chain)).toBe(
      [
        '5 DOFs in 3 joints',
        '0  joint0.Zrotation  rotation     (0, 0, 1)  [-1, 1] rad',
        '1  joint0.Xrotation  rotation     (1, 0, 0)  [−∞, ∞] rad',
        '2  joint0.Yrotation  rotation     (0, 1, 0)  [−∞, ∞] rad',
        '3  joint1.Zrotation  rotation     (0, 0, 1)  [−∞, ∞] rad',
        '4  end.stretch       translation  (1, 0, 0)  [-0.5, 0.2] m',
      ].join('\n'),
    );
  });
});

describe('poseFromNamed', () => {
  it('sets the named DOFs and keeps the others from the base pose', () => {
    expect(Array.from(poseFromNamed(chain, { 'joint1.Zrotation': 0.5, 'end.stretch': 0.1 }))).toEqual([
      0, 0, 0, 0.5, 0.1,
    ]);
    expect(Array.from(poseFromNamed(chain, { 'joint0.Xrotation': -1 }, [1, 2, 3, 4, 5]))).toEqual([1, -1, 3, 4, 5]);
  });

  it('refuses unknown names, non-finite values and a base of the wrong length', () => {
    expect(() => poseFromNamed(chain, { 'joint9.Zrotation': 1 })).toThrow(SkeletonError);
    expect(() => poseFromNamed(chain, { 'joint9.Zrotation': 1 })).toThrow(
      'unknown DOF "joint9.Zrotation" (the skeleton\'s DOFs are joint0.Zrotation, ',
    );
    expect(() => poseFromNamed(chain, { 'end.stretch': NaN })).toThrow(
      'DOF "end.stretch": value must be a finite number, got NaN',
    );
    expect(() => poseFromNamed(chain, {}, [1, 2])).toThrow('base pose has 2 values, the skeleton has 5 DOFs');
  });
});

describe('namedPose', () => {
  it('round-trips with poseFromNamed', () => {
    const theta = [0.1, 0.2, 0.3, 0.4, 0.05];
    const named = namedPose(chain, theta);
    expect(Object.keys(named)).toEqual(poseLayout(chain).map((e) => e.name));
    expect(Array.from(poseFromNamed(chain, named))).toEqual(theta);
  });

  it('refuses θ of the wrong length', () => {
    expect(() => namedPose(mixedChain([{ type: 'fixed', bone: 1 }]), [1])).toThrow(
      'pose has 1 values, the skeleton has 0 DOFs',
    );
    expect(hingeJoint()).toHaveLength(1);
  });
});
