/**
 * FK cost in ns per joint per frame, beside three.js in the same run.
 *
 *   npx vitest bench --run --project bench bench/fk.bench.ts
 *
 * Every task runs FK for all 182 frames of the GAMES-105 walk (25 nodes: 20 joints
 * and 5 End Sites; three.js has the same 25 bones), so ns/joint = time / (182 · 25).
 *  - from decoded local rotations (quaternions per joint, what playback uses):
 *    our fkFromLocal against three's AnimationMixer.setTime + updateMatrixWorld,
 *    which also starts from decoded quaternion keyframes;
 *  - from θ (Euler angles, what IK uses): our forwardKinematics = localFromTheta
 *    (trigonometry and the DOF products) + fkFromLocal, beside the bare trigonometry
 *    (one sin and one cos per rotation DOF) that no FK from θ can avoid.
 */
import { readFileSync } from 'node:fs';
import { afterAll, bench, describe } from 'vitest';
import { AnimationMixer, LoopOnce } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { decodeClip, poseAtFrame, readBvh } from '../src/bvh';
import { createFkState, fkFromLocal, forwardKinematics, localFromTheta, type FkState } from '../src/kinematics/fk';

const text = readFileSync(new URL('../tests/fixtures/bvh/games105_walk60.bvh', import.meta.url), 'utf8');
const clip = readBvh(text);
const { skeleton, frameCount: F } = clip;
const n = skeleton.jointCount;
const m = skeleton.dofCount;

// ---- timing: every task is wrapped so the table can use the runs vitest makes.
const samples = new Map<string, number[]>();
let sink = 0;
function timed(key: string, fn: () => number): () => void {
  const list: number[] = [];
  samples.set(key, list);
  return () => {
    const t0 = performance.now();
    sink += fn();
    list.push(performance.now() - t0);
  };
}
function stat(key: string, which: 'best' | 'median'): number {
  const s = [...(samples.get(key) ?? [])].sort((a, b) => a - b);
  if (s.length === 0) return Number.NaN;
  return which === 'best' ? s[0] : s[s.length >> 1];
}

// ---- ours: every frame decoded once into views, so the FK loop itself is all that is timed.
const decoded = decodeClip(clip);
const Q = new Float64Array(4 * n), p = new Float64Array(3 * n);
const frames: FkState[] = Array.from({ length: F }, (_, f) => ({
  R: decoded.R.subarray(4 * n * f, 4 * n * (f + 1)), t: decoded.t.subarray(3 * n * f, 3 * n * (f + 1)), Q, p,
}));
const thetas: Float64Array[] = Array.from({ length: F }, (_, f) => poseAtFrame(clip, f));
const state = createFkState(skeleton);
const last = 3 * (n - 1);

function oursFromLocal(): number {
  let check = 0;
  for (let f = 0; f < F; f++) {
    fkFromLocal(skeleton, frames[f]);
    check += p[last];
  }
  return check;
}

function oursFromTheta(): number {
  let check = 0;
  for (let f = 0; f < F; f++) {
    forwardKinematics(skeleton, thetas[f], state);
    check += state.p[last];
  }
  return check;
}

function oursDecodeOnly(): number {
  let check = 0;
  for (let f = 0; f < F; f++) {
    localFromTheta(skeleton, thetas[f], state);
    check += state.R[3];
  }
  return check;
}

/** The floor for FK from θ: sin(θ/2) and cos(θ/2) of every rotation DOF, nothing else. */
const rotationDofs = Int32Array.from(skeleton.dofs.filter((d) => d.kind === 'rotation').map((d) => d.index));
function trigOnly(): number {
  let check = 0;
  for (let f = 0; f < F; f++) {
    const theta = thetas[f];
    for (let j = 0; j < rotationDofs.length; j++) {
      const h = 0.5 * theta[rotationDofs[j]];
      check += Math.sin(h) * Math.cos(h);
    }
  }
  return check;
}

// ---- three.js: the mixer evaluates the quaternion and position tracks, then the scene graph composes.
const three = new BVHLoader().parse(text);
const root = three.skeleton.bones[0];
const lastBone = three.skeleton.bones[n - 1];
const mixer = new AnimationMixer(root);
const action = mixer.clipAction(three.clip);
action.setLoop(LoopOnce, 1);
action.clampWhenFinished = true;
action.play();

function threeMixer(): number {
  let check = 0;
  for (let f = 0; f < F; f++) {
    mixer.setTime(f * clip.frameTime);
    root.updateMatrixWorld(true);
    check += lastBone.matrixWorld.elements[12];
  }
  return check;
}

function threeGraphOnly(): number {
  let check = 0;
  for (let f = 0; f < F; f++) {
    root.updateMatrixWorld(true);
    check += lastBone.matrixWorld.elements[12];
  }
  return check;
}

describe(`FK of every frame of the walk (${F} frames × ${n} nodes, ${m} DOFs)`, () => {
  bench('kinelab fkFromLocal (decoded rotations)', timed('local', oursFromLocal), { time: 1000 });
  bench('kinelab forwardKinematics (from θ)', timed('theta', oursFromTheta), { time: 1000 });
  bench('kinelab localFromTheta alone (decode θ)', timed('decode', oursDecodeOnly), { time: 1000 });
  bench('sin + cos of every rotation DOF (the floor for θ)', timed('trig', trigOnly), { time: 1000 });
  bench('three AnimationMixer.setTime + updateMatrixWorld', timed('three', threeMixer), { time: 1000 });
  bench('three updateMatrixWorld alone', timed('threeGraph', threeGraphOnly), { time: 1000 });
});

afterAll(() => {
  const per = (key: string, which: 'best' | 'median'): number => (stat(key, which) * 1e6) / (F * n);
  const three = per('three', 'best');
  const rows: string[][] = [['task', 'ns/joint (best)', 'ns/joint (median)', 'three mixer ÷ this']];
  const add = (label: string, key: string): void => {
    rows.push([label, per(key, 'best').toFixed(1), per(key, 'median').toFixed(1), `${(three / per(key, 'best')).toFixed(1)}×`]);
  };
  add('kinelab fkFromLocal (target ≤ 15 ns)', 'local');
  add('kinelab forwardKinematics from θ', 'theta');
  add('  of which localFromTheta', 'decode');
  add('  floor: sin + cos per rotation DOF', 'trig');
  add('three mixer + updateMatrixWorld', 'three');
  add('three updateMatrixWorld alone', 'threeGraph');
  const widths: number[] = [];
  for (const r of rows) r.forEach((c, i) => (widths[i] = Math.max(widths[i] ?? 0, c.length)));
  const table = rows.map((r) => r.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ')).join('\n');
  process.stdout.write(`\nFK benchmark, ns per joint per frame (${F} frames × ${n} nodes; ratios from the best runs)\n${table}\n\n`);
  if (Number.isNaN(sink)) process.stdout.write('(checksum NaN)\n');
});
