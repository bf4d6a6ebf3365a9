/**
 * Procedural clips for the built-in humanoid (humanoid.ts): a walk cycle and a wave.
 * They are what a newcomer sees first in the motion view, made entirely by the
 * project (no external file), and written as BVH by the project's own writer.
 *
 * The walk plants its feet: each foot's toe joint stays fixed on the floor while it
 * supports the body and the legs reach it with the analytic two-bone solution (law
 * of cosines), so the feet do not slide. The hips bob twice per cycle, sway over the
 * supporting foot and move forward at a constant speed; the arms swing against the
 * legs and the chest counter-rotates. Every cycle is the same, so the clip loops
 * (all values repeat except the root's forward position).
 */
import { findJoint, type Skeleton } from '../kinematics/skeleton';
import { quatConjugateMultiply } from '../kinematics/quat';
import { eulerFromQuat, quatFromEuler } from '../kinematics/rotation';
import { HUMANOID_SIZES, humanoidSkeleton } from './humanoid';
import { createMotion, type Motion } from './motion';

const DEG = Math.PI / 180;
const _qShank = new Float64Array(4),
  _qFoot = new Float64Array(4),
  _euler = new Float64Array(3);

export interface WalkOptions {
  /** Number of gait cycles (two steps each); default 2. */
  readonly cycles?: number;
  /** Seconds per cycle; default 1.1. */
  readonly period?: number;
  /** Metres travelled per cycle; default 1.1. */
  readonly stride?: number;
  /** Frames per second; default 30. */
  readonly fps?: number;
}

export interface WaveOptions {
  /** Seconds; default 2 (three waves at 1.5 Hz, so it loops). */
  readonly duration?: number;
  readonly fps?: number;
}

/** Writes joint j's Euler angles (radians) into θ for the humanoid's ZXY order. */
function setZXY(skeleton: Skeleton, theta: Float64Array, o: number, j: number, z: number, x: number, y: number): void {
  // The root's three rotations follow its three translations.
  const s = o + skeleton.dofStart[j] + (skeleton.parents[j] < 0 ? 3 : 0);
  theta[s] = z;
  theta[s + 1] = x;
  theta[s + 2] = y;
}

/** 0 → 0, 1 → 1, with zero slope at both ends: ½ − ½ cos(π s). */
function ease(s: number): number {
  const c = s < 0 ? 0 : s > 1 ? 1 : s;
  return 0.5 - 0.5 * Math.cos(Math.PI * c);
}

interface LegJoints {
  upLeg: number;
  leg: number;
  foot: number;
  toe: number;
}

function legJoints(skeleton: Skeleton, prefix: 'Left' | 'Right'): LegJoints {
  return {
    upLeg: findJoint(skeleton, `${prefix}UpLeg`),
    leg: findJoint(skeleton, `${prefix}Leg`),
    foot: findJoint(skeleton, `${prefix}Foot`),
    toe: findJoint(skeleton, `${prefix}Toe`),
  };
}

/**
 * The leg's angles for a hip joint at (hx, hy, hz) and a toe joint at (tx, ty, tz),
 * with the foot pitched by `pitch` about the toe (heel up for pitch > 0), the pelvis
 * unrotated. Two-bone IK in the plane of the leg:
 *   knee bend κ = π − acos((a² + b² − D²) / 2ab),   thigh ahead of the hip–ankle line by β = acos((a² + D² − b²) / 2aD).
 */
function poseLeg(
  skeleton: Skeleton,
  theta: Float64Array,
  o: number,
  leg: LegJoints,
  hx: number,
  hy: number,
  hz: number,
  tx: number,
  ty: number,
  tz: number,
  pitch: number,
): void {
  const { thigh: a, shank: b, ankleDrop, footLength } = HUMANOID_SIZES;
  // Ankle = toe + R_x(pitch) (0, drop, −length): the foot turns about the toe joint.
  const c = Math.cos(pitch),
    s = Math.sin(pitch);
  const ax = tx,
    ay = ty + ankleDrop * c + footLength * s,
    az = tz + ankleDrop * s - footLength * c;
  const dx = ax - hx,
    dy = ay - hy,
    dz = az - hz;
  // The leg's plane is the thigh's YZ plane after a roll r about Z: d = ρ (sin r, −cos r, 0) + dz e_z.
  const roll = Math.atan2(dx, -dy);
  const rho = Math.hypot(dx, dy);
  // A leg cannot be longer than a + b; clamp just short of straight so acos stays defined.
  const D = Math.min(Math.hypot(rho, dz), 0.9995 * (a + b));
  const kappa = Math.PI - Math.acos(Math.max(-1, Math.min(1, (a * a + b * b - D * D) / (2 * a * b))));
  const beta = Math.acos(Math.max(-1, Math.min(1, (a * a + D * D - b * b) / (2 * a * D))));
  const psi = Math.atan2(dz, rho);
  // A positive X rotation swings a downward bone backwards, so forward angles are negative.
  const hipX = -(psi + beta);
  setZXY(skeleton, theta, o, leg.upLeg, roll, hipX, 0);
  setZXY(skeleton, theta, o, leg.leg, 0, kappa, 0);
  // The foot's world rotation must be R_x(pitch): R_foot = (R_z(r) R_x(hipX + κ))ᵀ R_x(pitch).
  quatFromEuler(_qShank, roll, hipX + kappa, 0, 'ZXY');
  quatFromEuler(_qFoot, 0, pitch, 0, 'ZXY');
  quatConjugateMultiply(_qFoot, _qShank, _qFoot);
  eulerFromQuat(_euler, _qFoot, 'ZXY');
  setZXY(skeleton, theta, o, leg.foot, _euler[0], _euler[1], _euler[2]);
  // The toes stay flat on the floor while the heel is up.
  setZXY(skeleton, theta, o, leg.toe, 0, -pitch, 0);
}

