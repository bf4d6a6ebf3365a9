import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import '../test-utils';
import { createSkeleton, serialChain, ballJoint, stretchDof } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { chainLinks, classifyDistance, classifyTarget, reachability, reachRadii } from '../../src/solvers/reachability';

describe('reachRadii', () => {
  it('gives r_out = Σ l and r_in = max(0, l_max − Σ others)', () => {
    expect(reachRadii([1, 0.5])).toEqual({ inner: 0.5, outer: 1.5 });
    expect(reachRadii([1, 1])).toEqual({ inner: 0, outer: 2 });
    expect(reachRadii([0.2, 3, 0.5])).toEqual({ inner: 2.3, outer: 3.7 });
    expect(reachRadii([])).toEqual({ inner: 0, outer: 0 });
  });

  it('uses the shortest length of the long link against the longest of the others', () => {
    // Link 1 stretches in [2, 4], link 0 is 1: r_in = 2 − 1, r_out = 1 + 4.
    expect(reachRadii([1, 2], [1, 4])).toEqual({ inner: 1, outer: 5 });
  });
});

describe('classifyDistance', () => {
  it('names each region of the workspace and its boundaries', () => {
    expect(classifyDistance(3, 0.5, 1.5, 1e-9)).toBe('unreachable-outside');
    expect(classifyDistance(1.5 + 1e-12, 0.5, 1.5, 1e-9)).toBe('boundary-outer');
    expect(classifyDistance(1, 0.5, 1.5, 1e-9)).toBe('reachable');
    expect(classifyDistance(0.5, 0.5, 1.5, 1e-9)).toBe('boundary-inner');
    expect(classifyDistance(0.2, 0.5, 1.5, 1e-9)).toBe('unreachable-inside');
    expect(classifyDistance(0, 0, 2, 1e-9)).toBe('boundary-inner');
  });
});

describe('classifyTarget', () => {
  it('gives the nearest reachable point on the sphere it falls outside or inside of', () => {
    const out = classifyTarget([1, 0, 0], [1, 0.5], [1, 0.5], [1, 4, 0]);
    expect(out.class).toBe('unreachable-outside');
    expect(out.solutions).toBe('none');
    expect(out.nearest).toBeCloseToArray([1, 1.5, 0], 1e-15);
    const inside = classifyTarget([0, 0, 0], [1, 0.5], [1, 0.5], [0, 0, 0.1]);
    expect(inside.class).toBe('unreachable-inside');
    expect(inside.nearest).toBeCloseToArray([0, 0, 0.5], 1e-15);
    const ok = classifyTarget([0, 0, 0], [1, 0.5], [1, 0.5], [0.3, 0.9, 0]);
    expect(ok).toMatchObject({ class: 'reachable', reachable: true, solutions: 'several' });
    expect(ok.nearest).toEqual([0.3, 0.9, 0]);
    expect(classifyTarget([0, 0, 0], [1, 0.5], [1, 0.5], [1.5, 0, 0]).solutions).toBe('one');
  });

  it('gives a target on the centre a direction from the fallback point, then +x, never NaN', () => {
    const withFallback = classifyTarget([0, 0, 0], [1, 0.5], [1, 0.5], [0, 0, 0], { fallback: [0, 2, 0] });
    expect(withFallback.nearest).toBeCloseToArray([0, 0.5, 0], 1e-15);
    const bare = classifyTarget([0, 0, 0], [1, 0.5], [1, 0.5], [0, 0, 0]);
    expect(bare.nearest).toBeCloseToArray([0.5, 0, 0], 1e-15);
  });

  it('puts the nearest point on the workspace for any target (property)', () => {
    const len = fc.double({ min: 0, max: 3, noNaN: true });
    const coord = fc.double({ min: -8, max: 8, noNaN: true });
    fc.assert(
      fc.property(fc.array(len, { minLength: 1, maxLength: 5 }), fc.tuple(coord, coord, coord), (l, x) => {
        const r = classifyTarget([0, 0, 0], l, l, x);
        const d = Math.hypot(...r.nearest);
        expect(d).toBeGreaterThanOrEqual(r.inner - 1e-9);
        expect(d).toBeLessThanOrEqual(r.outer + 1e-9);
        expect(r.nearest.every(Number.isFinite)).toBe(true);
      }),
      { seed: 42, numRuns: 300 },
    );
  });
});

