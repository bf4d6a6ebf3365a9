import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  batchTrace,
  builtInClip,
  buildScene,
  checkExpect,
  clipTrace,
  contestantName,
  eulerOrderOf,
  fkRootToLeafTrace,
  parseLesson,
  raceTrace,
  runStep,
  StateError,
  type LessonStep,
  type NamedContestant,
} from '../../src/lessons';
import { lessonSolver } from '../../src/lessons/solvers';
import { createSkeleton, ballJoint, hingeJoint, planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { getSolver } from '../../src/solvers/registry';
import { humanoidSkeleton } from '../../src/motion/humanoid';
import { poseAtFrame, readBvh } from '../../src/bvh';

const header = '---\nid: t\ntitle: T\nsummary: S\norder: 1\n---\n';
function steps(...yaml: string[]): LessonStep[] {
  const { lesson, issues } = parseLesson(
    header + yaml.map((y) => `\`\`\`yaml\n${y}\n\`\`\`\n\ntext\n`).join('\n---\n'),
    't.md',
  );
  expect(issues).toEqual([]);
  return lesson!.steps;
}

function stateError(f: () => unknown): StateError {
  try {
    f();
  } catch (err) {
    if (err instanceof StateError) return err;
    throw err;
  }
  throw new Error('expected a StateError');
}

const contestants = (kinds: ('ccd' | 'gd' | 'gn' | 'lm')[]): NamedContestant[] =>
  kinds.map((kind) => ({
    kind,
    name: kind,
    spec: { kind },
    solver: getSolver(kind).solver,
    reset: getSolver(kind).reset,
  }));

describe('buildScene', () => {
  it('builds the humanoid at θ = 0 from scene.character', () => {
    const s = buildScene({ character: 'humanoid' });
    expect(s.skeleton).toBe(humanoidSkeleton());
    expect(s.end).toBeUndefined();
    expect(Array.from(s.theta).every((v) => v === 0)).toBe(true);
  });

  it('reads a built-in clip without a loader, and gives θ of the frame asked for', () => {
    const s = buildScene({ bvh: { builtin: 'walk', frame: 9 } });
    const clip = readBvh(builtInClip('walk').bvh);
    expect(s.frame).toBe(9);
    expect(s.clip!.frameTime).toBeCloseTo(1 / 30, 15);
    expect(Array.from(s.theta)).toEqual(Array.from(poseAtFrame(clip, 9)));
  });

  it('refuses two scene kinds at once, or a bvh with neither or both of file and builtin', () => {
    expect(
      stateError(() =>
        buildScene({
          character: 'humanoid',
          chain: { bones: [{ length: 1, joint: 'hinge' }], direction: 'X', end: 'end' },
        }),
      ).message,
    ).toBe('set one of chain, bvh and character, not chain and character (set the others to null)');
    expect(stateError(() => buildScene({ bvh: { frame: 0 } })).message).toMatch(/^missing: file .* or builtin/);
    expect(stateError(() => buildScene({ bvh: { file: 'a.bvh', builtin: 'walk', frame: 0 } })).path).toEqual([
      'scene',
      'bvh',
    ]);
    const past = stateError(() => buildScene({ bvh: { builtin: 'wave', frame: 100000 } }));
    expect(past.path).toEqual(['scene', 'bvh', 'frame']);
  });
});

describe('eulerOrderOf', () => {
  it("reads a ball joint's order and gives null for anything that is not three distinct principal axes", () => {
    const sk = createSkeleton([
      { name: 'a', parent: null, offset: [0, 0, 0], dofs: ballJoint('XZY') },
      { name: 'b', parent: 0, offset: [1, 0, 0], dofs: hingeJoint('Z') },
      {
        name: 'c',
        parent: 1,
        offset: [1, 0, 0],
        dofs: [
          { kind: 'rotation', axis: 'X' },
          { kind: 'rotation', axis: 'X' },
          { kind: 'rotation', axis: 'Y' },
        ],
      },
    ]);
    expect(sk.joints.map(eulerOrderOf)).toEqual(['XZY', null, null]);
  });
});

describe('fkRootToLeafTrace', () => {
  it("tells each joint's kind, order, DOFs and where they start in θ, and positions by name", () => {
    const sk = humanoidSkeleton();
    const t = fkRootToLeafTrace(sk, new Float64Array(sk.dofCount));
    const arm = t.events[1 + sk.joints.findIndex((j) => j.name === 'LeftArm')];
    expect(arm).toMatchObject({
      jointKind: 'ball',
      eulerOrder: 'ZXY',
      dofStart: 24,
      jointDofs: ['LeftArm.Zrotation', 'LeftArm.Xrotation', 'LeftArm.Yrotation'],
    });
    expect(t.events[1]).toMatchObject({ jointKind: 'free', dofStart: 0 });
    expect(t.summary).toMatchObject({ jointCount: 27, dofCount: 69 });
    // In the T-pose a joint's position is the sum of the offsets on its path.
    const position = t.summary.position as Record<string, number[]>;
    expect(position.LeftHand_end).toBeCloseToArray([0.89, 0.46, 0], 1e-14);
    expect((t.summary.parents as (string | null)[]).slice(0, 3)).toEqual([null, 'Hips', 'Spine']);
  });
});

describe('clipTrace', () => {
  it('gives one event per frame with its time, θ and FK positions', () => {
    const clip = builtInClip('walk');
    const t = clipTrace(clip.skeleton, clip);
    expect(t.events).toHaveLength(clip.frameCount);
    expect(t.events.map((e) => e.type).slice(0, 2)).toEqual(['start', 'frame']);
    expect(t.events[30].time).toBeCloseTo(1, 12);
    expect(t.summary.fps).toBeCloseTo(30, 9);
    expect(t.summary.frames).toBe(t.events);
    const fk = fkRootToLeafTrace(clip.skeleton, clip.pose(12));
    expect((t.events[12].position as Record<string, number[]>).RightToe).toBeCloseToArray(
      (fk.summary.position as Record<string, number[]>).RightToe,
      1e-15,
    );
  });

  it('leaves out time when the loader does not know the frame time', () => {
    const clip = builtInClip('wave');
    const t = clipTrace(clip.skeleton, { frameCount: 2, pose: (f) => clip.pose(f) });
    expect(t.events[1].time).toBeUndefined();
    expect(t.summary.frameTime).toBeUndefined();
  });
});

describe('raceTrace', () => {
  const arm = planarArm([1, 1, 1]);
  const problem = createProblem({ skeleton: arm, effectors: [{ joint: 3, target: [1, 1.5, 0] }] });

  it('aligns every contestant on one axis, each at its last event with measure ≤ x', () => {
    const t = raceTrace(problem, new Float64Array(3), contestants(['ccd', 'lm']), 'iteration');
    const { race } = t;
    expect(race!.entries.map((e) => e.kind)).toEqual(['ccd', 'lm']);
    const longest = Math.max(...race!.entries.map((e) => e.trace.iterations));
    expect(t.events).toHaveLength(longest + 1);
    // The start: both at |(3, 0) − (1, 1.5)| = 2.5.
    expect(t.events[0]).toMatchObject({ type: 'start', x: 0 });
    expect((t.events[0].ccd as { error: number }).error).toBeCloseTo(2.5, 12);
    for (const [x, e] of t.events.entries()) {
      const c = e.ccd as { iteration: number; event: number; error: number; done: boolean };
      const entry = race!.entries[0];
      expect(c.iteration).toBeLessThanOrEqual(x);
      expect(c.error).toBe(entry.trace.events[c.event].error);
      expect(c.done).toBe(x >= entry.trace.iterations);
    }
    // The figure draws the first contestant.
    const last = t.events.at(-1)!;
    expect(last.theta).toEqual(Array.from(race!.entries[0].trace.events.at(-1)!.theta));
  });

  it('ranks converged contestants by work done and the rest by final error', () => {
    const far = createProblem({ skeleton: arm, effectors: [{ joint: 3, target: [3, 3, 0] }] });
    const t = raceTrace(far, new Float64Array(3), contestants(['gn', 'lm']), 'function');
    // Out of reach: GN diverges, LM stops at the stretched arm, √18 − 3 from the target.
    expect((t.events[0].lm as { finalError: number }).finalError).toBeCloseTo(Math.sqrt(18) - 3, 6);
    expect(t.summary.ranking).toEqual(['lm', 'gn']);
    const easy = raceTrace(problem, new Float64Array(3), contestants(['gd', 'gn']), 'function');
    expect(easy.summary.ranking).toEqual(['gn', 'gd']);
  });
});

describe('batchTrace', () => {
  it("keeps running success rates that end at the batch's own", () => {
    const arm = planarArm([1, 1]);
    const problem = createProblem({ skeleton: arm, effectors: [{ joint: 2, target: [1, 1, 0] }] });
    const t = batchTrace(problem, new Float64Array(2), contestants(['ccd', 'lm']), 30, 7);
    expect(t.events).toHaveLength(31);
    const stats = t.batch!.solvers;
    const last = t.events[30] as Record<
      string,
      { successRate: number; converged: number; counts: Record<string, number>; meanIterations: number }
    >;
    expect(last.ccd.successRate).toBeCloseTo(stats[0].successRate, 15);
    expect(last.lm.meanIterations).toBeCloseTo(stats[1].meanIterations, 12);
    const total = Object.values(last.ccd.counts).reduce((a, b) => a + b, 0);
    expect(total).toBe(30);
    for (let k = 1; k <= 30; k++) {
      const e = t.events[k] as Record<string, { converged: number; successRate: number }>;
      expect(e.lm.successRate).toBeCloseTo(e.lm.converged / k, 15);
    }
  });
});

describe('contestantName', () => {
  it('uses the name, or the kind with _ for -', () => {
    expect(contestantName({ kind: 'two-joint' })).toBe('two_joint');
    expect(contestantName({ kind: 'gd', name: 'gd_fixed' })).toBe('gd_fixed');
  });
});

describe('runStep', () => {
  const chain = 'scene: { chain: { bones: [{ length: 1 }, { length: 1 }] } }\npose: [10, 20]\ntarget: [1, 1, 0]';

  it("runs a race over race.solvers, with each contestant's options, and ignores solver", () => {
    const [a, b] = steps(
      `${chain}\nsolver: { kind: gn }\nrace: { solvers: [{ kind: gd, name: gd_fixed, lineSearch: none, alpha: 0.1 }, { kind: lm }] }\nrun: { trace: race, count: 2 }`,
      'solver: { kind: ccd }\nrun: { count: end }',
    );
    const cache = new Map();
    const ra = runStep(a, { solvers: lessonSolver, cache });
    expect(runStep(b, { solvers: lessonSolver, cache }).trace).toBe(ra.trace);
    expect(ra.trace.summary.contestants).toEqual(['gd_fixed', 'lm']);
    expect(ra.trace.race!.entries[0].trace.options).toMatchObject({ lineSearch: 'none', alpha: 0.1 });
    expect(ra.cursor).toBe(2);
    expect(
      checkExpect({ at: { 'gd_fixed.iteration': 2, 'lm.error': { below: 'gd_fixed.error' } } }, ra.trace, ra.cursor),
    ).toEqual([]);
  });

  it("reports a race's faults at the contestant's field", () => {
    const [dup] = steps(`${chain}\nrace: { solvers: [{ kind: lm }, { kind: lm }] }\nrun: { trace: race }`);
    expect(stateError(() => runStep(dup, { solvers: lessonSolver }))).toMatchObject({
      path: ['race', 'solvers', 1, 'kind'],
    });
    const [opt] = steps(`${chain}\nrace: { solvers: [{ kind: lm, alfa: 1 }] }\nrun: { trace: race }`);
    const e = stateError(() => runStep(opt, { solvers: lessonSolver }));
    expect(e.path).toEqual(['race', 'solvers', 0, 'alfa']);
    expect(e.message).toMatch(/^unknown option for lm/);
    const [none] = steps(`${chain}\nrun: { trace: batch }`);
    expect(stateError(() => runStep(none, { solvers: lessonSolver })).path).toEqual(['race']);
  });

  it('plays a clip only from a BVH scene', () => {
    const [s] = steps(`${chain}\nrun: { trace: clip }`);
    expect(stateError(() => runStep(s)).path).toEqual(['run', 'trace']);
    const [w] = steps('scene: { bvh: { builtin: wave } }\nrun: { trace: clip, count: 3 }');
    const r = runStep(w);
    expect(r.cursor).toBe(3);
    expect(r.trace.events[3].frame).toBe(3);
  });
});

describe('checkExpect', () => {
  it('compares null and lists of names exactly', () => {
    const sk = humanoidSkeleton();
    const t = fkRootToLeafTrace(sk, new Float64Array(sk.dofCount));
    expect(
      checkExpect(
        {
          at: {
            'parents[0]': null,
            jointDofs: [
              'Hips.Xposition',
              'Hips.Yposition',
              'Hips.Zposition',
              'Hips.Zrotation',
              'Hips.Xrotation',
              'Hips.Yrotation',
            ],
          },
        },
        t,
        1,
      ),
    ).toEqual([]);
    const faults = checkExpect({ at: { 'parents[1]': null, joints: ['Hips', 'Spine'] } }, t, 1);
    expect(faults.map((f) => f.message)).toEqual([
      'parents[1] is "Hips", expected null (at event 1 of 27, fk-joint)',
      expect.stringMatching(/^joints is \["Hips", "Spine", "Chest", .*expected \["Hips", "Spine"\]/),
    ]);
  });

  it('says where a race keeps its statuses', () => {
    const arm = planarArm([1, 1]);
    const t = raceTrace(
      createProblem({ skeleton: arm, effectors: [{ joint: 2, target: [1, 1, 0] }] }),
      new Float64Array(2),
      contestants(['lm']),
      'iteration',
    );
    expect(checkExpect({ status: 'converged' }, t, 0)[0].message).toBe(
      "a race trace has no status; it applies to solve steps (a contestant's is at.<name>.status, e.g. lm.status)",
    );
  });
});
