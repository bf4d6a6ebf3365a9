/**
 * The θ-space panel's drawing layers over the plot area: the heat map (a canvas of one
 * pixel per grid node, scaled by CSS), the iso-lines (SVG in grid coordinates) and the
 * overlay SVG for the solver's path, and the drawing of a landscape into the first two.
 */
import type { Landscape } from '../../analysis/landscape';
import { el } from '../el';

const SVG_NS = 'http://www.w3.org/2000/svg';

export interface LandscapeLayers {
  readonly base: HTMLCanvasElement;
  readonly iso: SVGSVGElement;
  readonly isoMinor: SVGPathElement;
  readonly isoMajor: SVGPathElement;
  readonly overlay: SVGSVGElement;
}

export function createLandscapeLayers(): LandscapeLayers {
  const base = el('canvas', 'ts-base');
  const iso = document.createElementNS(SVG_NS, 'svg');
  iso.setAttribute('class', 'ts-iso');
  iso.setAttribute('preserveAspectRatio', 'none');
  iso.setAttribute('aria-hidden', 'true');
  const isoMinor = document.createElementNS(SVG_NS, 'path'),
    isoMajor = document.createElementNS(SVG_NS, 'path');
  isoMinor.setAttribute('class', 'minor');
  isoMajor.setAttribute('class', 'major');
  iso.append(isoMinor, isoMajor);
  const overlay = document.createElementNS(SVG_NS, 'svg');
  overlay.setAttribute('class', 'ts-overlay');
  overlay.setAttribute('aria-hidden', 'true');
  return { base, iso, isoMinor, isoMajor, overlay };
}

/** The heat map (one pixel per node) and the iso-lines (SVG in grid coordinates); CSS scales both. */
export function drawLandscape(layers: LandscapeLayers, landscape: Landscape | null): void {
  const { base, iso, isoMinor, isoMajor } = layers;
  const ctx = base.getContext('2d');
  if (!ctx) return;
  if (!landscape) {
    ctx.clearRect(0, 0, base.width, base.height);
    isoMinor.removeAttribute('d');
    isoMajor.removeAttribute('d');
    return;
  }
  const { nx, ny } = landscape;
  if (base.width !== nx) base.width = nx;
  if (base.height !== ny) base.height = ny;
  // The worker's colours (log F through viridis): every job the panel posts asks for them (colourTable).
  const { rgba } = landscape;
  if (!rgba || rgba.length !== 4 * nx * ny)
    throw new Error(
      `θ-space panel: the ${nx} × ${ny} landscape came without its ${4 * nx * ny} colour bytes (rgba), though the job asked for them`,
    );
  ctx.putImageData(new ImageData(rgba as Uint8ClampedArray<ArrayBuffer>, nx, ny), 0, 0);
  // Every third level is brighter, so the bowl's shape reads at a glance.
  iso.setAttribute('viewBox', `0 0 ${nx - 1} ${ny - 1}`);
  isoMinor.setAttribute(
    'd',
    landscape.iso
      .filter((_, k) => k % 3 !== 2)
      .map((l) => l.path)
      .join(''),
  );
  isoMajor.setAttribute(
    'd',
    landscape.iso
      .filter((_, k) => k % 3 === 2)
      .map((l) => l.path)
      .join(''),
  );
}
