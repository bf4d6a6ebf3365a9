import { describe, expect, it } from 'vitest';
import '../test-utils';
import {
  checkExpect,
  cursorOf,
  fkLeafToRootTrace,
  fkRootToLeafTrace,
  lookupValue,
  parseLesson,
  parseLiveRef,
  parseValuePath,
  runStep,
  type LessonTrace,
  type StepRun,
} from '../../src/lessons';
import { lessonSolver } from '../../src/lessons/solvers';
import { planarArm, serialChain } from '../../src/kinematics';

const header = '---\nid: t\ntitle: T\nsummary: S\norder: 1\n---\n';
function steps(...yaml: string[]) {
  const { lesson, issues } = parseLesson(
    header + yaml.map((y) => `\`\`\`yaml\n${y}\n\`\`\`\n\ntext\n`).join('\n---\n'),
    't.md',
  );
  expect(issues).toEqual([]);
  return lesson!.steps;
}

describe('fkRootToLeafTrace', () => {
  it("gives each joint's p and Q as the planar sums of lengths and angles", () => {
    const l = [1, 2, 0.5];
    const th = [0.3, -0.7, 1.1];
    const t = fkRootToLeafTrace(planarArm(l), Float64Array.from(th));
    expect(t.events.map((e) => e.type)).toEqual(['start', 'fk-joint', 'fk-joint', 'fk-joint', 'fk-joint']);
    let x = 0,
      y = 0,
      phi = 0;
    for (let i = 0; i < 3; i++) {
      phi += th[i];
      x += l[i] * Math.cos(phi);
      y += l[i] * Math.sin(phi);
      const e = t.events[i + 2];
      expect(e.p as number[]).toBeCloseToArray([x, y, 0], 1e-14);
      // Q_{i+1} is R_z(θ_0 + … + θ_{i+1}); the end joint has no DOF so it keeps Q_2.
      const total = i < 2 ? phi + th[i + 1] : phi;
      expect(e.Q as number[]).toBeSameRotation([0, 0, Math.sin(total / 2), Math.cos(total / 2)], 1e-14);
    }
  });

  it('recovers R_i = Q_parentᵀ Q_i and gives R_i^j = Q_jᵀ Q_i', () => {
    const th = [0.4, 0.5, -0.2];
    const t = fkRootToLeafTrace(planarArm([1, 1, 1]), Float64Array.from(th), 1);
    for (const e of t.events.slice(1)) expect(e.Rrecovered as number[]).toBeSameRotation(e.R as number[], 1e-14);
    // Joint 3 relative to joint 1: R_z(θ_2) (joint 3 has no DOF of its own).
    expect(t.events[4].Rrel as number[]).toBeSameRotation([0, 0, Math.sin(th[2] / 2), Math.cos(th[2] / 2)], 1e-14);
    expect(t.events[2].Rrel as number[]).toBeSameRotation([0, 0, 0, 1], 1e-15);
  });
});

describe('fkLeafToRootTrace', () => {
  it('ends at the same point as root-to-leaf FK, x = p_k + Q_k x₀', () => {
    const sk = serialChain({ lengths: [1, 0.7, 0.4], joint: 'ball', order: 'ZXY' });
    const th = Float64Array.from({ length: sk.dofCount }, (_, k) => 0.3 * Math.sin(k + 1));
    const t = fkLeafToRootTrace(sk, th, 3, [0.1, 0.2, 0.3]);
    expect(t.events).toHaveLength(5);
    expect(t.events.at(-1)!.x as number[]).toBeCloseToArray(t.summary.xRootToLeaf as number[], 1e-14);
    // Each step is x ← l + R x: it starts where the previous step ended.
    for (let k = 2; k < t.events.length; k++) expect(t.events[k].xBefore).toEqual(t.events[k - 1].x);
  });
});

