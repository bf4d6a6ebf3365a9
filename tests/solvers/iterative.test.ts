/**
 * What GD, GN and LM share: trace invariants, several effectors solved jointly, joint
 * limits, restarting a state in place, bad options and bad input.
 */
import { describe, expect, it } from 'vitest';
import '../test-utils';
import { createProblem } from '../../src/solvers/problem';
import { gd } from '../../src/solvers/gd';
import { gn } from '../../src/solvers/gn';
import { lm } from '../../src/solvers/lm';
import { record, solve } from '../../src/solvers/run';
import type { IterativeOptions, IterativeState, ResettableSolver } from '../../src/solvers/iterative';
import { createFkState, createSkeleton, ballJoint, forwardKinematics, restPose } from '../../src/kinematics';
import { ballChain } from './test-problems';

const solvers = [
  ['gd', gd],
  ['gn', gn],
  ['lm', lm],
] as [string, ResettableSolver<IterativeOptions, IterativeState>][];

/** A Y-shaped tree: a trunk, two 3-bone ball-joint arms. */
function yTree() {
  const arm = (side: string, x: number) => [
    { name: `${side}1`, parent: 'trunk', offset: [x, 1, 0] as [number, number, number], dofs: ballJoint('ZXY') },
    { name: `${side}2`, parent: `${side}1`, offset: [x, 1, 0] as [number, number, number], dofs: ballJoint('ZXY') },
    { name: `${side}3`, parent: `${side}2`, offset: [x, 1, 0] as [number, number, number], dofs: ballJoint('ZXY') },
    { name: `${side}End`, parent: `${side}3`, offset: [x, 1, 0] as [number, number, number] },
  ];
  return createSkeleton([
    { name: 'trunk', parent: null, offset: [0, 0, 0], dofs: ballJoint('ZXY') },
    ...arm('l', -0.5),
    ...arm('r', 0.5),
  ]);
}

describe('record (GD, GN, LM)', () => {
  for (const [name, solver] of solvers) {
    it(`${name}: events are in order, end iterations cleanly, hold independent θ copies and survive a JSON round trip`, () => {
      const problem = createProblem({ skeleton: ballChain(4), effectors: [{ joint: 'end', target: [1.5, 2, 0.5] }] });
      const trace = record(solver, problem, restPose(problem.skeleton), { maxIterations: 60 });
      const { events } = trace;
      expect(events[0].type).toBe('start');
      expect(events.at(-1)!.type).toBe('end');
      const end = events.at(-1)!;
      expect(end.type === 'end' ? end.status : null).toBe(trace.status);
      // Iterations never go back; each iteration 1…N has exactly one event that ends it.
      for (let i = 1; i < events.length; i++)
        expect(events[i].iteration).toBeGreaterThanOrEqual(events[i - 1].iteration);
      const ends = events
        .filter((e) => e.endsIteration && e.type !== 'start' && e.type !== 'end')
        .map((e) => e.iteration);
      expect(ends).toEqual(Array.from({ length: trace.iterations }, (_, k) => k + 1));
      // θ copies are independent of each other and of the solver.
      const before = events.map((e) => [...e.theta]);
      events[1].theta[0] = 1234;
      expect(events[0].theta[0]).not.toBe(1234);
      expect(events[2].theta[0]).toBe(before[2][0]);
      events[1].theta[0] = before[1][0];
      // Each event's error is the distance of its effector positions to the target.
      for (const e of events)
        expect(e.error).toBeCloseTo(
          Math.hypot(e.effectors[0][0] - 1.5, e.effectors[0][1] - 2, e.effectors[0][2] - 0.5),
          12,
        );
      // JSON round trip gives the same trace.
      expect(JSON.parse(JSON.stringify(trace))).toEqual(trace);
      expect(trace.dofNames.length).toBe(12);
    });
  }
});

