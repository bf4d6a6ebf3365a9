import { describe, expect, it } from 'vitest';
import { checkLesson, formatIssue } from '../../src/lessons';
import { lessonSolver } from '../../src/lessons/solvers';
import { signChanges, stepNormAt } from '../../src/lessons/expect-course';
import type { LessonTrace } from '../../src/lessons/trace';

const ARM = 'scene: { chain: { bones: [{ name: shoulder, length: 1 }, { name: elbow, length: 1 }], end: hand } }';

/** A one-step lesson: the arm, then `yaml`, and its expect; the faults as lesson check prints them. */
function faults(yaml: string, expectYaml: string): string[] {
  const fence = '```';
  const text =
    `---\nid: t\ntitle: t\nsummary: t\norder: 1\n---\n\n${fence}yaml\n${ARM}\n${yaml}\n` +
    `expect:\n${expectYaml}\n${fence}\n\nA step.\n`;
  return checkLesson(text, 't.md', { solvers: lessonSolver }).issues.map(formatIssue);
}

// The stretched arm: GN's first step is about 204 rad long; the error then wanders.
const GN = 'pose: [0, 0.5]\ntarget: [1.2, 1, 0]\nsolver: { kind: gn, maxIterations: 50 }';
// GD with too large a step: the error rises and falls, iteration after iteration.
const GD = 'pose: [10, 20]\ntarget: [1, 1.2, 0]\nsolver: { kind: gd, lineSearch: none, alpha: 1.2, maxIterations: 10 }';
const RACE =
  'pose: [10, 20]\ntarget: [1, 1.2, 0]\n' +
  'race: { solvers: [{ kind: lm }, { kind: gn }, { kind: gd, maxIterations: 2000 }] }\n' +
  'run: { trace: race, count: end }';

describe('checkExpect stepNorm', () => {
  it('passes when ‖Δθ‖ at the cursor satisfies the comparator', () => {
    expect(faults(`${GN}\nrun: { count: 1 }`, '  stepNorm: { above: 200, below: 210 }')).toEqual([]);
  });

  it('fails at expect.stepNorm with the norm it found', () => {
    expect(faults(`${GN}\nrun: { count: 1 }`, '  stepNorm: { below: 10 }')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`^t\.md:\d+: expect\.stepNorm: ‖Δθ‖ is 203\.\d+,` +
            String.raw` expected below 10` +
            String.raw` \(at event 1 of \d+, iteration 1, gn-iteration\)$`,
        ),
      ),
    ]);
  });

  it('fails at the start, which has no step', () => {
    expect(faults(`${GN}\nrun: { count: 0 }`, '  stepNorm: { below: 10 }')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`expect\.stepNorm: no step at the cursor \(at event 0 of \d+,` +
            String.raw` iteration 0, start\): move the cursor past the start$`,
        ),
      ),
    ]);
  });
});

describe('checkExpect maxStepNorm', () => {
  it('passes when the largest ‖Δθ‖ up to the cursor satisfies the comparator', () => {
    expect(faults(`${GN}\nrun: { count: 3 }`, '  maxStepNorm: { above: 200 }')).toEqual([]);
  });

  it('fails at expect.maxStepNorm, naming the event of the largest step', () => {
    expect(faults(`${GN}\nrun: { count: 3 }`, '  maxStepNorm: { atMost: 1 }')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`expect\.maxStepNorm: the largest ‖Δθ‖ is 203\.\d+, expected` +
            String.raw` at most 1 \(at event 1; up to at event 3 of`,
        ),
      ),
    ]);
  });

  it('applies to solve steps only', () => {
    expect(faults(RACE, '  maxStepNorm: { atMost: 1 }')).toEqual([
      expect.stringMatching(/expect\.maxStepNorm: a race trace has no maxStepNorm; it applies to solve steps/),
    ]);
  });
});

describe('checkExpect nonIncreasing', () => {
  it('passes up to the cursor while the error has only fallen', () => {
    expect(faults(`${GD}\nrun: { count: 0 }`, '  nonIncreasing: [error, { value: error, over: cursor }]')).toEqual([]);
  });

  it("fails over the whole solve, whatever the cursor, at the entry's value", () => {
    expect(faults(`${GD}\nrun: { count: 0 }`, '  nonIncreasing: [{ value: error, over: solve }]')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`^t\.md:\d+: expect\.nonIncreasing\[0\]\.value: error rose from` +
            String.raw` 1\.00048 \(event 0\) to 2\.47378 \(event 1\)$`,
        ),
      ),
    ]);
  });
});