describe('cursorOf', () => {
  const trace: LessonTrace = {
    kind: 'solve',
    summary: { solver: 'ccd', status: 'converged', iterations: 2 },
    events: [
      { type: 'start', iteration: 0, endsIteration: true },
      { type: 'ccd-joint', iteration: 1, endsIteration: false },
      { type: 'ccd-joint', iteration: 1, endsIteration: true },
      { type: 'ccd-joint', iteration: 2, endsIteration: false },
      { type: 'ccd-joint', iteration: 2, endsIteration: true },
      { type: 'end', iteration: 2, endsIteration: true },
    ],
  };
  it('counts iterations, events and events of one type from the start', () => {
    expect(cursorOf(trace, { granularity: 'iteration', count: 0 })).toBe(0);
    expect(cursorOf(trace, { granularity: 'iteration', count: 1 })).toBe(2);
    expect(cursorOf(trace, { granularity: 'iteration', count: 2 })).toBe(4);
    expect(cursorOf(trace, { granularity: 'iteration', count: 9 })).toBe(5);
    expect(cursorOf(trace, { granularity: 'event', count: 3 })).toBe(3);
    expect(cursorOf(trace, { granularity: 'ccd-joint', count: 3 })).toBe(3);
    expect(cursorOf(trace, { granularity: 'ccd-joint', count: 'end' })).toBe(5);
  });
  it('names the event types there are when asked for one that is missing', () => {
    expect(() => cursorOf(trace, { granularity: 'lm-trial', count: 1 })).toThrow(
      'no "lm-trial" events in this ccd trace (expected iteration, event, or one of its event types: start, ccd-joint, end)',
    );
  });
});

describe('runStep', () => {
  it('records a solve deterministically and shares it between steps with the same problem', () => {
    const [a, b] = steps(
      'scene: { chain: { bones: [{ length: 1 }, { length: 1 }] } }\npose: [20, 20]\ntarget: [1, 1, 0]\nsolver: { kind: lm }\nrun: { count: 1 }',
      'run: { count: end }',
    );
    const cache = new Map<string, StepRun>();
    const ra = runStep(a, { solvers: lessonSolver, cache });
    const rb = runStep(b, { solvers: lessonSolver, cache });
    expect(rb.trace).toBe(ra.trace);
    expect(ra.cursor).toBeLessThan(rb.cursor);
    const again = runStep(a, { solvers: lessonSolver });
    expect(JSON.stringify(again.trace.events)).toBe(JSON.stringify(ra.trace.events));
    expect(ra.trace.summary.status).toBe('converged');
    expect(ra.problem!.n).toBe(2);
  });

  it("passes the options that have no default: GN's pseudoinverse and LM's rotations", () => {
    const arm =
      'scene: { chain: { bones: [{ length: 1 }, { length: 1 }, { length: 1 }] } }\npose: [20, 20, 20]\ntarget: [1, 1, 0]';
    const [gnRight, lmLocal] = steps(
      `${arm}\nsolver: { kind: gn, pseudoinverse: right }\nrun: { count: 1 }`,
      `${arm}\nsolver: { kind: lm, rotations: euler }\nrun: { count: end }`,
    );
    const events = runStep(gnRight, { solvers: lessonSolver }).trace.events;
    const first = events.find((e) => e.type === 'gn-iteration');
    expect(first?.pseudoinverse).toBe('right');
    expect(runStep(lmLocal, { solvers: lessonSolver }).trace.summary.status).toBe('converged');
  });

  it('converts the pose from degrees, and a stretch DOF in metres', () => {
    const [s] = steps(
      'scene: { chain: { bones: [{ length: 1, stretch: [0, 1] }, { length: 1 }] } }\npose: { joint0.Zrotation: 90, joint1.stretch: 0.5 }\nrun: { trace: fk }',
    );
    const r = runStep(s);
    expect(r.skeleton.dofs.map((d) => d.name)).toEqual(['joint0.Zrotation', 'joint1.stretch', 'joint1.Zrotation']);
    expect(Array.from(r.theta0)).toBeCloseToArray([Math.PI / 2, 0.5, 0], 1e-15);
    // The stretched first bone is 1.5 long and points up.
    expect(r.trace.events[2].p as number[]).toBeCloseToArray([0, 1.5, 0], 1e-15);
  });
});

