import { describe, expect, it } from 'vitest';
import { legendItems } from '../../../src/views/playground/legend';
import { palette } from '../../../src/explain/palette';

const texts = (items: ReturnType<typeof legendItems>) => items.map((i) => i.text);

describe('legendItems', () => {
  it('names the effector and the target in IK mode, and the overlays switched on', () => {
    const items = legendItems({ mode: 'ik', solver: 'lm', overlays: ['residual', 'jacobian'], ellipsoidStep: 0.5 });
    expect(texts(items)).toEqual(['effector f(θ)', 'target x̃', '−r = x̃ − f(θ)', 'columns of J']);
    expect(items[0].colour).toBe(palette.effector);
  });

  it('leaves out J’s columns for a method without J and names CCD’s vectors', () => {
    const items = legendItems({ mode: 'ik', solver: 'ccd', overlays: ['jacobian'], ellipsoidStep: 0.5 });
    expect(texts(items)).toEqual(['effector f(θ)', 'target x̃', 'e: joint → effector', 't: joint → target']);
  });

  it('shows no target in FK mode, the ellipsoid’s step, and the workspace on a line of its own', () => {
    const overlays = ['manipulability', 'workspace', 'residual'] as const;
    const items = legendItems({ mode: 'fk', solver: 'lm', overlays: [...overlays], ellipsoidStep: 0.25 });
    expect(texts(items)).toEqual([
      'effector f(θ)',
      'ellipsoid: f + JΔθ for ‖Δθ‖ ≤ 0.25 rad',
      'reachable band',
      'unreachable (outside, inner hole); joint limits ignored',
    ]);
    expect(items.map((i) => i.lineBefore ?? false)).toEqual([false, false, true, false]);
  });
});
