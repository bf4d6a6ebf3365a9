/**
 * BVH parse throughput and parse + FK of a whole clip, beside three.js in the same run.
 *
 *   npx vitest bench --run --project bench bench/bvh.bench.ts
 *
 * The skeleton is the GAMES-105 walk file's (20 joints + 5 End Sites = 25 nodes,
 * 63 channels). Bigger files repeat its 182 frames of motion: ×10, ×100, and a
 * 100,000-frame file (about 70 MB) that shows the parse stays linear. Vitest prints
 * hz per task (wall clock); the afterAll hook prints the derived figures (MB/s,
 * ratios) from the CPU time of the best of the same runs.
 */
import { readFileSync } from 'node:fs';
import { afterAll, bench, describe } from 'vitest';
import { AnimationMixer, LoopOnce } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { poseAtFrame, readBvh } from '../src/bvh';
import { createFkState, forwardKinematics } from '../src/kinematics/fk';

const walkText = readFileSync(new URL('../tests/fixtures/bvh/games105_walk60.bvh', import.meta.url), 'utf8');

/** The walk's hierarchy with its motion repeated to `frames` frames. */
function repeatedWalk(frames: number): string {
  const motionAt = walkText.indexOf('MOTION');
  const header = walkText.slice(0, motionAt);
  const lines = walkText
    .slice(motionAt)
    .split('\n')
    .slice(3)
    .filter((l) => l.trim() !== '');
  const out = [header, 'MOTION\n', `Frames: ${frames}\n`, 'Frame Time: 0.016667\n'];
  for (let k = 0; k < frames; k++) out.push(lines[k % lines.length], '\n');
  return out.join('');
}

// ---- timing: every task is wrapped so the table can use the runs vitest makes. It records
// the CPU time of each run (process.cpuUsage: user + system, all threads, so three's
// garbage collection counts). On a shared machine wall-clock time mostly measures the
// other processes once a run lasts longer than a scheduler slice; vitest's own table
// above shows wall-clock time.
const samples = new Map<string, number[]>();
let sink = 0;
function timed(key: string, fn: () => number): () => void {
  const list: number[] = [];
  samples.set(key, list);
  return () => {
    const c0 = process.cpuUsage();
    sink += fn();
    const c = process.cpuUsage(c0);
    list.push((c.user + c.system) / 1000);
  };
}
/** The least CPU time of the runs, in ms. */
function best(key: string): number {
  const s = samples.get(key) ?? [];
  return s.length === 0 ? Number.NaN : Math.min(...s);
}

const sizes = [
  { label: 'walk ×1', frames: 182, text: walkText },
  { label: 'walk ×10', frames: 1820, text: repeatedWalk(1820) },
  { label: 'walk ×100', frames: 18200, text: repeatedWalk(18200) },
  { label: '100,000 frames', frames: 100_000, text: repeatedWalk(100_000) },
];
const loader = new BVHLoader();

/** Big files take seconds (three.js: tens of seconds at 100,000 frames), so they get two runs and no warm-up. */
function runsFor(frames: number): {
  time: number;
  iterations?: number;
  warmupIterations?: number;
  warmupTime?: number;
} {
  return frames > 10_000 ? { iterations: 2, time: 0, warmupIterations: 0, warmupTime: 0 } : { time: 1000 };
}

for (const size of sizes) {
  const MB = size.text.length / 1e6;
  const options = runsFor(size.frames);
  describe(`parse ${size.label} (${MB.toFixed(2)} MB)`, () => {
    bench(
      'kinelab readBvh',
      timed(`parse:ours:${size.label}`, () => readBvh(size.text).frameCount),
      options,
    );
    bench(
      'three BVHLoader.parse',
      timed(`parse:three:${size.label}`, () => loader.parse(size.text).clip.tracks.length),
      options,
    );
  });
}

/** Ours: parse, then FK of every frame from θ (trigonometry included). */
function oursParseFk(text: string): number {
  const clip = readBvh(text);
  const { skeleton } = clip;
  const state = createFkState(skeleton);
  const theta = new Float64Array(skeleton.dofCount);
  let check = 0;
  for (let k = 0; k < clip.frameCount; k++) {
    forwardKinematics(skeleton, poseAtFrame(clip, k, theta), state);
    check += state.p[3 * (skeleton.jointCount - 1)];
  }
  return check;
}

/** three.js: parse, then the mixer and the scene graph for every frame. */
function threeParseFk(text: string): number {
  const { skeleton, clip } = loader.parse(text);
  const root = skeleton.bones[0];
  const mixer = new AnimationMixer(root);
  const action = mixer.clipAction(clip);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const frames = clip.tracks[0].times.length;
  const last = skeleton.bones[skeleton.bones.length - 1];
  let check = 0;
  for (let k = 0; k < frames; k++) {
    mixer.setTime(k * 0.016667);
    root.updateMatrixWorld(true);
    check += last.matrixWorld.elements[12];
  }
  return check;
}

for (const size of sizes.slice(0, 3)) {
  describe(`parse + FK of every frame, ${size.label}`, () => {
    const options = runsFor(size.frames);
    bench(
      'kinelab readBvh + forwardKinematics',
      timed(`clip:ours:${size.label}`, () => oursParseFk(size.text)),
      options,
    );
    bench(
      'three parse + AnimationMixer + updateMatrixWorld',
      timed(`clip:three:${size.label}`, () => threeParseFk(size.text)),
      options,
    );
  });
}

afterAll(() => {
  const rows: string[][] = [['BVH parse', 'MB', 'kinelab CPU ms', 'MB/s', 'three CPU ms', 'MB/s', 'kinelab faster by']];
  for (const s of sizes) {
    const MB = s.text.length / 1e6,
      ours = best(`parse:ours:${s.label}`),
      three = best(`parse:three:${s.label}`);
    rows.push([
      s.label,
      MB.toFixed(2),
      ours.toFixed(2),
      (MB / (ours / 1e3)).toFixed(0),
      three.toFixed(2),
      (MB / (three / 1e3)).toFixed(0),
      `${(three / ours).toFixed(1)}×`,
    ]);
  }
  rows.push([]);
  rows.push([
    'parse + FK, whole clip',
    'frames',
    'kinelab CPU ms',
    'µs/frame',
    'three CPU ms',
    'µs/frame',
    'kinelab faster by (target ≥ 3×)',
  ]);
  for (const s of sizes.slice(0, 3)) {
    const ours = best(`clip:ours:${s.label}`),
      three = best(`clip:three:${s.label}`);
    rows.push([
      s.label,
      String(s.frames),
      ours.toFixed(2),
      ((ours * 1e3) / s.frames).toFixed(2),
      three.toFixed(2),
      ((three * 1e3) / s.frames).toFixed(2),
      `${(three / ours).toFixed(1)}×`,
    ]);
  }
  printTable(
    "BVH benchmark: CPU time of the best run (process.cpuUsage), so MB/s and ratios do not depend on the machine's other load",
    rows,
  );
  if (Number.isNaN(sink)) process.stdout.write('(checksum NaN)\n');
});

function printTable(title: string, rows: string[][]): void {
  const widths: number[] = [];
  for (const r of rows) r.forEach((c, i) => (widths[i] = Math.max(widths[i] ?? 0, c.length)));
  const text = rows
    .map((r) => r.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  '))
    .join('\n');
  process.stdout.write(`\n${title}\n${text}\n\n`);
}
