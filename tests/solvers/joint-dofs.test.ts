import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { EULER_ORDERS, quatFromEuler, type EulerOrder } from '../../src/kinematics';
import { eulerIntoTheta } from '../../src/solvers/joint-dofs';

describe('eulerIntoTheta', () => {
  const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });

  it('writes angles that rebuild the quaternion, in every order, also at and near gimbal lock (property)', () => {
    const middle = fc.oneof(
      angle,
      fc.constantFrom(Math.PI / 2, -Math.PI / 2, Math.PI / 2 - 1e-9, -Math.PI / 2 + 1e-12),
    );
    fc.assert(
      fc.property(
        angle,
        middle,
        angle,
        fc.constantFrom(...EULER_ORDERS),
        angle,
        angle,
        angle,
        (a, b, c, order: EulerOrder, r0, r1, r2) => {
          const q = quatFromEuler(new Float64Array(4), a, b, c, order);
          const theta = Float64Array.of(r0, r1, r2);
          eulerIntoTheta(q, 0, order, theta, [0, 1, 2]);
          const back = quatFromEuler(new Float64Array(4), theta[0], theta[1], theta[2], order);
          expect(back).toBeSameRotation(q, 1e-14);
        },
      ),
      { seed: 42, numRuns: 500 },
    );
  });

  it('keeps the triple nearest the current values, 2π turns included', () => {
    const q = quatFromEuler(new Float64Array(4), 0.3, 0.2, -0.4, 'ZXY');
    const theta = Float64Array.of(0.3 + 2 * Math.PI, 0.25, -0.4);
    eulerIntoTheta(q, 0, 'ZXY', theta, [0, 1, 2]);
    expect(Array.from(theta)).toBeCloseToArray([0.3 + 2 * Math.PI, 0.2, -0.4], 1e-14);
    // Near the other triple (a + π, π − b, c + π), that one is kept.
    const other = Float64Array.of(0.3 + Math.PI, Math.PI - 0.2 + 0.01, -0.4 + Math.PI);
    eulerIntoTheta(q, 0, 'ZXY', other, [0, 1, 2]);
    expect(Array.from(other)).toBeCloseToArray([0.3 + Math.PI, Math.PI - 0.2, -0.4 + Math.PI], 1e-14);
  });
});
