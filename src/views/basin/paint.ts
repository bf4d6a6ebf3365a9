/**
 * The pixels of a convergence-basin map: one per start pose, written into an ImageData
 * that the view puts into a canvas of the map's own resolution (CSS scales it).
 */
import type { BasinMap } from '../../analysis/basin';
import { STATUS_CODES } from '../../analysis/status';
import { viridis, type Pixels } from '../../ui/theta-space/colormap';

/** Failure colours, apart from the iteration scale: readable on a projector and in grey. */
export const FAIL: Readonly<Record<string, readonly [number, number, number]>> = {
  stalled: [150, 150, 150],
  diverged: [179, 38, 30],
  'max-iterations': [30, 30, 30],
  unreachable: [230, 159, 0],
  running: [255, 255, 255],
};
/** FAIL by status code (STATUS_CODES' order), so the pixel loop reads colours by index. */
const FAIL_RGB = Uint8Array.from(STATUS_CODES.flatMap((st) => FAIL[st] ?? FAIL.running));
const CONVERGED = STATUS_CODES.indexOf('converged');

/**
 * The map's pixels: converged starts on the viridis scale by iterations (log, so 3 vs 6
 * differ as much as 30 vs 60; few = dark, so the basin's edge lights up where starts
 * struggle), failures in FAIL's colours. `top` is the shared scale's top, so equal
 * colours on both maps mean equal work. Image rows run top to bottom; θ_b grows upwards.
 */
export function paintBasin(img: Pixels, map: BasinMap, top: number): void {
  const { nx, ny, status, iterations } = map;
  if (img.width !== nx || img.height !== ny)
    throw new Error(`paintBasin: a ${nx} × ${ny} map needs a ${nx} × ${ny} image, got ${img.width} × ${img.height}`);
  const data = img.data;
  const logTop = Math.log1p(Math.max(1, top));
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const k = j * nx + i;
      const code = status[k];
      const o = 4 * ((ny - 1 - j) * nx + i);
      if (code === CONVERGED) {
        // c = 255 · log(1 + iterations) / log(1 + top), clamped to the table
        const c = 3 * Math.max(0, Math.min(255, Math.round((255 * Math.log1p(iterations[k])) / logTop)));
        data[o] = viridis[c];
        data[o + 1] = viridis[c + 1];
        data[o + 2] = viridis[c + 2];
      } else {
        const f = 3 * (code < STATUS_CODES.length ? code : STATUS_CODES.length - 1);
        data[o] = FAIL_RGB[f];
        data[o + 1] = FAIL_RGB[f + 1];
        data[o + 2] = FAIL_RGB[f + 2];
      }
      data[o + 3] = 255;
    }
  }
}
