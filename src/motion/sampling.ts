/**
 * A motion at any time, for playback: local transforms of the two frames around t,
 *   R_i = slerp(R_i(k), R_i(k+1), α),   t_i = (1 − α) t_i(k) + α t_i(k+1),
 * with u = t / frameTime, k = ⌊u⌋, α = u − k (the same rule as src/bvh/sample.ts,
 * applied to a Motion's θ, which edits change), then FK root to leaf. Looping wraps
 * t into the clip and blends the last frame into the first, so a loopable clip plays
 * seamlessly. Nothing allocates after construction.
 */
import { createFkState, fkFromLocal, localFromTheta, type FkState } from '../kinematics/fk';
import { quatSlerp } from '../kinematics/quat';
import { frameView, type Motion } from './motion';

export class MotionSampler {
  readonly motion: Motion;
  /** World frames after sample(): Q_i and p_i of every joint. */
  readonly fk: FkState;
  private readonly a: FkState;
  private readonly b: FkState;
  private readonly qa = new Float64Array(4);
  private readonly qb = new Float64Array(4);
  private readonly q = new Float64Array(4);
  /** The frame position u = t / frameTime of the last sample. */
  position = 0;

  constructor(motion: Motion) {
    this.motion = motion;
    this.fk = createFkState(motion.skeleton);
    this.a = createFkState(motion.skeleton);
    this.b = createFkState(motion.skeleton);
  }

  /** Frame position of time t: clamped to [0, N − 1], or wrapped into [0, N) when looping. */
  framePosition(time: number, loop: boolean): number {
    const N = this.motion.frameCount;
    let u = time / this.motion.frameTime;
    if (!Number.isFinite(u)) u = 0;
    if (loop && N > 1) u = ((u % N) + N) % N;
    else u = u < 0 ? 0 : u > N - 1 ? N - 1 : u;
    return u;
  }

  /** FK of the motion at time t into this.fk; returns the frame position used. */
  sample(time: number, loop = false): number {
    const { motion } = this;
    const { skeleton, frameCount: N } = motion;
    const u = this.framePosition(time, loop);
    this.position = u;
    const k0 = Math.floor(u);
    const alpha = u - k0;
    // Past the last frame (looping) the next frame is the first.
    const k1 = k0 + 1 < N ? k0 + 1 : loop ? 0 : k0;
    localFromTheta(skeleton, frameView(motion, k0), this.a);
    if (alpha === 0 || k1 === k0) {
      this.fk.R.set(this.a.R);
      this.fk.t.set(this.a.t);
    } else {
      localFromTheta(skeleton, frameView(motion, k1), this.b);
      const n = skeleton.jointCount;
      const { qa, qb, q } = this;
      for (let i = 0; i < n; i++) {
        const o = 4 * i;
        qa[0] = this.a.R[o];
        qa[1] = this.a.R[o + 1];
        qa[2] = this.a.R[o + 2];
        qa[3] = this.a.R[o + 3];
        qb[0] = this.b.R[o];
        qb[1] = this.b.R[o + 1];
        qb[2] = this.b.R[o + 2];
        qb[3] = this.b.R[o + 3];
        quatSlerp(q, qa, qb, alpha);
        this.fk.R[o] = q[0];
        this.fk.R[o + 1] = q[1];
        this.fk.R[o + 2] = q[2];
        this.fk.R[o + 3] = q[3];
      }
      // A looping clip that travels (a walk) would slide back across the seam: hold the last frame's root there.
      const wrap = k1 < k0;
      for (let i = 0; i < 3 * n; i++) {
        const ta = this.a.t[i],
          tb = this.b.t[i];
        this.fk.t[i] = wrap ? ta : ta + alpha * (tb - ta);
      }
    }
    fkFromLocal(skeleton, this.fk);
    return u;
  }
}
