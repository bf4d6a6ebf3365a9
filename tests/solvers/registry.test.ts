import { describe, expect, it } from 'vitest';
import '../test-utils';
import { ballJoint, createSkeleton, serialChain } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { solve } from '../../src/solvers/run';
import { getSolver, isSolverKind, listSolvers, SOLVER_KINDS, unsupportedReason } from '../../src/solvers/registry';

describe('getSolver', () => {
  it('maps every kind to its solver, whose kind matches', () => {
    for (const kind of SOLVER_KINDS) {
      const e = getSolver(kind);
      expect(e.kind).toBe(kind);
      expect(e.solver.kind).toBe(kind);
      expect(e.label.length).toBeGreaterThan(0);
      expect(typeof e.defaults().tolerance).toBe('number');
      expect(typeof e.defaults().maxIterations).toBe('number');
    }
    expect(listSolvers().map((e) => e.kind)).toEqual([...SOLVER_KINDS]);
  });

  it('refuses an unknown name, listing the known ones', () => {
    expect(() => getSolver('newton')).toThrow(/unknown solver "newton"; the solvers are two-joint, ccd, gd, gn, lm/);
    expect(isSolverKind('lm')).toBe(true);
    expect(isSolverKind('LM')).toBe(false);
  });

  it('gives defaults as fresh objects, so a caller cannot change them for others', () => {
    const a = getSolver('ccd').defaults();
    a.order = 'root-to-leaf';
    expect(getSolver('ccd').defaults().order).toBe('leaf-to-root');
  });

  it('solves a reachable target on a two-bone ball arm with every solver', () => {
    const sk = serialChain({ lengths: [1, 0.8], joint: 'ball' });
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0.4, 1.1, 0.5] }] });
    for (const e of listSolvers()) {
      const options = e.kind === 'gd' ? { maxIterations: 5000 } : { maxIterations: 500 };
      const res = solve(e.solver, problem, [0.1, 0.2, 0.3, 0.3, 0.2, 0.1], options);
      expect(res.status, e.kind).toBe('converged');
      expect(res.error, e.kind).toBeLessThan(1e-6);
    }
  });

  it('resets a used state to solve a moved target from the same start pose', () => {
    const sk = serialChain({ lengths: [1, 1, 1], joint: 'ball' });
    const problem = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [1, 1, 1] }] });
    const theta0 = new Float64Array(sk.dofCount).fill(0.1);
    for (const e of listSolvers().filter((x) => x.kind !== 'two-joint')) {
      const s = e.solver.init(problem, theta0);
      solve(e.solver, problem, theta0, undefined, s);
      problem.effectors[0].target = [0.5, -1, 1.5];
      e.reset(s, theta0);
      expect(s.iteration).toBe(0);
      expect(s.status).toBe('running');
      const again = solve(e.solver, problem, theta0, undefined, s);
      const fresh = solve(e.solver, problem, theta0);
      expect(again.error, e.kind).toBe(fresh.error);
      expect(Array.from(again.theta), e.kind).toEqual(Array.from(fresh.theta));
      problem.effectors[0].target = [1, 1, 1];
    }
  });
});

describe('unsupportedReason', () => {
  it('says why a solver cannot take a problem, and null when it can', () => {
    const sk = createSkeleton([
      {
        name: 'hips',
        parent: null,
        offset: [0, 0, 0],
        dofs: [
          { kind: 'translation', axis: 'X' },
          { kind: 'translation', axis: 'Y' },
          { kind: 'translation', axis: 'Z' },
          ...ballJoint(),
        ],
      },
      { name: 'leg', parent: 0, offset: [0, -1, 0], dofs: ballJoint() },
      { name: 'arm', parent: 0, offset: [0, 1, 0], dofs: ballJoint() },
      { name: 'fore', parent: 2, offset: [1, 0, 0], dofs: ballJoint() },
      { name: 'hand', parent: 3, offset: [1, 0, 0] },
    ]);
    const pinned = createProblem({ skeleton: sk, base: 'leg', effectors: [{ joint: 'hand', target: [0, 0, 0] }] });
    expect(unsupportedReason('two-joint', pinned)).toMatch(/ancestor/);
    expect(unsupportedReason('ccd', pinned)).toBeNull();
    expect(unsupportedReason('lm', pinned)).toBeNull();
    const short = createProblem({ skeleton: sk, base: 'fore', effectors: [{ joint: 'hand', target: [1, 1, 0] }] });
    expect(unsupportedReason('two-joint', short)).toMatch(/grandparent/);
    expect(
      unsupportedReason(
        'two-joint',
        createProblem({ skeleton: sk, base: 'arm', effectors: [{ joint: 'hand', target: [1, 1, 0] }] }),
      ),
    ).toBeNull();
  });
});
