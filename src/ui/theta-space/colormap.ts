/**
 * Colour maps for the landscape and the basin map, as 256-entry RGB lookup tables.
 * 'viridis' (sequential, perceptually uniform, readable in grey and by most colour-blind
 * viewers) is sampled at its published control points and interpolated in RGB.
 */
const VIRIDIS: readonly [number, number, number][] = [
  [68, 1, 84],
  [72, 35, 116],
  [64, 67, 135],
  [52, 94, 141],
  [41, 120, 142],
  [32, 144, 140],
  [34, 167, 132],
  [68, 190, 112],
  [121, 209, 81],
  [189, 222, 38],
  [253, 231, 37],
];

function lut(stops: readonly [number, number, number][]): Uint8ClampedArray {
  const out = new Uint8ClampedArray(256 * 3);
  for (let i = 0; i < 256; i++) {
    const t = (i / 255) * (stops.length - 1);
    const k = Math.min(stops.length - 2, Math.floor(t));
    const u = t - k;
    for (let c = 0; c < 3; c++) out[3 * i + c] = Math.round(stops[k][c] * (1 - u) + stops[k + 1][c] * u);
  }
  return out;
}

export const viridis = lut(VIRIDIS);

/** '#rrggbb' of entry t ∈ [0, 1] of a table (for legends drawn as CSS gradients). */
export function lutCss(table: Uint8ClampedArray, t: number): string {
  const i = Math.max(0, Math.min(255, Math.round(t * 255)));
  const h = (v: number) => v.toString(16).padStart(2, '0');
  return `#${h(table[3 * i])}${h(table[3 * i + 1])}${h(table[3 * i + 2])}`;
}

/** What a colour-mapped image is written into: an ImageData, or anything with its shape (tests). */
export interface Pixels {
  readonly data: Uint8ClampedArray;
  readonly width: number;
  readonly height: number;
}
