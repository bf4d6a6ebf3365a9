import { describe, expect, it } from 'vitest';
import '../test-utils';
import { mixedChain, planarArm, restPose, type Skeleton } from '../../src/kinematics';
import { createProblem, type Problem } from '../../src/solvers/problem';
import { solve } from '../../src/solvers/run';
import { getSolver } from '../../src/solvers/registry';
import { chainLinks, classifyPlanar, hingePlane, reachability } from '../../src/solvers/reachability';
import { seededRandom } from './test-problems';

type Vec3 = [number, number, number];

/** Every solver and form the project offers, by name, with its options (as in outcome.test.ts). */
const FORMS: [string, string, Record<string, unknown>][] = [
  ['lm trust-region auto', 'lm', { form: 'trust-region', rotations: 'auto' }],
  ['lm trust-region euler', 'lm', { form: 'trust-region', rotations: 'euler' }],
  ['lm damped auto', 'lm', { form: 'damped', rotations: 'auto' }],
  ['lm damped euler', 'lm', { form: 'damped' }],
  ['gd', 'gd', {}],
  ['gn', 'gn', {}],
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

/** The sweep's planar.bvh: three unit Z hinges along x, at 10°, 20°, 30°. */
function planar(): { skeleton: Skeleton; theta0: Float64Array } {
  const skeleton = planarArm([1, 1, 1]);
  const theta0 = restPose(skeleton);
  for (let k = 0; k < theta0.length; k++) theta0[k] = (10 * (k + 1) * Math.PI) / 180;
  return { skeleton, theta0 };
}

/** Three hinges about the tilted axis (0, 1, 1)/√2, bones with a component along it, off the origin. */
function tilted(): Skeleton {
  const axis: Vec3 = [0, 1, 1];
  return mixedChain(
    [
      { type: 'hinge', axis, bone: [1, 0.3, 0.3] },
      { type: 'hinge', axis, bone: [0.8, -0.2, 0.1] },
      { type: 'hinge', axis, bone: [0.5, 0, 0] },
    ],
    { base: [0.2, -0.1, 0.4] },
  );
}

describe('hingePlane', () => {
  it('gives the common axis, the effector plane and the in-plane link lengths |P l|', () => {
    const s = Math.SQRT1_2;
    const plane = hingePlane(
      [
        [0, 1, 1],
        [0, -2, -2],
      ],
      [
        [0, 0, 0],
        [1, 0.3, 0.3],
        [1.5, 0.3, 0.3],
      ],
    );
    expect(plane!.axis).toBeCloseToArray([0, s, s], 1e-15);
    expect(plane!.height).toBeCloseTo(0.6 * s, 14);
    expect(plane!.lengths).toBeCloseToArray([1, 0.5], 1e-15);
  });

  it('is null when two hinge axes are not parallel, or there is none', () => {
    expect(
      hingePlane(
        [
          [0, 0, 1],
          [0, 1e-6, 1],
        ],
        [
          [0, 0, 0],
          [1, 0, 0],
          [2, 0, 0],
        ],
      ),
    ).toBeNull();
    expect(hingePlane([], [[0, 0, 0]])).toBeNull();
  });
});

describe('classifyPlanar', () => {
  const plane = { axis: [0, 0, 1] as Vec3, height: 2, lengths: [1, 0.5] };

  it('projects a target off the plane onto it, clamped radially to the annulus r_in ≤ ρ ≤ r_out', () => {
    const above = classifyPlanar([0, 0, 0], plane, [1, 0, 5]);
    expect(above).toMatchObject({ class: 'unreachable-off-plane', reachable: false, solutions: 'none' });
    expect(above.offPlane).toBeCloseTo(3, 15);
    expect(above.nearest).toBeCloseToArray([1, 0, 2], 1e-15);
    expect(classifyPlanar([0, 0, 0], plane, [0, 3, 1]).nearest).toBeCloseToArray([0, 1.5, 2], 1e-15);
    expect(classifyPlanar([0, 0, 0], plane, [0.1, 0, 2]).nearest).toBeCloseToArray([0.5, 0, 2], 1e-15);
  });

  it('keeps an in-plane target within the annulus reachable, and gives an on-axis target a direction', () => {
    expect(classifyPlanar([0, 0, 0], plane, [0.6, 0.6, 2])).toMatchObject({
      class: 'reachable',
      reachable: true,
      offPlane: 0,
    });
    const onAxis = classifyPlanar([0, 0, 0], plane, [0, 0, 7], { fallback: [0, 2, 2] });
    expect(onAxis.nearest).toBeCloseToArray([0, 0.5, 2], 1e-15);
    expect(classifyPlanar([0, 0, 0], plane, [0, 0, 7]).nearest.every(Number.isFinite)).toBe(true);
  });
});

describe('chainLinks', () => {
  it('finds the plane of a chain of parallel hinges at its start pose, and none for ball joints', () => {
    const { skeleton, theta0 } = planar();
    const p = createProblem({ skeleton, effectors: [{ joint: 'end', target: [1, 1, 1] }] });
    expect(chainLinks(p, theta0).plane).toMatchObject({ axis: [0, 0, 1], height: 0 });
    const balls = mixedChain([
      { type: 'ball', bone: 1 },
      { type: 'ball', bone: 1 },
    ]);
    expect(
      chainLinks(createProblem({ skeleton: balls, effectors: [{ joint: 'end', target: [1, 1, 1] }] })).plane,
    ).toBeNull();
  });

  it('takes no plane when a stretchable bone moves', () => {
    const skeleton = mixedChain([
      { type: 'hinge', axis: 'Z', bone: 1, stretch: true },
      { type: 'hinge', axis: 'Z', bone: 1 },
    ]);
    const p = createProblem({ skeleton, includeTranslations: true, effectors: [{ joint: 'end', target: [1, 1, 1] }] });
    expect(chainLinks(p).plane).toBeNull();
  });
});

describe('unreachable', () => {
  const { skeleton, theta0 } = planar();
  const problem = (kind: string, target: Vec3) =>
    createProblem({
      skeleton,
      base: kind === 'two-joint' ? 'joint1' : undefined,
      effectors: [{ joint: 'end', target }],
    });

  it.each(FORMS)("is what %s says, with the nearest point, for a target off the hinges' plane", (_, kind, options) => {
    const res = solveKeeping(kind, problem(kind, [1, 1, 1]), theta0, options);
    expect(res.status).toBe('unreachable');
    expect(res.nearest).toBeCloseToArray(reachability(problem(kind, [1, 1, 1]), theta0).nearest, 1e-9);
    expect(res.nearest).toBeCloseToArray([1, 1, 0], 1e-9);
    expect(res.error).toBeCloseTo(1, 6);
  });

  it.each(FORMS.filter(([, kind]) => kind !== 'two-joint'))(
    'is what %s says for an in-plane target beyond the in-plane reach of tilted hinges',
    (_, kind, options) => {
      const sk = tilted();
      const links = chainLinks(createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0, 0, 0] }] }));
      const { axis, lengths } = links.plane!;
      const outer = lengths.reduce((a, b) => a + b, 0);
      // In the plane, radially 1.03 r_out from the axis along x: inside the 3D reach Σ‖l‖, outside the annulus.
      const x: Vec3 = [links.center[0] + 1.03 * outer, links.center[1], links.center[2]];
      const h = axis[0] * x[0] + axis[1] * x[1] + axis[2] * x[2] - links.plane!.height;
      const target: Vec3 = [x[0] - h * axis[0], x[1] - h * axis[1], x[2] - h * axis[2]];
      const p = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target }] });
      const reach = reachability(p);
      expect(reach.class).toBe('unreachable-outside');
      const res = solveKeeping(kind, p, restPose(sk), { ...options, maxIterations: 2000 });
      expect(res.status).toBe('unreachable');
      expect(res.nearest).toBeCloseToArray(reach.nearest, 1e-9);
      // Gauss–Newton stops where its undamped steps left it, not at the nearest pose (lesson 10).
      if (kind !== 'gn') expect(res.error).toBeCloseTo(reach.distance - outer, 5);
    },
  );

  it('is not said for random in-plane targets within the annulus, by the reach test or a solver', () => {
    const sk = tilted();
    const links = chainLinks(createProblem({ skeleton: sk, effectors: [{ joint: 'end', target: [0, 0, 0] }] }));
    const { axis, lengths, height } = links.plane!;
    const outer = lengths.reduce((a, b) => a + b, 0);
    const lift = height - (axis[0] * links.center[0] + axis[1] * links.center[1] + axis[2] * links.center[2]);
    const o = links.center.map((c, i) => c + lift * axis[i]);
    // u, v: an orthonormal basis of the plane.
    const u: Vec3 = [1, 0, 0];
    const v: Vec3 = [axis[1] * u[2] - axis[2] * u[1], axis[2] * u[0] - axis[0] * u[2], axis[0] * u[1] - axis[1] * u[0]];
    const rand = seededRandom(12);
    for (let t = 0; t < 200; t++) {
      const rho = outer * (0.02 + 0.96 * rand()),
        phi = 2 * Math.PI * rand();
      const target = o.map((c, i) => c + rho * (Math.cos(phi) * u[i] + Math.sin(phi) * v[i])) as Vec3;
      const p = createProblem({ skeleton: sk, effectors: [{ joint: 'end', target }] });
      expect(reachability(p).reachable, `${target}`).toBe(true);
      if (t % 10 === 0) {
        for (const kind of ['lm', 'ccd']) {
          const res = solve(getSolver(kind).solver, p, restPose(sk), { maxIterations: 2000 });
          expect(res.status, `${kind} ${target}`).not.toBe('unreachable');
        }
      }
    }
  });
});
