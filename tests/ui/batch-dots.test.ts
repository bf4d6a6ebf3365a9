import { describe, expect, it } from 'vitest';
import { batchDotColour, batchDots, hexColour } from '../../src/views/lesson/batch-dots';
import type { BatchResult, BatchSolverStats } from '../../src/analysis/batch';
import type { SolveStatus } from '../../src/trace/trace';
import { palette } from '../../src/explain/palette';
import { methodColors } from '../../src/explain/method-colors';

function batch(status: Record<'ccd' | 'lm', SolveStatus[]>): BatchResult {
  const count = status.ccd.length;
  const targets = new Float64Array(3 * count).map((_, i) => i / 10);
  const solvers = (['ccd', 'lm'] as const).map(
    (kind) => ({ kind, status: status[kind] }) as unknown as BatchSolverStats,
  );
  return { count, seed: 1, targets, solvers };
}

describe(hexColour, () => {
  it('does read #rrggbb as 0xrrggbb', () => {
    expect(hexColour('#1b2230')).toBe(0x1b2230);
    expect(hexColour('#FFaa00')).toBe(0xffaa00);
  });

  it('does refuse anything but #rrggbb, naming it', () => {
    expect(() => hexColour('red')).toThrow(/"red".*#rrggbb/);
    expect(() => hexColour('#abc')).toThrow(/"#abc"/);
  });
});

describe(batchDots, () => {
  it('does give each target its colour as a string and as the same number, once per batch', () => {
    const b = batch({
      ccd: ['converged', 'max-iterations', 'max-iterations'],
      lm: ['converged', 'converged', 'stalled'],
    });
    const d = batchDots(b);
    expect(d.colours).toEqual([batchDotColour([]), batchDotColour(['ccd']), batchDotColour(['ccd', 'lm'])]);
    expect(d.colours).toEqual([palette.target, methodColors.ccd, palette.step]);
    expect(Array.from(d.rgb)).toEqual(d.colours.map(hexColour));
    expect(Array.from(d.points)).toEqual(Array.from(b.targets));
    expect(batchDots(b)).toBe(d);
  });
});
