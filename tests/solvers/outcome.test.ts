import { describe, expect, it } from 'vitest';
import '../test-utils';
import { restPose } from '../../src/kinematics';
import { MAX_COORDINATE } from '../../src/kinematics/magnitudes';
import { poseAtFrame } from '../../src/bvh';
import { createProblem, ProblemError, type Problem } from '../../src/solvers/problem';
import { solve } from '../../src/solvers/run';
import { getSolver, SOLVER_KINDS } from '../../src/solvers/registry';
import { gd } from '../../src/solvers/gd';
import { gn } from '../../src/solvers/gn';
import { lm } from '../../src/solvers/lm';
import { ccd } from '../../src/solvers/ccd';
import { reachability } from '../../src/solvers/reachability';
import { STALL_RATIO, STALL_WINDOW, StallWatch } from '../../src/solvers/outcome';
import { MAX_ITERATIONS_CEILING } from '../../src/solvers/work-bounds';
import { ballChain, chainProblem } from './test-problems';
import { bvhClip } from './bvh-file';

describe('StallWatch', () => {
  it('says stalled when the error fell by less than ε of itself over a window of k iterations', () => {
    const w = new StallWatch();
    w.restart(1);
    for (let i = 1; i < STALL_WINDOW; i++) expect(w.stalled(1)).toBe(false);
    expect(w.stalled(1 - 0.5 * STALL_RATIO)).toBe(true);
  });

  it('counts the best error, so that an error going up and down without a new best is stalled', () => {
    const w = new StallWatch();
    w.restart(1);
    for (let i = 1; i < STALL_WINDOW; i++) expect(w.stalled(i % 2 ? 0.5 : 2)).toBe(false);
    expect(w.stalled(3)).toBe(false);
    for (let i = 1; i < STALL_WINDOW; i++) expect(w.stalled(i % 2 ? 0.6 : 2)).toBe(false);
    expect(w.stalled(0.5)).toBe(true);
  });

  it('does not say stalled while the error falls by more than ε per window', () => {
    const w = new StallWatch();
    w.restart(1);
    let e = 1;
    for (let i = 0; i < 10 * STALL_WINDOW; i++) {
      e *= 1 - 1e-6;
      expect(w.stalled(e)).toBe(false);
    }
  });
});

describe('MAX_ITERATIONS_CEILING', () => {
  const problem = () => chainProblem(3, [10, 0, 0]);

  it('is refused by every iterative solver above it, naming the ceiling', () => {
    for (const solver of [gd, gn, lm, ccd]) {
      const options = { maxIterations: Number.MAX_SAFE_INTEGER, tolerance: 0 };
      expect(() => solver.init(problem(), restPose(ballChain(3)), options), solver.kind).toThrow(
        new RegExp(`MAX_ITERATIONS_CEILING = ${MAX_ITERATIONS_CEILING}`),
      );
    }
  });

  it('lets gd with tolerance 0 and 10,000,000 iterations end early (the stall test) at an unreachable target', () => {
    const p = problem();
    const res = solve(gd, p, restPose(p.skeleton), { maxIterations: MAX_ITERATIONS_CEILING, tolerance: 0 });
    expect(res.status).toBe('unreachable');
    expect(res.iterations).toBeLessThan(100_000);
    expect(res.error).toBeCloseTo(7, 9);
  });

  it('lets gd with a fixed α that oscillates end as stalled, not at the ceiling', () => {
    const p = createProblem({ skeleton: ballChain(2), effectors: [{ joint: 'end', target: [0.3, 0.4, 0] }] });
    const options = { maxIterations: MAX_ITERATIONS_CEILING, tolerance: 0, lineSearch: 'none', alpha: 0.9 } as const;
    const res = solve(gd, p, restPose(p.skeleton), options);
    expect(['stalled', 'converged', 'diverged']).toContain(res.status);
    expect(res.iterations).toBeLessThan(1_000_000);
  });
});

/** Every solver and form the project offers, by name, with its options. */
const FORMS: [string, string, Record<string, unknown>][] = [
  ['lm trust-region auto', 'lm', { form: 'trust-region', rotations: 'auto' }],
  ['lm trust-region euler', 'lm', { form: 'trust-region', rotations: 'euler' }],
  ['lm damped auto', 'lm', { form: 'damped', rotations: 'auto' }],
  ['lm damped euler', 'lm', { form: 'damped' }],
  ['gd', 'gd', {}],
  ['ccd leaf-to-root', 'ccd', {}],
  ['ccd root-to-leaf', 'ccd', { order: 'root-to-leaf' }],
  ['two-joint', 'two-joint', {}],
];

