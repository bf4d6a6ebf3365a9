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
 * Ours (fk-tasks.ts) runs from an esbuild bundle, as the page and the CLI run it
 * (native.ts says why); three.js is imported by Node natively, as before.
 */
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { afterAll, bench, describe } from 'vitest';
import { AnimationMixer, LoopOnce } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import type { fkTasks as FkTasksOf } from './fk-tasks';
import { bundleNative } from './native';

const text = readFileSync(new URL('../tests/fixtures/bvh/games105_walk60.bvh', import.meta.url), 'utf8');
// Ours from an esbuild bundle that Node loads itself (native.ts says why), as the page and the CLI run it.
const { fkTasks } = (await import(pathToFileURL(await bundleNative('./fk-tasks.ts')).href)) as {
  fkTasks: typeof FkTasksOf;
};
const ours = fkTasks(text);
const { frameCount: F, jointCount: n, dofCount: m } = ours;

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
    mixer.setTime(f * ours.frameTime);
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
  bench('kinelab fkFromLocal (decoded rotations)', timed('local', ours.fromLocal), { time: 1000 });
  bench('kinelab forwardKinematics (from θ)', timed('theta', ours.fromTheta), { time: 1000 });
  bench('kinelab localFromTheta alone (decode θ)', timed('decode', ours.decodeOnly), { time: 1000 });
  bench('sin + cos of every rotation DOF (the floor for θ)', timed('trig', ours.trigOnly), { time: 1000 });
  bench('three AnimationMixer.setTime + updateMatrixWorld', timed('three', threeMixer), { time: 1000 });
  bench('three updateMatrixWorld alone', timed('threeGraph', threeGraphOnly), { time: 1000 });
});

afterAll(() => {
  const per = (key: string, which: 'best' | 'median'): number => (stat(key, which) * 1e6) / (F * n);
  const three = per('three', 'best');
  const rows: string[][] = [['task', 'ns/joint (best)', 'ns/joint (median)', 'three mixer ÷ this']];
  const add = (label: string, key: string): void => {
    rows.push([
      label,
      per(key, 'best').toFixed(1),
      per(key, 'median').toFixed(1),
      `${(three / per(key, 'best')).toFixed(1)}×`,
    ]);
  };
  add('kinelab fkFromLocal (target ≤ 15 ns)', 'local');
  add('kinelab forwardKinematics from θ', 'theta');
  add('  of which localFromTheta', 'decode');
  add('  floor: sin + cos per rotation DOF', 'trig');
  add('three mixer + updateMatrixWorld', 'three');
  add('three updateMatrixWorld alone', 'threeGraph');
  const widths: number[] = [];
  for (const r of rows) r.forEach((c, i) => (widths[i] = Math.max(widths[i] ?? 0, c.length)));
  const table = rows
    .map((r) => r.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  '))
    .join('\n');
  process.stdout.write(
    `\nFK benchmark, ns per joint per frame (${F} frames × ${n} nodes; ratios from the best runs)\n${table}\n\n`,
  );
  if (Number.isNaN(sink)) process.stdout.write('(checksum NaN)\n');
});
