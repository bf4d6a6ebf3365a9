import { describe, expect, it, vi } from 'vitest';
import { chainPreset } from '../../../src/explain/chains';
import { poseConditioning } from '../../../src/views/playground/conditioning';
import { fromDegrees, PlaygroundSession } from '../../../src/views/playground/session';
import { conditioning, conditioningAt } from '../../../src/analysis/conditioning';
import { sortedSvd } from '../../../src/analysis/svd-sorted';
import '../../test-utils';
import { seededRandom } from '../../test-utils';

// Every decomposition the conditioning code makes goes through sortedSvd: count them.
vi.mock('../../../src/analysis/svd-sorted', async (importOriginal) => {
  const actual = await importOriginal<typeof import('../../../src/analysis/svd-sorted')>();
  return { ...actual, sortedSvd: vi.fn(actual.sortedSvd) };
});
const svdCalls = vi.mocked(sortedSvd);

const problemOf = (id: string) => {
  const p = chainPreset(id);
  return { preset: p, problem: new PlaygroundSession(p, 'lm', {}, true, p.target).problem };
};

describe('poseConditioning', () => {
  it('decomposes J once per pose, for a planar and a spatial chain', () => {
    for (const [id, planar] of [
      ['arm2', true],
      ['arm3', true],
      ['ball3', false],
    ] as const) {
      const { preset, problem } = problemOf(id);
      const theta = fromDegrees(preset, preset.theta0Deg);
      svdCalls.mockClear();
      const c = poseConditioning(problem, theta, planar);
      expect(svdCalls).toHaveBeenCalledTimes(1);
      expect(c.ellipsoid).not.toBeNull();
    }
  });

  it('gives the σ of J’s x and y rows for a planar arm, and of all of J for a spatial chain, as separate decompositions would', () => {
    const rand = seededRandom(7);
    for (const [id, planar] of [
      ['arm2', true],
      ['arm3', true],
      ['arm4', true],
      ['ball3', false],
    ] as const) {
      const { preset, problem } = problemOf(id);
      const { n } = problem;
      for (let trial = 0; trial < 20; trial++) {
        const theta = fromDegrees(
          preset,
          preset.theta0Deg.map(() => -170 + 340 * rand()),
        );
        const c = poseConditioning(problem, theta, planar);
        const whole = conditioningAt(problem, theta);
        // The reference: σ of J's first 2 rows (planar) or of the whole J, decomposed on their own.
        const ref = planar ? conditioning(whole.J.subarray(0, 2 * n), 2, n) : whole;
        expect(c.rows).toBe(planar ? 2 : 3);
        expect(c.sigmaMax).toBeCloseTo(ref.sigmaMax, 10);
        expect(c.sigmaMin).toBeCloseTo(ref.sigmaMin, 10);
        if (Number.isFinite(ref.cond) && ref.cond < 1e6) expect(c.cond / ref.cond).toBeCloseTo(1, 9);
        // The ellipsoid is the one conditioningAt draws.
        expect(c.ellipsoid!.radii).toBeCloseToArray(whole.ellipsoids[0].radii, 1e-12);
        expect(c.ellipsoid!.centre).toBeCloseToArray(whole.ellipsoids[0].centre, 1e-12);
      }
    }
  });
});