describe('chainLinks', () => {
  it('measures pivot-to-pivot lengths of a serial chain, whatever its pose', () => {
    const sk = serialChain({ lengths: [1, 2, 0.5], joint: 'ball' });
    const p = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [1, 1, 1] }] });
    const theta = Float64Array.from({ length: sk.dofCount }, (_, i) => 0.3 * Math.sin(3 * i + 1));
    const links = chainLinks(p, theta);
    expect(links.min).toBeCloseToArray([1, 2, 0.5], 1e-14);
    expect(links.max).toBeCloseToArray([1, 2, 0.5], 1e-14);
    expect(links.pivots).toEqual([0, 1, 2]);
    expect(links.center).toEqual([0, 0, 0]);
  });

  it('starts at the base and merges links across joints that do not move', () => {
    const sk = createSkeleton([
      { name: 'root', parent: null, offset: [0, 0, 0], dofs: ballJoint() },
      { name: 'a', parent: 0, offset: [0, 1, 0], dofs: ballJoint() },
      { name: 'fixed', parent: 1, offset: [0, 1, 0] },
      { name: 'b', parent: 2, offset: [0, 1, 0], dofs: ballJoint() },
      { name: 'tip', parent: 3, offset: [0, 0.5, 0] },
    ]);
    const p = createProblem({ skeleton: sk, base: 'a', effectors: [{ joint: 'tip', target: [0, 3, 0] }] });
    const links = chainLinks(p);
    expect(links.center).toEqual([0, 1, 0]);
    expect(links.max).toBeCloseToArray([2, 0.5], 1e-15);
  });

  it('lets a moving stretch DOF lengthen and shorten its link', () => {
    const sk = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: ballJoint() },
      { name: 'b', parent: 0, offset: [1, 0, 0], dofs: [stretchDof([1, 0, 0], { min: -0.5, max: 1 }), ...ballJoint()] },
      { name: 'tip', parent: 1, offset: [0.5, 0, 0] },
    ]);
    const p = createProblem({
      skeleton: sk,
      includeTranslations: true,
      effectors: [{ joint: 'tip', target: [0, 0, 0] }],
    });
    const links = chainLinks(p);
    expect(links.min).toBeCloseToArray([0.5, 0.5], 1e-15);
    expect(links.max).toBeCloseToArray([2, 0.5], 1e-15);
    // Without the translation in the problem the bone keeps its length.
    const fixed = chainLinks(createProblem({ skeleton: sk, effectors: [{ joint: 'tip', target: [0, 0, 0] }] }));
    expect(fixed.max).toBeCloseToArray([1, 0.5], 1e-15);
  });
});

describe('reachability', () => {
  it('classifies targets against a two-bone arm, including its exact straight reach', () => {
    const sk = serialChain({ lengths: [1, 0.6], joint: 'ball' });
    const at = (target: [number, number, number]) =>
      reachability(createProblem({ skeleton: sk, effectors: [{ joint: 'end', target }] })).class;
    expect(at([0, 2, 0])).toBe('unreachable-outside');
    expect(at([0, 1.6, 0])).toBe('boundary-outer');
    expect(at([0, 1, 0.5])).toBe('reachable');
    expect(at([0.4, 0, 0])).toBe('boundary-inner');
    expect(at([0, 0, 0])).toBe('unreachable-inside');
  });

  it('measures a pinned-base path through the common ancestor', () => {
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
      { name: 'foot', parent: 1, offset: [0, -1, 0], dofs: ballJoint() },
      { name: 'arm', parent: 0, offset: [0, 1, 0], dofs: ballJoint() },
      { name: 'hand', parent: 3, offset: [1, 0, 0] },
    ]);
    const p = createProblem({ skeleton: sk, base: 'foot', effectors: [{ joint: 'hand', target: [0, 0, 0] }] });
    const links = chainLinks(p);
    // foot → leg (1), leg → arm through the hips (2), arm → hand (1).
    expect(links.center).toEqual([0, -2, 0]);
    expect(links.max).toBeCloseToArray([1, 2, 1], 1e-15);
  });
});
