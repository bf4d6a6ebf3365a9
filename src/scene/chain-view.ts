/**
 * A skeleton drawn from its FK state: a sphere per joint (larger and lighter for a
 * ball joint), a cylinder per bone, each hinge's axis as a short rod with its limit
 * arc, the end effector, and (on demand) each joint's local frame as RGB axes.
 *
 * The same class draws the ghost pose (Δθ applied) with a translucent material.
 */
import {
  CylinderGeometry,
  DoubleSide,
  Group,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Quaternion,
  RingGeometry,
  SphereGeometry,
  Vector3,
} from 'three';
import type { FkState } from '../kinematics/fk';
import type { Skeleton } from '../kinematics/skeleton';
import { Arrow, arrowMaterial } from './arrow';
import { boneFrame } from './bone';
import { palette } from '../explain/palette';

const sphere = new SphereGeometry(1, 24, 16);
const cylinder = new CylinderGeometry(1, 1, 1, 16);
const _y = new Vector3(0, 1, 0);
const _q = new Quaternion();
const _qParent = new Quaternion();
const _axis = new Vector3();

export interface ChainViewOptions {
  /** A length typical of the bones; every thickness is a fraction of it. */
  readonly scale: number;
  readonly ghost?: boolean;
  /**
   * A ghost in one solid colour (a method's pose in a race, its colour from
   * method-colors.ts) instead of the step colour; more opaque, so that four of them
   * stay apart where they cross.
   */
  readonly tint?: string;
  /** Index of the effector joint, drawn in the effector colour. */
  readonly effector?: number;
}

interface HingeDecor {
  readonly joint: number;
  readonly dof: number;
  readonly group: Group;
}

export class ChainView extends Group {
  private readonly joints: Mesh[] = [];
  private readonly bones: (Mesh | null)[] = [];
  private readonly frames: Group[] = [];
  private readonly hinges: HingeDecor[] = [];
  private readonly frameArrows: Arrow[][] = [];
  private readonly framesGroup = new Group();
  private readonly hingesGroup = new Group();
  private readonly boneRadius: number;
  private readonly frameLength: number;

  constructor(
    readonly skeleton: Skeleton,
    readonly options: ChainViewOptions,
  ) {
    super();
    const s = options.scale;
    this.boneRadius = 0.055 * s;
    this.frameLength = 0.38 * s;
    const ghost = (options.ghost ?? false) || options.tint !== undefined;
    const mat = (color: string) =>
      options.tint !== undefined
        ? new MeshStandardMaterial({ color: options.tint, transparent: true, opacity: 0.8, roughness: 0.6 })
        : ghost
          ? new MeshStandardMaterial({
              color: palette.step,
              transparent: true,
              opacity: 0.38,
              depthWrite: false,
              roughness: 0.8,
            })
          : new MeshStandardMaterial({ color, roughness: 0.5, metalness: 0.05 });
    const boneMat = mat(palette.bone);
    const jointMat = mat(palette.joint);
    const ballMat = mat(palette.ball);
    const effMat = mat(palette.effector);

    for (const j of skeleton.joints) {
      const isBall = j.kind === 'ball' || j.kind === 'free';
      const m = new Mesh(sphere, j.index === options.effector ? effMat : isBall ? ballMat : jointMat);
      const r = j.index === options.effector ? 0.13 * s : isBall ? 0.14 * s : j.dofs.length === 0 ? 0.07 * s : 0.1 * s;
      m.scale.setScalar(r);
      m.name = `joint:${j.name}`;
      this.joints.push(m);
      this.add(m);
      if (j.parent >= 0 && Math.hypot(...j.offset) > 1e-9) {
        const b = new Mesh(cylinder, boneMat);
        b.name = `bone:${j.name}`;
        this.bones.push(b);
        this.add(b);
      } else this.bones.push(null);
    }
    if (ghost) return;

    this.add(this.framesGroup, this.hingesGroup);
    this.framesGroup.visible = false;
    const axisMats = [arrowMaterial(palette.axisX), arrowMaterial(palette.axisY), arrowMaterial(palette.axisZ)];
    for (let i = 0; i < skeleton.jointCount; i++) {
      const g = new Group();
      const arrows = axisMats.map((mm) => new Arrow(mm, 0.02 * s));
      arrows[0].setVector(0, 0, 0, this.frameLength, 0, 0);
      arrows[1].setVector(0, 0, 0, 0, this.frameLength, 0);
      arrows[2].setVector(0, 0, 0, 0, 0, this.frameLength);
      g.add(...arrows);
      this.frameArrows.push(arrows);
      this.frames.push(g);
      this.framesGroup.add(g);
    }
    this.buildHinges();
  }