describe('checkExpect', () => {
  const trace: LessonTrace = {
    kind: 'solve',
    summary: { solver: 'lm', status: 'converged', iterations: 3, other: [1, 2] },
    events: [
      { type: 'start', error: 1, lambda: 1 },
      { type: 'lm-trial', error: 0.5, lambda: 2, accepted: false, theta: [0.1, 0.2] },
      { type: 'lm-trial', error: 0.5, lambda: 0.5, accepted: true, theta: [0.1, 0.25] },
    ],
  };
  it('passes when every assertion holds', () => {
    expect(
      checkExpect(
        {
          status: ['converged', 'stalled'],
          iterations: { min: 3, max: 3 },
          events: 3,
          event: 'lm-trial',
          error: { atMost: 0.5, atLeast: 0.5 },
          at: {
            accepted: true,
            'theta[1]': { near: 0.25, tol: 1e-12 },
            theta: [0.1, 0.25],
            lambda: { atMost: 'error' },
          },
          shrinks: ['lambda'],
          nonIncreasing: ['error'],
        },
        trace,
        2,
      ),
    ).toEqual([]);
  });
  it('reports each assertion that fails at its own field', () => {
    const faults = checkExpect(
      { grows: ['lambda'], at: { accepted: true, 'other[5]': 1 }, error: { below: 'nope' } },
      trace,
      1,
    );
    expect(faults.map((f) => f.path.join('.'))).toEqual(['expect.error', 'expect.at.accepted', 'expect.at.other[5]']);
    expect(faults[2].message).toContain('other has 2 entries, so [5] is past its end');
    expect(checkExpect({ shrinks: ['lambda'] }, trace, 1)[0].message).toContain(
      'lambda went from 1 (event 0) to 2, expected it to shrink',
    );
  });
});

describe('parseValuePath', () => {
  it('reads names, fields and indices, and refuses anything else', () => {
    expect(parseValuePath('theta[2]')).toEqual(['theta', 2]);
    expect(parseValuePath(' effectors[0][1] ')).toEqual(['effectors', 0, 1]);
    expect(parseValuePath('options.lambda0')).toEqual(['options', 'lambda0']);
    for (const bad of ['', '2x', 'a[', 'a[-1]', 'a..b', 'a b', 'a[x]']) expect(parseValuePath(bad)).toBeUndefined();
  });
  it('reads formats after a bar', () => {
    expect(parseLiveRef('theta[1] | deg')).toEqual({ path: ['theta', 1], filter: 'deg', digits: undefined });
    expect(parseLiveRef('rho | 2')).toEqual({ path: ['rho'], filter: undefined, digits: 2 });
    expect(parseLiveRef('rho | furlongs')).toMatch(/unknown format "furlongs"/);
  });
});

describe('lookupValue', () => {
  it("prefers the event's field and falls back to the trace's", () => {
    const t: LessonTrace = {
      kind: 'solve',
      events: [{ type: 'start', p: [1, 2, 3] }],
      summary: { solver: 'lm', status: 'converged', iterations: 0, p: 'no', end: [4, 5, 6] },
    };
    expect(lookupValue(t, 0, ['p', 1])).toEqual({ found: true, value: 2 });
    expect(lookupValue(t, 0, ['end', 2])).toEqual({ found: true, value: 6 });
    expect(lookupValue(t, 0, ['q']).found).toBe(false);
  });

  it("names an event the cursor has passed through a solve's events, and a race contestant's pose", () => {
    const [solve, race] = steps(
      'scene: { chain: { bones: [{ length: 1 }, { length: 1 }] } }\npose: [0, 90]\ntarget: [1.5, 0.5, 0]\n' +
        'solver: { kind: ccd }\nrun: { count: end }',
      'race: { solvers: [{ kind: ccd }, { kind: lm }] }\nrun: { trace: race, count: 1 }',
    );
    const s = runStep(solve, { solvers: lessonSolver });
    const first = s.trace.events[0].error;
    expect(lookupValue(s.trace, s.cursor, ['events', 0, 'error'])).toEqual({ found: true, value: first });
    const r = runStep(race, { solvers: lessonSolver });
    const lm = r.trace.events[1].lm as { theta: number[] };
    expect(lookupValue(r.trace, 1, ['lm', 'theta'])).toEqual({ found: true, value: lm.theta });
    expect(lm.theta).toHaveLength(2);
  });
});
