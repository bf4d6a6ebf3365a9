/**
 * Where to put the name labels beside points on screen so that they do not cover each
 * other: each label tries, in order, above-right of its point (the usual place), then
 * below-right, above-left and below-left, and takes the first spot that overlaps no
 * label already placed; labels are placed in the order given (the caller puts the
 * highlighted ones first). When every spot is taken it keeps the usual one. A handful
 * of labels, so the O(n²) test is nothing.
 */
export interface LabelBox {
  /** The point the label names, in CSS pixels. */
  readonly x: number;
  readonly y: number;
  /** The label's size in CSS pixels. */
  readonly w: number;
  readonly h: number;
}

/** Gap between the point and the label. */
const GAP = 10;

/** The top-left corner of each label (same order as `boxes`). */
export function layoutLabels(boxes: readonly LabelBox[]): { x: number; y: number }[] {
  const placed: { x: number; y: number; w: number; h: number }[] = [];
  return boxes.map((b) => {
    const spots = [
      { x: b.x + GAP, y: b.y - b.h - GAP / 2 },
      { x: b.x + GAP, y: b.y + GAP / 2 },
      { x: b.x - GAP - b.w, y: b.y - b.h - GAP / 2 },
      { x: b.x - GAP - b.w, y: b.y + GAP / 2 },
    ];
    const free = spots.find(
      (s) => !placed.some((p) => s.x < p.x + p.w && p.x < s.x + b.w && s.y < p.y + p.h && p.y < s.y + b.h),
    );
    const at = free ?? spots[0];
    placed.push({ x: at.x, y: at.y, w: b.w, h: b.h });
    return at;
  });
}