  /** Hinge axis rods and limit arcs, in the frame of the joint before its own rotation. */
  private buildHinges(): void {
    const s = this.options.scale;
    const rodMat = new MeshStandardMaterial({ color: palette.hinge, roughness: 0.6 });
    const arcMat = new MeshBasicMaterial({
      color: palette.limitArc,
      side: DoubleSide,
      transparent: true,
      opacity: 0.55,
      depthWrite: false,
    });
    const { skeleton } = this;
    for (const j of skeleton.joints) {
      if (j.dofs.length !== 1 || j.dofs[0].kind !== 'rotation') continue;
      const d = j.dofs[0];
      const group = new Group();
      // The rod lies along the hinge axis a (local frame): a cylinder's y turned onto a.
      const rod = new Mesh(cylinder, rodMat);
      rod.scale.set(0.03 * s, 0.42 * s, 0.03 * s);
      rod.quaternion.setFromUnitVectors(_y, _axis.set(d.axis[0], d.axis[1], d.axis[2]));
      group.add(rod);
      // The arc spans [θmin, θmax] measured from the rest direction of the first child's bone.
      const child = j.children.find((c) => Math.hypot(...skeleton.joints[c].offset) > 1e-9);
      if (child !== undefined && Number.isFinite(d.min) && Number.isFinite(d.max)) {
        const arc = new Mesh(new RingGeometry(0.22 * s, 0.42 * s, 48, 1, d.min, d.max - d.min), arcMat);
        // RingGeometry lies in its xy plane with θ measured from +x about +z. Turn +z onto
        // the hinge axis and +x onto the rest bone direction (projected off the axis).
        const off = skeleton.joints[child].offset;
        const zAxis = new Vector3(d.axis[0], d.axis[1], d.axis[2]);
        const xAxis = new Vector3(off[0], off[1], off[2]);
        xAxis.addScaledVector(zAxis, -xAxis.dot(zAxis));
        if (xAxis.lengthSq() > 1e-12) {
          xAxis.normalize();
          const yAxis = new Vector3().crossVectors(zAxis, xAxis);
          arc.quaternion.setFromRotationMatrix(new Matrix4().makeBasis(xAxis, yAxis, zAxis));
          group.add(arc);
        }
      }
      this.hinges.push({ joint: j.index, dof: d.index, group });
      this.hingesGroup.add(group);
    }
  }

  set showFrames(v: boolean) {
    this.framesGroup.visible = v;
  }
  get showFrames(): boolean {
    return this.framesGroup.visible;
  }
  set showHinges(v: boolean) {
    this.hingesGroup.visible = v;
  }
  get showHinges(): boolean {
    return this.hingesGroup.visible;
  }

  /** Moves every mesh to the pose in `fk` (Q_i, p_i filled by forwardKinematics). */
  update(fk: FkState): void {
    const { Q, p, R } = fk;
    const { skeleton } = this;
    for (let i = 0; i < skeleton.jointCount; i++) {
      this.joints[i].position.set(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      const bone = this.bones[i];
      if (bone) {
        const len = boneFrame(p, skeleton.parents[i], i, bone.position, bone.quaternion);
        bone.visible = len > 1e-9;
        if (bone.visible) bone.scale.set(this.boneRadius, len, this.boneRadius);
      }
      if (this.frames.length > 0) {
        const f = this.frames[i];
        f.position.set(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
        f.quaternion.set(Q[4 * i], Q[4 * i + 1], Q[4 * i + 2], Q[4 * i + 3]);
      }
    }
    // A hinge's arc is fixed in the frame the joint rotates in: Q_parent (the world for a
    // root), i.e. Q_i R_iᵀ, at p_i.
    for (const h of this.hinges) {
      const i = h.joint;
      _q.set(Q[4 * i], Q[4 * i + 1], Q[4 * i + 2], Q[4 * i + 3]);
      _qParent.set(-R[4 * i], -R[4 * i + 1], -R[4 * i + 2], R[4 * i + 3]);
      _q.multiply(_qParent);
      h.group.position.set(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      h.group.quaternion.copy(_q);
    }
  }
}
