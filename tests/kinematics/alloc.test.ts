/**
 * The hot paths allocate nothing. Measured, not assumed: V8's heapUsed grows with
 * every allocation until a garbage collection, so over a run of calls with no GC in
 * it the growth is what the calls allocated. Runs that a GC overlapped (seen by a
 * PerformanceObserver on 'gc' entries) are discarded; the fixed cost of the
 * measurement is taken off with an empty function; and a function that allocates
 * one small array per call is measured the same way to show that the check can fail.
 *
 * Scalar arguments are constants here: a double passed to (or returned from) a call
 * that V8 does not inline is boxed by the caller, which is an allocation of the call
 * site, not of the function, and depends on inlining decisions. The FK kernels take
 * and return only arrays, so their callers box nothing.
 */
import { PerformanceObserver, performance } from 'node:perf_hooks';
import { describe, expect, it } from 'vitest';
import {
  ballJoint,
  clampToLimits,
  createFkState,
  createSkeleton,
  eulerFromQuat,
  fkFromLocal,
  fkLeafToRoot,
  forwardKinematics,
  freeJoint,
  localFromTheta,
  mat3FromQuat,
  orientationsFromRotations,
  pointToWorld,
  quatFromEuler,
  quatFromMat3,
  quatMultiply,
  quatSlerp,
  relativeRotation,
  quatFromMat4,
  mat3FromEuler,
  eulerFromMat3,
  quatFromAxisAngle,
  quatRotateVec3,
  quatNormalize,
  rotationsFromOrientations,
  stretchJoint,
  hingeJoint,
  worldMatrices,
  type JointSpec,
} from '../../src/kinematics';
import { seededRandom } from '../test-utils';

const CALLS = 5000;
const TRIALS = 9;

interface Trial {
  start: number;
  end: number;
  bytes: number;
}

async function bytesPerCall(f: () => void): Promise<number> {
  // Warm up until the optimising compiler has taken the function (interpreted code boxes doubles).
  for (let i = 0; i < 30_000; i++) f();
  const gcs: { start: number; end: number }[] = [];
  const obs = new PerformanceObserver((list) => {
    for (const e of list.getEntries()) gcs.push({ start: e.startTime, end: e.startTime + e.duration });
  });
  obs.observe({ entryTypes: ['gc'] });
  const trials: Trial[] = [];
  for (let t = 0; t < TRIALS; t++) {
    const start = performance.now();
    const before = process.memoryUsage().heapUsed;
    for (let i = 0; i < CALLS; i++) f();
    const after = process.memoryUsage().heapUsed;
    trials.push({ start, end: performance.now(), bytes: after - before });
  }
  // GC entries arrive asynchronously.
  await new Promise((r) => setTimeout(r, 20));
  obs.disconnect();
  const clean = trials
    .filter((tr) => !gcs.some((g) => g.start <= tr.end && g.end >= tr.start))
    .map((tr) => tr.bytes)
    .sort((a, b) => a - b);
  if (clean.length < 3) throw new Error(`only ${clean.length} of ${TRIALS} trials ran without a GC`);
  return clean[Math.floor(clean.length / 2)] / CALLS;
}

// A 31-joint character-like tree with every joint type.
const rnd = seededRandom(7);
const specs: JointSpec[] = [{ name: 'root', parent: null, offset: [0, 1, 0], dofs: freeJoint('ZYX') }];
for (let i = 1; i < 31; i++) {
  const offset: [number, number, number] = [rnd() - 0.5, rnd(), rnd() - 0.5];
  const dofs = i % 7 === 3 ? stretchJoint(offset, hingeJoint([rnd(), rnd(), 1])) : i % 5 === 0 ? [] : ballJoint('ZXY');
  specs.push({ name: `j${i}`, parent: Math.floor(rnd() * i), offset, dofs });
}
const sk = createSkeleton(specs);
const s = createFkState(sk);
const theta = Float64Array.from({ length: sk.dofCount }, () => rnd() - 0.5);
forwardKinematics(sk, theta, s);
const x0 = new Float64Array([0.1, 0.2, 0.3]);
const x = new Float64Array(3);
const M = new Float64Array(16 * sk.jointCount);
const R = new Float64Array(4 * sk.jointCount);
const Q = new Float64Array(4 * sk.jointCount);
const q = new Float64Array([0.1, 0.2, 0.3, 0.927]);
const q2 = new Float64Array(4);
const q3 = new Float64Array([0.5, -0.5, 0.5, 0.5]);
const m9 = new Float64Array(9);
const e3 = new Float64Array(3);
let sink: unknown;

const hot: [string, () => void][] = [
  ['fkFromLocal', () => fkFromLocal(sk, s)],
  ['localFromTheta', () => localFromTheta(sk, theta, s)],
  ['forwardKinematics', () => forwardKinematics(sk, theta, s)],
  ['fkLeafToRoot', () => fkLeafToRoot(sk, s, 30, x0, x)],
  ['pointToWorld', () => pointToWorld(s, 30, x0, x)],
  ['worldMatrices', () => worldMatrices(sk, s, M)],
  ['rotationsFromOrientations', () => rotationsFromOrientations(sk, s.Q, R)],
  ['orientationsFromRotations', () => orientationsFromRotations(sk, s.R, Q)],
  ['relativeRotation', () => relativeRotation(s.Q, 30, 2, q2)],
  ['clampToLimits', () => clampToLimits(sk, theta)],
  ['quatMultiply', () => quatMultiply(q2, q, q)],
  ['quatSlerp', () => quatSlerp(q2, q, q3, 0.3)],
  ['quatFromEuler', () => quatFromEuler(q2, 0.3, -1.2, 2.5, 'ZXY')],
  ['eulerFromQuat', () => eulerFromQuat(e3, q, 'YXZ')],
  ['mat3FromQuat', () => mat3FromQuat(m9, q)],
  ['quatFromMat3', () => quatFromMat3(q2, m9)],
  ['quatFromMat4', () => quatFromMat4(q2, M)],
  ['mat3FromEuler', () => mat3FromEuler(m9, 0.3, -1.2, 2.5, 'XZY')],
  ['eulerFromMat3', () => eulerFromMat3(e3, m9, 'ZYX')],
  ['quatFromAxisAngle', () => quatFromAxisAngle(q2, x0, 0.7)],
  ['quatRotateVec3', () => quatRotateVec3(x, q, x0)],
  ['quatNormalize', () => quatNormalize(q2, q)],
];

describe('bytesPerCall', () => {
  it('sees an allocation of one small array per call', async () => {
    const bytes = await bytesPerCall(() => {
      sink = [x[0], x[1], x[2]];
    });
    const empty = await bytesPerCall(() => {
      sink = x;
    });
    expect(bytes - empty).toBeGreaterThanOrEqual(16);
    expect(sink).toBe(x);
  });
});

for (const [name, f] of hot) {
  describe(name, () => {
    it('allocates nothing per call', async () => {
      const empty = await bytesPerCall(() => {
        sink = x;
      });
      const bytes = await bytesPerCall(f);
      // One heap number or the smallest object would be ≥ 16 bytes per call.
      expect(bytes - empty, `${name}: ${(bytes - empty).toFixed(2)} bytes per call`).toBeLessThan(1);
    });
  });
}
