/**
 * The mapping between the θ plane of two DOFs and the pixels of a plot area, shared
 * by the θ-space panel and the basin map: θ_a runs left to right, θ_b bottom to top.
 * A full turn [−π, π] of a rotation wraps, so an iterate at 200° is drawn at −160°.
 */
export interface PlotRect {
  x: number;
  y: number;
  w: number;
  h: number;
}

export class Plane {
  constructor(
    public rect: PlotRect,
    public ranges: readonly [readonly [number, number], readonly [number, number]],
    /** Per axis: the period to wrap by (2π for a full-turn rotation), or 0 for none. */
    public periods: readonly [number, number] = [0, 0],
  ) {}

  /** θ wrapped into the axis's range when the axis is periodic. */
  wrap(axis: 0 | 1, v: number): number {
    const P = this.periods[axis];
    if (!(P > 0)) return v;
    const lo = this.ranges[axis][0];
    return lo + ((((v - lo) % P) + P) % P);
  }

  px(a: number): number {
    const [lo, hi] = this.ranges[0];
    return this.rect.x + ((this.wrap(0, a) - lo) / (hi - lo)) * this.rect.w;
  }

  py(b: number): number {
    const [lo, hi] = this.ranges[1];
    return this.rect.y + this.rect.h - ((this.wrap(1, b) - lo) / (hi - lo)) * this.rect.h;
  }

  /** Pixels per radian (or metre) along each axis. */
  scale(): [number, number] {
    return [
      this.rect.w / (this.ranges[0][1] - this.ranges[0][0]),
      this.rect.h / (this.ranges[1][1] - this.ranges[1][0]),
    ];
  }

  /** θ at a pixel, or null outside the plot area. */
  theta(x: number, y: number): [number, number] | null {
    const { rect } = this;
    if (x < rect.x || x > rect.x + rect.w || y < rect.y || y > rect.y + rect.h) return null;
    const [a0, a1] = this.ranges[0],
      [b0, b1] = this.ranges[1];
    return [a0 + ((x - rect.x) / rect.w) * (a1 - a0), b0 + ((rect.y + rect.h - y) / rect.h) * (b1 - b0)];
  }

  /** True when a segment crosses a wrap seam (drawn as two pieces: it is not broken). */
  jumps(a0: number, b0: number, a1: number, b1: number): boolean {
    return (
      Math.abs(this.px(a1) - this.px(a0)) > this.rect.w / 2 || Math.abs(this.py(b1) - this.py(b0)) > this.rect.h / 2
    );
  }
}

/** 2π when the range is a full turn of a rotation (so its ends are the same pose), else 0. */
export function periodOf(range: readonly [number, number], rotation: boolean): number {
  return rotation && Math.abs(range[1] - range[0] - 2 * Math.PI) < 1e-9 ? 2 * Math.PI : 0;
}

/** Tick values for an axis: multiples of π/2 for angles spanning ≥ π, else about 5 round numbers. */
export function ticks(lo: number, hi: number, angle: boolean): number[] {
  if (angle && hi - lo >= Math.PI - 1e-9) {
    const out: number[] = [];
    for (let k = Math.ceil(lo / (Math.PI / 2) - 1e-9); k * (Math.PI / 2) <= hi + 1e-9; k++) out.push(k * (Math.PI / 2));
    return out;
  }
  const raw = (hi - lo) / 5;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? mag * 10;
  const out: number[] = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-12; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
  return out;
}

/** An angle in degrees for an axis label (the UI's unit; the core stays in radians). */
export function degrees(v: number): string {
  return `${Math.round((v * 180) / Math.PI)}°`;
}