/** Toe-joint position (y, z) and foot pitch of one foot at gait time τ (cycles), phase offset `offset`. */
function footAt(tau: number, offset: number, stride: number, out: Float64Array): void {
  const STANCE = 0.6,
    LIFT = 0.07,
    TOE_OFF_PITCH = 35 * DEG;
  const t = tau - offset;
  const n = Math.floor(t);
  const u = t - n;
  // The toe is planted a foot's length ahead of where the hips are at mid-stance.
  const plantZ = (k: number) => stride * (k + offset + STANCE / 2) + HUMANOID_SIZES.footLength;
  if (u < STANCE) {
    out[0] = 0;
    out[1] = plantZ(n);
    // Heel rises over the last fifth of the stance.
    out[2] = TOE_OFF_PITCH * ease((u - 0.8 * STANCE) / (0.2 * STANCE));
  } else {
    const s = (u - STANCE) / (1 - STANCE);
    out[0] = LIFT * Math.sin(Math.PI * s);
    out[1] = plantZ(n) + stride * ease(s);
    out[2] = TOE_OFF_PITCH * (1 - ease(s / 0.7));
  }
}

/** The upper body's pose at gait phase u (arm swing, chest counter-rotation, head steady). */
function poseUpperBody(skeleton: Skeleton, theta: Float64Array, o: number, j: Record<string, number>, u: number): void {
  const swing = Math.cos(2 * Math.PI * u);
  // Left side back when the left leg is forward (u = 0); a positive yaw turns +X toward −Z.
  const yaw = 2.5 * DEG * swing;
  setZXY(skeleton, theta, o, j.Spine, 0, 3 * DEG, yaw);
  setZXY(skeleton, theta, o, j.Chest, 0, 0, yaw);
  setZXY(skeleton, theta, o, j.UpperChest, 0, 0, yaw);
  setZXY(skeleton, theta, o, j.Neck, 0, -3 * DEG, -2 * yaw);
  setZXY(skeleton, theta, o, j.Head, 0, 0, -yaw);
  // Arms down by R_Z, swung by R_Y: a left arm along +X goes forward for Y < 0, a right arm for Y > 0,
  // so the same β = A cos 2πu swings them in opposition.
  const beta = 22 * DEG * swing;
  const elbow = 12 * DEG + 8 * DEG * Math.max(0, -swing);
  const elbowR = 12 * DEG + 8 * DEG * Math.max(0, swing);
  setZXY(skeleton, theta, o, j.LeftShoulder, 0, 0, 0);
  setZXY(skeleton, theta, o, j.RightShoulder, 0, 0, 0);
  setZXY(skeleton, theta, o, j.LeftArm, -76 * DEG, 0, beta);
  setZXY(skeleton, theta, o, j.RightArm, 76 * DEG, 0, beta);
  setZXY(skeleton, theta, o, j.LeftForeArm, 0, 0, -elbow);
  setZXY(skeleton, theta, o, j.RightForeArm, 0, 0, elbowR);
  setZXY(skeleton, theta, o, j.LeftHand, -4 * DEG, 0, 0);
  setZXY(skeleton, theta, o, j.RightHand, 4 * DEG, 0, 0);
}

function jointMap(skeleton: Skeleton): Record<string, number> {
  const out: Record<string, number> = {};
  for (const joint of skeleton.joints) out[joint.name] = joint.index;
  return out;
}