describe('checkExpect oscillation', () => {
  it("counts the sign changes of the error's changes: rises and falls in turn", () => {
    const exactly6 = '  oscillation: { value: error, of: change, atLeast: 6, atMost: 6 }';
    expect(faults(`${GD}\nrun: { count: 10 }`, exactly6)).toEqual([]);
  });

  it('fails at expect.oscillation.atLeast with the count it found', () => {
    expect(faults(`${GD}\nrun: { count: 10 }`, '  oscillation: { value: error, of: change, atLeast: 7 }')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`expect\.oscillation\.atLeast: the changes of error` +
            String.raw` changed sign 6 times` +
            String.raw` up to the cursor, expected at least 7 \(at event 10 of`,
        ),
      ),
    ]);
  });

  it('fails at expect.oscillation.atMost, and a value that never changes sign has 0', () => {
    expect(faults(`${GD}\nrun: { count: 10 }`, '  oscillation: { value: error, atMost: 0 }')).toEqual([]);
    expect(faults(`${GD}\nrun: { count: 10 }`, '  oscillation: { value: dTheta, atMost: 1 }')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`expect\.oscillation\.atMost: dTheta changed sign \d+` +
            String.raw` times up to the cursor, expected at most 1`,
        ),
      ),
    ]);
  });

  it('needs a bound, and a value name', () => {
    expect(faults(`${GD}\nrun: { count: 10 }`, '  oscillation: { value: error }')).toEqual([
      expect.stringMatching(/expect\.oscillation: say how many sign changes: atLeast, atMost or both$/),
    ]);
    expect(faults(`${GD}\nrun: { count: 10 }`, '  oscillation: { value: "theta[", atLeast: 1 }')).toEqual([
      expect.stringMatching(/expect\.oscillation\.value: "theta\[" is not a value name$/),
    ]);
  });
});

describe('signChanges', () => {
  // Stand-in traces with one field v per event: signChanges reads nothing else.
  const trace = (values: unknown[]) =>
    ({
      kind: 'fk' as const,
      summary: {},
      events: values.map((v) => ({ type: 'x', v })),
    }) as unknown as LessonTrace;

  it('skips zeros and counts opposite signs of successive entries', () => {
    expect(signChanges(trace([1, 0, -1, -2, 0, 3]), 5, 'v', 'value')).toBe(2);
  });

  it('counts a list turning back (negative dot product) as a change, a right angle not', () => {
    expect(
      signChanges(
        trace([
          [1, 0],
          [0, 1],
          [0, 2],
        ]),
        2,
        'v',
        'value',
      ),
    ).toBe(0);
    expect(
      signChanges(
        trace([
          [1, 0],
          [-1, 0.2],
          [-1, 0.1],
          [1, 0],
        ]),
        3,
        'v',
        'value',
      ),
    ).toBe(2);
  });

  it('with of: change, counts the turns of the differences', () => {
    expect(signChanges(trace([3, 1, 2, 0, 0, 1]), 5, 'v', 'change')).toBe(3);
  });
});

describe('stepNormAt', () => {
  it('takes θ_k − θ_{k−1} where the event has no dTheta, and nothing at the start', () => {
    const events = [
      { type: 'start', theta: [0, 0] },
      { type: 'ccd-joint', theta: [3, 4] },
    ];
    const trace = { kind: 'solve' as const, summary: {}, events } as unknown as LessonTrace;
    expect(stepNormAt(trace, 0)).toBeUndefined();
    expect(stepNormAt(trace, 1)).toBeCloseTo(5, 12);
  });
});

describe('checkExpect finishOrder', () => {
  it("passes when each group finishes strictly before the next on the race's axis", () => {
    expect(faults(RACE, '  finishOrder: [[lm, gn], gd]')).toEqual([]);
  });

  it('fails at the entry that finished too early', () => {
    expect(faults(RACE, '  finishOrder: [gd, lm]')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`^t\.md:\d+: expect\.finishOrder\[1\]: lm \(iteration position \d+\)` +
            String.raw` did not finish after gd \(iteration position \d+\)$`,
        ),
      ),
    ]);
  });

  it('names an unknown contestant, and refuses a solve step', () => {
    expect(faults(RACE, '  finishOrder: [lm, ccd]')).toEqual([
      expect.stringMatching(/expect\.finishOrder\[1\]: "ccd" is not a contestant \(they are lm, gn, gd\)$/),
    ]);
    expect(faults(`${GN}\nrun: { count: 1 }`, '  finishOrder: [lm, gn]')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`expect\.finishOrder: a solve trace has no contestants;` +
            String.raw` finishOrder applies to race and batch steps$`,
        ),
      ),
    ]);
  });

  it('orders a batch by mean iterations of the converged solves', () => {
    const batch =
      'pose: [10, 20]\ntarget: [1, 1.2, 0]\nrace: { solvers: [{ kind: lm }, { kind: ccd }], targets: 10 }\n' +
      'run: { trace: batch, count: end }';
    expect(faults(batch, '  finishOrder: [lm, ccd]')).toEqual([]);
    expect(faults(batch, '  finishOrder: [ccd, lm]')).toEqual([
      expect.stringMatching(
        new RegExp(
          String.raw`expect\.finishOrder\[1\]: lm \(mean iterations [\d.]+\) did not` +
            String.raw` finish after ccd \(mean iterations [\d.]+\)$`,
        ),
      ),
    ]);
  });
});
