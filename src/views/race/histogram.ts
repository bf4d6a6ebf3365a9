/** A small bar chart of a batch's iteration histogram on a Canvas 2D, in the method's colour. */
import type { Histogram } from '../../analysis/batch';
import { t } from '../../i18n';

export function drawHistogram(canvas: HTMLCanvasElement, h: Histogram, colour: string): void {
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  const w = Math.max(120, canvas.clientWidth),
    ht = Math.max(70, canvas.clientHeight);
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(ht * dpr);
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, w, ht);
  const pad = { l: 4, r: 4, t: 4, b: 16 };
  const top = Math.max(1, ...h.counts);
  const n = h.counts.length;
  const bw = (w - pad.l - pad.r) / Math.max(1, n);
  ctx.fillStyle = colour;
  h.counts.forEach((c, k) => {
    const bh = ((ht - pad.t - pad.b) * c) / top;
    ctx.fillRect(pad.l + k * bw + 1, ht - pad.b - bh, Math.max(1, bw - 2), bh);
  });
  ctx.fillStyle = '#5b6478';
  ctx.font = '11px system-ui, sans-serif';
  ctx.textBaseline = 'bottom';
  ctx.textAlign = 'left';
  ctx.fillText(String(h.edges[0]), pad.l, ht);
  ctx.textAlign = 'right';
  ctx.fillText(t().race.histogramAxis(String(h.edges[n])), w - pad.r, ht);
}
