import { describe, expect, it } from 'vitest';
import { checkLesson, type LessonIssue } from '../../src/lessons';
import { lessonSolver } from '../../src/lessons/solvers';
import { MAX_LESSON_ITERATIONS } from '../../src/lessons/limits';

const FRONT = '---\nid: t\ntitle: T\nsummary: S\norder: 1\n---\n\n';

/** The faults of a one-step lesson whose YAML block (starting on line 9) holds `yaml`. */
function faults(yaml: string): string[] {
  const { issues } = checkLesson(`${FRONT}\`\`\`yaml\n${yaml}\n\`\`\`\n\nA step.\n`, 'l.md', { solvers: lessonSolver });
  return issues.map((i: LessonIssue) => `${i.line}: ${i.path.join('.')}: ${i.message}`);
}

const CHAIN = 'scene:\n  chain:\n    bones: [{ length: 1 }, { length: 1 }]';
const BEYOND = 'beyond ±1000000000 (MAX_COORDINATE), the largest coordinate kinelab accepts';

describe('checkLesson on values beyond MAX_COORDINATE', () => {
  it('does refuse a bone length of 1e308 at the bones line, naming the limit', () => {
    const f = faults(
      'scene:\n  chain:\n    bones: [{ length: 1e308 }, { length: 1e308 }, { length: 1e308 }]\n' + 'run: { trace: fk }',
    );
    expect(f).toContain(`11: scene.chain.bones.0.length: ${BEYOND}`);
    expect(f.join('\n')).not.toMatch(/Infinity|NaN/);
  });

  it('does refuse a target, an effector point and a pose value beyond the limit at their own lines', () => {
    expect(faults(`${CHAIN}\ntarget: [1e308, 0, 0]\nrun: { trace: solve, count: end }`)).toEqual([
      `12: target.0: ${BEYOND}`,
    ]);
    const point = 'effector:\n  joint: joint1\n  point: [0, 2e9, 0]';
    expect(faults(`${CHAIN}\n${point}\ntarget: [1, 0, 0]\nsolver: { kind: ccd }`)).toEqual([
      `14: effector.point.1: ${BEYOND}`,
    ]);
    expect(faults(`${CHAIN}\npose: [0, -1e12]\nrun: { trace: fk }`)).toEqual([`12: pose.1: ${BEYOND}`]);
  });
});

describe('checkLesson on the work of a lesson solve', () => {
  it('does refuse maxIterations over MAX_LESSON_ITERATIONS at its line', () => {
    const f = faults(`${CHAIN}\ntarget: [1, 1, 0]\nsolver:\n  kind: gd\n  maxIterations: ${MAX_LESSON_ITERATIONS + 1}`);
    expect(f).toEqual([
      `15: solver.maxIterations: at most ${MAX_LESSON_ITERATIONS} iterations in a lesson ` +
        '(MAX_LESSON_ITERATIONS: every event is kept in memory)',
    ]);
  });

  it("does report an option value the solver refuses at that option's line, not as an internal error", () => {
    expect(faults(`${CHAIN}\ntarget: [1, 1, 0]\nsolver:\n  kind: gd\n  alpha: -1`)).toEqual([
      '15: solver.alpha: option alpha must be a positive number, got -1',
    ]);
  });

  it("does report a solver option a race contestant was given at the contestant's option", () => {
    const f = faults(
      `${CHAIN}\ntarget: [1, 1, 0]\nrun: { trace: race }\nrace:\n  solvers:\n    - { kind: ccd }\n` +
        '    - kind: gd\n      backtrack: 2',
    );
    expect(f).toEqual(['18: race.solvers.1.backtrack: option backtrack must be in (0, 1), got 2']);
  });
});
