/**
 * The landscape as pixels and iso-lines, for the θ-space panel: the heat map is one
 * pixel per grid node (the panel's canvas has the grid's size and CSS scales it), and
 * the iso-lines are SVG path data in grid coordinates (an SVG whose viewBox is the grid
 * scales them, so a resize redraws nothing).
 */
import type { Landscape } from '../../analysis/landscape';
import { viridis, type Pixels } from './colormap';

/**
 * Colours node (i, j) by log F between a floor and the maximum (see contours.isoLevels
 * for why log): t = (log max(F, floor) − log max(min, floor)) / (log max − log floor).
 * Image rows run top to bottom; θ_b grows upwards, so row j is image row ny − 1 − j.
 */
export function paintLandscape(img: Pixels, land: Landscape): void {
  const { nx, ny, values, min, max } = land;
  if (img.width !== nx || img.height !== ny) throw new Error(`paintLandscape: a ${nx} × ${ny} landscape needs a ${nx} × ${ny} image, got ${img.width} × ${img.height}`);
  const data = img.data;
  // floor = max(F_max · 10⁻⁶, smallest double): an exact zero at the solution does not give −∞.
  const floor = Math.max(max * 1e-6, Number.MIN_VALUE);
  const l0 = Math.log(Math.max(min, floor)), l1 = Math.log(Math.max(max, floor * 1.0001));
  const span = l1 > l0 ? l1 - l0 : 0;
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const F = values[j * nx + i];
      // A NaN or negative F (never produced by the objective) gets the floor's colour.
      const v = Math.log(F > floor ? F : floor);
      const t = span > 0 ? (v - l0) / span : 0;
      const c = 3 * Math.max(0, Math.min(255, Math.round(t * 255)));
      const o = 4 * ((ny - 1 - j) * nx + i);
      data[o] = viridis[c]; data[o + 1] = viridis[c + 1]; data[o + 2] = viridis[c + 2]; data[o + 3] = 255;
    }
  }
}

/** Grid coordinates to 2 decimals: a hundredth of a grid cell, far below a pixel. */
const fmt = (v: number) => String(Math.round(v * 100) / 100);

/**
 * SVG path data for iso-line segments (x0, y0, x1, y1 in grid coordinates, as
 * contours.isoSegments gives them), y flipped so that θ_b grows upwards in a viewBox of
 * "0 0 (nx − 1) (ny − 1)". Every third level is `major` (drawn brighter), as before.
 */
export function isoPathData(levels: readonly ArrayLike<number>[], ny: number): { major: string; minor: string } {
  const major: string[] = [], minor: string[] = [];
  const top = ny - 1;
  levels.forEach((seg, k) => {
    const out = k % 3 === 2 ? major : minor;
    for (let s = 0; s + 3 < seg.length; s += 4) out.push(`M${fmt(seg[s])} ${fmt(top - seg[s + 1])}L${fmt(seg[s + 2])} ${fmt(top - seg[s + 3])}`);
  });
  return { major: major.join(''), minor: minor.join('') };
}