describe('several effectors solved jointly', () => {
  for (const [name, solver] of solvers) {
    it(`${name}: reaches two targets with a shared trunk (stacked J, 6 × 21)`, () => {
      const skeleton = yTree();
      // Targets from a known pose, so an exact solution exists.
      const known = Float64Array.from({ length: skeleton.dofCount }, (_, i) => 0.4 * Math.sin(1.3 * i + 0.5));
      const fk = forwardKinematics(skeleton, known, createFkState(skeleton));
      const at = (j: string): [number, number, number] => {
        const k = skeleton.joints.findIndex((x) => x.name === j);
        return [fk.p[3 * k], fk.p[3 * k + 1], fk.p[3 * k + 2]];
      };
      const problem = createProblem({
        skeleton,
        effectors: [
          { joint: 'lEnd', target: at('lEnd') },
          { joint: 'rEnd', target: at('rEnd'), weight: 2 },
        ],
      });
      expect([problem.m, problem.n]).toEqual([6, 21]);
      const res = solve(solver, problem, restPose(skeleton), {
        tolerance: 1e-7,
        maxIterations: name === 'gd' ? 20000 : 100,
      });
      expect(res.status).toBe('converged');
      const out = forwardKinematics(skeleton, res.theta, createFkState(skeleton));
      const l = skeleton.joints.findIndex((x) => x.name === 'lEnd'),
        r = skeleton.joints.findIndex((x) => x.name === 'rEnd');
      expect(out.p.subarray(3 * l, 3 * l + 3)).toBeCloseToArray(at('lEnd'), 1e-7);
      expect(out.p.subarray(3 * r, 3 * r + 3)).toBeCloseToArray(at('rEnd'), 1e-7);
    });
  }
});

describe('joint limits', () => {
  for (const [name, solver] of solvers) {
    it(`${name}: every event's θ stays in [min, max] on a chain with tight limits`, () => {
      const lim = { min: -0.6, max: 0.6 };
      const skeleton = createSkeleton(
        Array.from({ length: 5 }, (_, i) => ({
          name: i === 4 ? 'end' : `j${i}`,
          parent: i - 1,
          offset: (i === 0 ? [0, 0, 0] : [1, 0, 0]) as [number, number, number],
          dofs: i === 4 ? [] : ballJoint('ZXY', [lim, lim, lim]),
        })),
      );
      const problem = createProblem({ skeleton, effectors: [{ joint: 'end', target: [-0.5, 2, 1] }] });
      const trace = record(solver, problem, restPose(skeleton), { maxIterations: 200 });
      for (const e of trace.events)
        for (const v of e.theta) {
          expect(v).toBeGreaterThanOrEqual(-0.6);
          expect(v).toBeLessThanOrEqual(0.6);
        }
      expect(JSON.stringify(trace)).not.toMatch(/NaN|Infinity/);
    });
  }
});

describe('reset', () => {
  for (const [name, solver] of solvers) {
    it(`${name}: restarting a state in place gives the same result as a fresh init`, () => {
      const problem = createProblem({ skeleton: ballChain(6), effectors: [{ joint: 'end', target: [2, 3, 1] }] });
      const theta0 = restPose(problem.skeleton);
      const state = solver.init(problem, theta0, {});
      solve(solver, problem, theta0, {}, state);
      problem.effectors[0].target = [1, -2, 3];
      solver.reset(state, theta0);
      const a = solve(solver, problem, theta0, {}, state);
      const b = solve(solver, problem, theta0, {});
      expect([a.status, a.iterations]).toEqual([b.status, b.iterations]);
      expect(Array.from(a.theta)).toEqual(Array.from(b.theta));
    });
  }
});

describe('bad input', () => {
  it('names the option or the entry that is wrong', () => {
    const problem = createProblem({ skeleton: ballChain(2), effectors: [{ joint: 'end', target: [1, 1, 0] }] });
    const theta0 = restPose(problem.skeleton);
    expect(() => lm.init(problem, theta0, { lambda0: -1 })).toThrow(/lm: option lambda0/);
    expect(() => lm.init(problem, theta0, { scaling: 'nope' as 'identity' })).toThrow(/option scaling/);
    expect(() => gd.init(problem, theta0, { alpha: 0 })).toThrow(/gd: option alpha/);
    expect(() => gn.init(problem, theta0, { rcond: 2 })).toThrow(/gn: option rcond/);
    expect(() => gn.init(problem, [0, 0], {})).toThrow(/θ₀ has 2 entries/);
    const bad = Float64Array.from(theta0);
    bad[3] = NaN;
    expect(() => lm.init(problem, bad, {})).toThrow(/θ₀\[3\] \(joint1\.Zrotation\) is not a finite number/);
  });
});
