/**
 * A landscape's colours: F at every grid node through a 256-entry RGB lookup table on a
 * log scale, as RGBA bytes in image order (ImageData's layout). The table is the
 * caller's (the page's viridis), so the worker can colour a landscape without knowing
 * the page's palette, and the page only puts the bytes into a canvas.
 */

/** Entries of a lookup table: 256 colours × RGB. */
export const TABLE_LENGTH = 256 * 3;

/**
 * Colours node (i, j) by log F between a floor and the maximum (see contours.isoLevels
 * for why log):  t = (log max(F, floor) − log max(F_min, floor)) / (log F_max − log floor),
 * entry round(255 t) of `table`. Image rows run top to bottom and θ_b grows upwards, so
 * grid row j is image row ny − 1 − j. A flat landscape is one colour, never NaN.
 */
export function logHeatmap(
  out: Uint8ClampedArray,
  values: ArrayLike<number>,
  nx: number,
  ny: number,
  min: number,
  max: number,
  table: ArrayLike<number>,
): Uint8ClampedArray {
  if (out.length !== 4 * nx * ny || values.length !== nx * ny)
    throw new Error(
      `logHeatmap: a ${nx} × ${ny} grid needs ${nx * ny} values and ${4 * nx * ny} bytes, got ${values.length} and ${out.length}`,
    );
  if (table.length !== TABLE_LENGTH)
    throw new Error(`logHeatmap: the colour table needs ${TABLE_LENGTH} entries (256 × RGB), got ${table.length}`);
  // floor = max(F_max · 10⁻⁶, smallest double): an exact zero at the solution does not give −∞.
  const floor = Math.max(max * 1e-6, Number.MIN_VALUE);
  const l0 = Math.log(Math.max(min, floor)),
    l1 = Math.log(Math.max(max, floor * 1.0001));
  const span = l1 > l0 ? l1 - l0 : 0;
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const F = values[j * nx + i];
      // A NaN or negative F (the objective never gives one) takes the floor's colour.
      const v = Math.log(F > floor ? F : floor);
      const t = span > 0 ? (v - l0) / span : 0;
      const c = 3 * Math.max(0, Math.min(255, Math.round(t * 255)));
      const o = 4 * ((ny - 1 - j) * nx + i);
      out[o] = table[c];
      out[o + 1] = table[c + 1];
      out[o + 2] = table[c + 2];
      out[o + 3] = 255;
    }
  }
  return out;
}
