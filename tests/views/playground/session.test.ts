import { describe, expect, it } from 'vitest';
import '../../test-utils';
import { chainPreset } from '../../../src/explain/chains';
import { PlaygroundSession, fromDegrees, LIVE_MAX_ITERATIONS } from '../../../src/views/playground/session';
import { getSolver } from '../../../src/solvers/registry';
import { solve } from '../../../src/solvers/run';
import type { SolverKind } from '../../../src/trace/trace';

/** A drag: the target walks in small steps, one live solve per step (a frame). */
function drag(session: PlaygroundSession, from: readonly number[], to: readonly number[], frames: number): void {
  for (let i = 1; i <= frames; i++) {
    const t = i / frames;
    session.setTarget(
      from[0] + t * (to[0] - from[0]),
      from[1] + t * (to[1] - from[1]),
      from[2] + t * (to[2] - from[2]),
    );
    session.solveLive();
  }
}

describe('PlaygroundSession.solveLive', () => {
  it('builds the solver state once for a whole drag and follows the target', () => {
    const preset = chainPreset('arm3');
    const s = new PlaygroundSession(preset, 'lm', {}, true, preset.target);
    s.theta.set(fromDegrees(preset, preset.theta0Deg));
    drag(s, preset.target, [0.4, 1.6, 0], 60);
    expect(s.liveInits).toBe(1);
    const r = s.solveLive();
    expect(r.error).toBeLessThan(1e-6);
    expect(s.liveInits).toBe(1);
  });

  it('gives every frame the same pose as a solve from a fresh state', () => {
    const preset = chainPreset('arm4');
    for (const kind of ['ccd', 'gd', 'gn', 'lm'] as SolverKind[]) {
      const s = new PlaygroundSession(preset, kind, {}, true, preset.target);
      const theta = fromDegrees(preset, preset.theta0Deg);
      s.theta.set(theta);
      for (let i = 1; i <= 8; i++) {
        s.setTarget(1.0 - 0.1 * i, 1.2, 0);
        const fresh = solve(getSolver(kind).solver, s.problem, theta, { maxIterations: LIVE_MAX_ITERATIONS });
        const want = Float64Array.from(fresh.theta);
        const live = s.solveLive();
        expect(live.iterations).toBe(fresh.iterations);
        expect(live.error).toBeCloseTo(fresh.error, 12);
        expect(s.theta).toBeCloseToArray(want, 1e-12);
        theta.set(want);
      }
      expect(s.liveInits).toBe(1);
    }
  });

  it('reuses one result object instead of making one per frame', () => {
    const preset = chainPreset('arm2');
    const s = new PlaygroundSession(preset, 'gn', {}, true, preset.target);
    expect(s.solveLive()).toBe(s.solveLive());
  });

  it('builds a new state when the solver, its options or the limits change, and only then', () => {
    const preset = chainPreset('arm3');
    const s = new PlaygroundSession(preset, 'lm', {}, true, preset.target);
    s.solveLive();
    s.setSolver('lm', {}, true);
    s.solveLive();
    expect(s.liveInits).toBe(1);
    s.setSolver('lm', { scaling: 'marquardt' }, true);
    s.solveLive();
    expect(s.liveInits).toBe(2);
    s.setSolver('lm', { scaling: 'marquardt' }, false);
    s.solveLive();
    expect(s.liveInits).toBe(3);
    s.setSolver('ccd', {}, false);
    s.solveLive();
    expect(s.liveInits).toBe(4);
  });

  it('caps the iterations per frame at the live budget even when the options allow more', () => {
    const preset = chainPreset('arm2');
    // A tiny fixed step: gradient descent would need hundreds of iterations.
    const s = new PlaygroundSession(
      preset,
      'gd',
      { maxIterations: 500, lineSearch: 'none', alpha: 0.01 },
      true,
      [0.3, 1.2, 0],
    );
    s.theta.set(fromDegrees(preset, preset.theta0Deg));
    const r = s.solveLive();
    expect(r.iterations).toBe(LIVE_MAX_ITERATIONS);
    expect(r.status).toBe('max-iterations');
  });
});
