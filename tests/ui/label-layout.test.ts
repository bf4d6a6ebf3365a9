import { describe, expect, it } from 'vitest';
import { layoutLabels } from '../../src/ui/label-layout';

const overlap = (a: { x: number; y: number }, b: { x: number; y: number }, w: number, h: number) =>
  a.x < b.x + w && b.x < a.x + w && a.y < b.y + h && b.y < a.y + h;

describe(layoutLabels, () => {
  it('puts a lone label above and to the right of its point', () => {
    const [at] = layoutLabels([{ x: 100, y: 100, w: 60, h: 20 }]);
    expect(at.x).toBeGreaterThan(100);
    expect(at.y + 20).toBeLessThan(100);
  });

  it('moves a label that would cover an earlier one to a free side', () => {
    // Two joints 20 px apart on a line, like a character's two feet seen from the front.
    const boxes = [
      { x: 100, y: 200, w: 90, h: 20 },
      { x: 120, y: 200, w: 90, h: 20 },
    ];
    const [a, b] = layoutLabels(boxes);
    expect(overlap(a, b, 90, 20)).toBe(false);
  });

  it('keeps four labels round one crowded point apart, and the first in its usual place', () => {
    const boxes = Array.from({ length: 4 }, () => ({ x: 300, y: 300, w: 50, h: 18 }));
    const at = layoutLabels(boxes);
    expect(at[0]).toEqual(layoutLabels([boxes[0]])[0]);
    for (let i = 0; i < 4; i++) for (let j = i + 1; j < 4; j++) expect(overlap(at[i], at[j], 50, 18)).toBe(false);
  });

  it('falls back to the usual place when every side is taken', () => {
    const boxes = Array.from({ length: 5 }, () => ({ x: 0, y: 0, w: 50, h: 18 }));
    const at = layoutLabels(boxes);
    expect(at[4]).toEqual(at[0]);
  });
});