/** The built-in walk: planted feet, pelvis bob and sway, arm swing; loops every cycle. */
export function humanoidWalk(options: WalkOptions = {}): Motion {
  const { cycles = 2, period = 1.1, stride = 1.1, fps = 30 } = options;
  const skeleton = humanoidSkeleton();
  const n = skeleton.dofCount;
  const j = jointMap(skeleton);
  const left = legJoints(skeleton, 'Left'),
    right = legJoints(skeleton, 'Right');
  // Frames cover whole cycles without repeating the first pose at the end, so looping is seamless.
  const frames = Math.max(1, Math.round(cycles * period * fps));
  const theta = new Float64Array(frames * n);
  const foot = new Float64Array(3);
  const { hipSide, hipDrop } = HUMANOID_SIZES;
  for (let k = 0; k < frames; k++) {
    const o = k * n;
    const tau = k / (period * fps);
    const u = tau - Math.floor(tau);
    // Hips lowest in double support (u ≈ 0.05, 0.55), highest at mid-stance: y = c − A cos 4π(u − 0.05).
    const hy = 0.885 - 0.03 * Math.cos(4 * Math.PI * (u - 0.05));
    // Sway over the supporting foot: left at u = 0.3, right at u = 0.8.
    const hx = 0.02 * Math.sin(2 * Math.PI * (u - 0.05));
    const hz = stride * tau;
    theta[o] = hx;
    theta[o + 1] = hy;
    theta[o + 2] = hz;
    setZXY(skeleton, theta, o, j.Hips, 0, 0, 0);
    footAt(tau, 0, stride, foot);
    poseLeg(skeleton, theta, o, left, hx + hipSide, hy - hipDrop, hz, hipSide, foot[0], foot[1], foot[2]);
    footAt(tau, 0.5, stride, foot);
    poseLeg(skeleton, theta, o, right, hx - hipSide, hy - hipDrop, hz, -hipSide, foot[0], foot[1], foot[2]);
    poseUpperBody(skeleton, theta, o, j, u);
  }
  return createMotion('Walk (built in)', skeleton, theta, 1 / fps);
}

/** The built-in wave: standing still, right hand raised and waving at 1.5 Hz; loops. */
export function humanoidWave(options: WaveOptions = {}): Motion {
  const { duration = 2, fps = 30 } = options;
  const skeleton = humanoidSkeleton();
  const n = skeleton.dofCount;
  const j = jointMap(skeleton);
  const frames = Math.max(1, Math.round(duration * fps));
  const theta = new Float64Array(frames * n);
  const left = legJoints(skeleton, 'Left'),
    right = legJoints(skeleton, 'Right');
  const { hipSide, hipDrop, footLength } = HUMANOID_SIZES;
  for (let k = 0; k < frames; k++) {
    const o = k * n;
    const t = k / fps;
    // A whole number of waves fits the clip so that it loops.
    const w = Math.sin((2 * Math.PI * Math.max(1, Math.round(1.5 * duration)) * t) / duration);
    const hx = -0.015 - 0.005 * w,
      hy = 0.9,
      hz = 0;
    theta[o] = hx;
    theta[o + 1] = hy;
    theta[o + 2] = hz;
    setZXY(skeleton, theta, o, j.Hips, 0, 0, 0);
    poseLeg(skeleton, theta, o, left, hx + hipSide, hy - hipDrop, hz, hipSide + 0.02, 0, footLength, 0);
    poseLeg(skeleton, theta, o, right, hx - hipSide, hy - hipDrop, hz, -hipSide - 0.02, 0, footLength, 0);
    setZXY(skeleton, theta, o, j.Spine, 2 * DEG, 0, 0);
    setZXY(skeleton, theta, o, j.Chest, 2 * DEG * w, 0, 0);
    setZXY(skeleton, theta, o, j.UpperChest, 0, 0, 0);
    setZXY(skeleton, theta, o, j.Neck, -3 * DEG, 0, 0);
    // The head tilts toward the waving hand and follows it a little.
    setZXY(skeleton, theta, o, j.Head, -6 * DEG, 4 * DEG, -8 * DEG + 3 * DEG * w);
    setZXY(skeleton, theta, o, j.LeftShoulder, 0, 0, 0);
    setZXY(skeleton, theta, o, j.LeftArm, -78 * DEG, 0, -6 * DEG);
    setZXY(skeleton, theta, o, j.LeftForeArm, 0, 0, -10 * DEG);
    setZXY(skeleton, theta, o, j.LeftHand, -5 * DEG, 0, 0);
    // Right arm: a negative Z rotation lifts a bone along −X; the forearm stands up and swings side to side.
    setZXY(skeleton, theta, o, j.RightShoulder, -10 * DEG, 0, 0);
    setZXY(skeleton, theta, o, j.RightArm, -15 * DEG, 0, 25 * DEG);
    setZXY(skeleton, theta, o, j.RightForeArm, -(80 * DEG) + 25 * DEG * w, 0, 0);
    setZXY(skeleton, theta, o, j.RightHand, 10 * DEG * w, 0, 0);
  }
  return createMotion('Wave (built in)', skeleton, theta, 1 / fps);
}
