/**
 * A lesson's thumbnail: a small SVG of its first step, drawn from the step's own
 * state (no WebGL): the chain at its start pose as bones and joints, and the target
 * if the step has one. A planar chain is drawn in its xy plane; a spatial one in an
 * oblique projection (x right, y up, z towards the viewer and down-left).
 */
import { createFkState, forwardKinematics } from '../../kinematics/fk';
import { buildScene, poseToTheta, type BvhLoader, type LessonStep } from '../../lessons';
import { palette } from '../../explain/palette';
import { t as words } from '../../i18n';

const W = 160,
  H = 100,
  PAD = 12;

/** SVG markup, or null when the step's scene cannot be built (a BVH clip, a fault). */
export function thumbnailSvg(step: LessonStep, title: string, loadBvh?: BvhLoader): string | null {
  let pts: [number, number, number][];
  let parents: ArrayLike<number>;
  try {
    const scene = buildScene(step.state.scene, loadBvh);
    const theta = poseToTheta(scene.skeleton, scene.theta, step.state.pose);
    const fk = forwardKinematics(scene.skeleton, theta, createFkState(scene.skeleton));
    pts = scene.skeleton.joints.map((j) => [fk.p[3 * j.index], fk.p[3 * j.index + 1], fk.p[3 * j.index + 2]]);
    parents = scene.skeleton.parents;
  } catch {
    return null;
  }
  const planar = pts.every((p) => Math.abs(p[2]) < 1e-9);
  // Oblique projection: a point's z moves it 0.45 left and 0.35 down per metre.
  const proj = (p: readonly number[]): [number, number] =>
    planar ? [p[0], p[1]] : [p[0] - 0.45 * p[2], p[1] - 0.35 * p[2]];
  const t = step.state.target;
  const xy = pts.map(proj);
  const all = t ? [...xy, proj(t)] : xy;
  const minX = Math.min(...all.map((p) => p[0])),
    maxX = Math.max(...all.map((p) => p[0]));
  const minY = Math.min(...all.map((p) => p[1])),
    maxY = Math.max(...all.map((p) => p[1]));
  const span = Math.max(maxX - minX, maxY - minY, 1e-6);
  const s = Math.min(
    (W - 2 * PAD) / Math.max(maxX - minX, span * 0.3),
    (H - 2 * PAD) / Math.max(maxY - minY, span * 0.3),
  );
  const cx = (minX + maxX) / 2,
    cy = (minY + maxY) / 2;
  const X = (p: [number, number]) => (W / 2 + (p[0] - cx) * s).toFixed(1);
  const Y = (p: [number, number]) => (H / 2 - (p[1] - cy) * s).toFixed(1);
  const bones: string[] = [];
  Array.from(parents).forEach((par, i) => {
    if (par < 0) return;
    bones.push(`<line x1="${X(xy[par])}" y1="${Y(xy[par])}" x2="${X(xy[i])}" y2="${Y(xy[i])}"/>`);
  });
  const joints = xy.map(
    (p, i) =>
      `<circle cx="${X(p)}" cy="${Y(p)}" r="${i === xy.length - 1 ? 4.5 : 3.5}" fill="${i === xy.length - 1 ? palette.effector : palette.joint}"/>`,
  );
  let target = '';
  if (t) {
    const p = proj(t);
    target = `<g stroke="${palette.target}" stroke-width="2"><circle cx="${X(p)}" cy="${Y(p)}" r="6" fill="none"/><line x1="${Number(X(p)) - 9}" y1="${Y(p)}" x2="${Number(X(p)) + 9}" y2="${Y(p)}"/><line x1="${X(p)}" y1="${Number(Y(p)) - 9}" x2="${X(p)}" y2="${Number(Y(p)) + 9}"/></g>`;
  }
  const label = title.replace(/[<>&"]/g, '');
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${W} ${H}" width="${W}" height="${H}" role="img" ` +
    `aria-label="${words().lesson.thumbnailLabel(label)}">` +
    `<rect width="${W}" height="${H}" rx="8" fill="${palette.background}"/>` +
    `<g stroke="${palette.bone}" stroke-width="4" stroke-linecap="round">${bones.join('')}</g>${joints.join('')}${target}</svg>`
  );
}
