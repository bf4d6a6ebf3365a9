/**
 * Kinelab's side of fk.bench.ts, bundled by esbuild (native.ts says why) so that the FK
 * loops run as the page and the CLI run them. Every task runs FK for all frames of a clip
 * and returns a value of its result, which the bench adds to a checksum so that the JIT
 * cannot drop the work.
 */
import { decodeClip, poseAtFrame, readBvh } from '../src/bvh';
import { createFkState, fkFromLocal, forwardKinematics, localFromTheta, type FkState } from '../src/kinematics/fk';

export interface FkTasks {
  readonly frameCount: number;
  readonly jointCount: number;
  readonly dofCount: number;
  readonly frameTime: number;
  /** fkFromLocal from rotations decoded once: the FK loop itself is all that is timed. */
  fromLocal(): number;
  /** forwardKinematics from θ: localFromTheta, then fkFromLocal. */
  fromTheta(): number;
  /** localFromTheta alone. */
  decodeOnly(): number;
  /** The floor for FK from θ: sin(θ/2) and cos(θ/2) of every rotation DOF, nothing else. */
  trigOnly(): number;
}

/** The tasks on the clip in BVH text `text`. */
export function fkTasks(text: string): FkTasks {
  const clip = readBvh(text);
  const { skeleton, frameCount: F } = clip;
  const n = skeleton.jointCount;
  const decoded = decodeClip(clip);
  const Q = new Float64Array(4 * n),
    p = new Float64Array(3 * n);
  const frames: FkState[] = Array.from({ length: F }, (_, f) => ({
    R: decoded.R.subarray(4 * n * f, 4 * n * (f + 1)),
    t: decoded.t.subarray(3 * n * f, 3 * n * (f + 1)),
    Q,
    p,
  }));
  const thetas: Float64Array[] = Array.from({ length: F }, (_, f) => poseAtFrame(clip, f));
  const state = createFkState(skeleton);
  const last = 3 * (n - 1);
  const rotationDofs = Int32Array.from(skeleton.dofs.filter((d) => d.kind === 'rotation').map((d) => d.index));
  return {
    frameCount: F,
    jointCount: n,
    dofCount: skeleton.dofCount,
    frameTime: clip.frameTime,
    fromLocal() {
      let check = 0;
      for (let f = 0; f < F; f++) {
        fkFromLocal(skeleton, frames[f]);
        check += p[last];
      }
      return check;
    },
    fromTheta() {
      let check = 0;
      for (let f = 0; f < F; f++) {
        forwardKinematics(skeleton, thetas[f], state);
        check += state.p[last];
      }
      return check;
    },
    decodeOnly() {
      let check = 0;
      for (let f = 0; f < F; f++) {
        localFromTheta(skeleton, thetas[f], state);
        check += state.R[3];
      }
      return check;
    },
    trigOnly() {
      let check = 0;
      for (let f = 0; f < F; f++) {
        const theta = thetas[f];
        for (let j = 0; j < rotationDofs.length; j++) {
          const h = 0.5 * theta[rotationDofs[j]];
          check += Math.sin(h) * Math.cos(h);
        }
      }
      return check;
    },
  };
}