/** Solves with a state of our own, so that its nearest point can be read. */
function solveKeeping(kind: string, p: Problem, theta0: ArrayLike<number>, options: Record<string, unknown>) {
  const { solver } = getSolver(kind);
  const state = solver.init(p, theta0, options);
  const res = solve(solver, p, theta0, options, state);
  const nearest = (state as unknown as { nearest: number[] | number[][] | null }).nearest;
  return { ...res, nearest: nearest && ((Array.isArray(nearest[0]) ? nearest[0] : nearest) as number[]) };
}

describe('unreachable', () => {
  const clip = bvhClip('games105_walk60.bvh');
  const theta0 = poseAtFrame(clip, 0);
  const problem = () =>
    createProblem({
      skeleton: clip.skeleton,
      base: 'lShoulder',
      effectors: [{ joint: 'lWrist', target: [3, 3, 3] }],
    });
  const reach = reachability(problem(), theta0);

  it.each(FORMS)('is what %s says, with the nearest point, for a target beyond the arm', (_, kind, options) => {
    const res = solveKeeping(kind, problem(), theta0, options);
    expect(res.status).toBe('unreachable');
    expect(res.nearest).toBeCloseToArray(reach.nearest, 1e-9);
    expect(res.error).toBeCloseTo(reach.distance - reach.outer, 6);
  });

  it('is what gn says there too, its reason keeping how its undamped steps went (lesson 10)', () => {
    const p = problem();
    const st = gn.init(p, Float64Array.from(theta0));
    const res = solve(gn, p, Float64Array.from(theta0), {}, st);
    expect(res.status).toBe('unreachable');
    expect(st.nearest).toBeCloseToArray(reachability(problem(), theta0).nearest, 1e-9);
    expect(st.reason).toMatch(/no progress in \d+ iterations|the error rose|step is .* long/);
  });

  it('is said for a pinned base too, with the nearest point, by every solver that takes one', () => {
    const target: [number, number, number] = [0, 5, 0];
    const effectors = [{ joint: 'rWrist', target }];
    const planted = () => createProblem({ skeleton: clip.skeleton, base: 'lToeJoint_end', effectors });
    const near = reachability(planted(), theta0).nearest;
    for (const kind of SOLVER_KINDS.filter((k) => getSolver(k).pinnedBase)) {
      const res = solveKeeping(kind, planted(), theta0, { maxIterations: 2000 });
      expect(res.status, kind).toBe('unreachable');
      expect(res.nearest, kind).toBeCloseToArray(near, 1e-9);
    }
  });
});

describe('finite numbers', () => {
  it('refuses a target beyond ±MAX_COORDINATE, naming the limit', () => {
    expect(() => chainProblem(3, [-1e154, 1e154, 0])).toThrow(new RegExp(`MAX_COORDINATE = ${MAX_COORDINATE}`));
    const p = chainProblem(3, [1, 0, 0]);
    p.effectors[0].target = [2e9, 0, 0];
    for (const solver of [gd, gn, lm, ccd]) {
      expect(() => solver.init(p, restPose(p.skeleton)), solver.kind).toThrow(ProblemError);
    }
  });

  it('never returns a NaN error or θ for targets at ±MAX_COORDINATE on a short chain, from any solver', () => {
    for (const target of [
      [1e9, -1e9, 1e9],
      [-1e9, 0, 0],
      [0, 1e9, -1e9],
    ] as [number, number, number][]) {
      for (const kind of SOLVER_KINDS) {
        const p =
          kind === 'two-joint'
            ? createProblem({ skeleton: ballChain(2), base: 'joint0', effectors: [{ joint: 'end', target }] })
            : chainProblem(3, target);
        const res = solve(getSolver(kind).solver, p, restPose(p.skeleton), { maxIterations: 1000 });
        expect(Number.isFinite(res.error), `${kind} ${target}`).toBe(true);
        expect(Array.from(res.theta).every(Number.isFinite), `${kind} ${target}`).toBe(true);
        expect(['unreachable', 'diverged'], `${kind} ${target}`).toContain(res.status);
      }
    }
  });
});
