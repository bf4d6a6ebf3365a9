/**
 * The race's 3D view: the same chain posed by several methods at once, one colour per
 * method, either as ghost poses overlaid in one view ('overlay') or side by side in a
 * row of viewports ('split', one renderer with scissored viewports, so four methods
 * cost one WebGL context). The target is a sphere the user drags: in the plane through
 * the target facing the camera (for a planar chain seen from above, the chain's plane).
 *
 *   const scene = new RaceScene(host, skeleton, effectorJoint, ['#0072b2', …], { onTargetDrag });
 *   scene.setPoses([thetaCcd, thetaGd, …]); scene.setTarget([x, y, z]); scene.setLayout('split');
 *   scene.dispose();
 *
 * Renders on demand (after a change), not every frame.
 */
import {
  AmbientLight,
  Color,
  CylinderGeometry,
  DirectionalLight,
  GridHelper,
  Group,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Plane,
  Raycaster,
  Scene,
  SphereGeometry,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { createFkState, forwardKinematics, type FkState } from '../../kinematics/fk';
import type { Skeleton } from '../../kinematics/skeleton';
import { boneFrame } from '../bone';
import { t } from '../../i18n';

export type RaceLayout = 'overlay' | 'split';

export interface RaceSceneOptions {
  /** Called while the target is dragged (phase 'move') and once when released ('end'). */
  onTargetDrag?(target: [number, number, number], phase: 'move' | 'end'): void;
  readonly layout?: RaceLayout;
}

const _v = new Vector3();
const _ndc = new Vector2();
const _hit = new Vector3();
const sphere = new SphereGeometry(1, 16, 12);
const cylinder = new CylinderGeometry(1, 1, 1, 12);

class PoseView extends Group {
  readonly fk: FkState;
  private readonly positions: Float64Array;
  private readonly joints: Mesh[] = [];
  /** One cylinder per joint with a parent: the bone from the parent to it. */
  private readonly bones: (Mesh | null)[] = [];

  constructor(
    readonly skeleton: Skeleton,
    colour: string,
    private readonly radius: number,
    private readonly effector: number,
  ) {
    super();
    this.fk = createFkState(skeleton);
    const n = skeleton.jointCount;
    this.positions = new Float64Array(3 * n);
    const mat = new MeshStandardMaterial({ color: colour, roughness: 0.5 });
    for (let i = 0; i < n; i++) {
      const m = new Mesh(sphere, mat);
      m.scale.setScalar(i === effector ? radius * 1.5 : radius);
      this.joints.push(m);
      this.add(m);
      const bone = skeleton.parents[i] >= 0 ? new Mesh(cylinder, mat) : null;
      if (bone) this.add(bone);
      this.bones.push(bone);
    }
  }

  setPose(theta: ArrayLike<number>): void {
    forwardKinematics(this.skeleton, theta, this.fk);
    const { p } = this.fk;
    const { parents } = this.skeleton;
    for (let i = 0; i < this.skeleton.jointCount; i++) {
      this.positions[3 * i] = p[3 * i];
      this.positions[3 * i + 1] = p[3 * i + 1];
      this.positions[3 * i + 2] = p[3 * i + 2];
      this.joints[i].position.set(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      const bone = this.bones[i];
      if (!bone) continue;
      const len = boneFrame(p, parents[i], i, bone.position, bone.quaternion);
      bone.visible = len > 1e-9;
      if (bone.visible) bone.scale.set(0.45 * this.radius, len, 0.45 * this.radius);
    }
  }

  /** The effector's world position after the last setPose. */
  effectorPosition(out: Vector3): Vector3 {
    return out.set(
      this.positions[3 * this.effector],
      this.positions[3 * this.effector + 1],
      this.positions[3 * this.effector + 2],
    );
  }
}

export class RaceScene {
  readonly canvas: HTMLCanvasElement;
  private readonly renderer: WebGLRenderer;
  private readonly camera = new PerspectiveCamera(40, 1, 0.01, 500);
  private readonly controls: OrbitControls;
  /** One scene per method for 'split'; in 'overlay' they are drawn into the same viewport. */
  private readonly scenes: Scene[] = [];
  private readonly poses: PoseView[] = [];
  private readonly targets: Mesh[] = [];
  private readonly target = new Vector3();
  private layout: RaceLayout;
  private raf = 0;
  private dragging = false;
  private readonly dragPlane = new Plane();
  private readonly raycaster = new Raycaster();
  private readonly ro: ResizeObserver;
  private readonly reach: number;

  constructor(
    private readonly host: HTMLElement,
    skeleton: Skeleton,
    effector: number,
    colours: readonly string[],
    private readonly options: RaceSceneOptions = {},
  ) {
    this.layout = options.layout ?? 'overlay';
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setScissorTest(true);
    this.canvas = this.renderer.domElement;
    this.canvas.className = 'race-canvas';
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute('aria-label', t().scene.race);
    host.appendChild(this.canvas);

    // The chain's reach Σ|l_i| sets the camera distance and every thickness.
    let reach = 0;
    for (let i = 0; i < skeleton.jointCount; i++)
      reach += Math.hypot(skeleton.offsets[3 * i], skeleton.offsets[3 * i + 1], skeleton.offsets[3 * i + 2]);
    this.reach = reach > 0 ? reach : 1;
    const planar =
      skeleton.dofs.every((d) => d.kind === 'rotation' && d.axis[2] === 1) &&
      Array.from({ length: skeleton.jointCount }, (_, i) => skeleton.offsets[3 * i + 2]).every((z) => z === 0);
    if (planar) this.camera.position.set(0, 0, 3.2 * this.reach);
    else this.camera.position.set(1.6 * this.reach, 1.4 * this.reach, 2.2 * this.reach);
    this.camera.lookAt(0, 0, 0);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.addEventListener('change', () => this.invalidate());

    const radius = 0.035 * this.reach;
    colours.forEach((c, i) => {
      const scene = new Scene();
      scene.background = new Color('#f5f6f8');
      scene.add(new AmbientLight(0xffffff, 1.1));
      const key = new DirectionalLight(0xffffff, 1.6);
      key.position.set(1, 2, 3);
      scene.add(key);
      const grid = new GridHelper(4 * this.reach, 16, 0x9aa2b1, 0xc3c8d2);
      if (planar) grid.rotation.x = Math.PI / 2;
      scene.add(grid);
      // Each later method a little thinner: where two methods reach the same pose (GN and
      // LM often do), the one beneath still shows as a rim instead of vanishing.
      const pose = new PoseView(skeleton, c, radius * (1 - 0.17 * i), effector);
      scene.add(pose);
      const target = new Mesh(
        new SphereGeometry(radius * 1.8, 20, 14),
        new MeshStandardMaterial({ color: '#1b2230', roughness: 0.4 }),
      );
      scene.add(target);
      this.scenes.push(scene);
      this.poses.push(pose);
      this.targets.push(target);
    });

    this.canvas.addEventListener('pointerdown', this.onDown);
    this.canvas.addEventListener('pointermove', this.onMove);
    this.canvas.addEventListener('pointerup', this.onUp);
    this.canvas.addEventListener('pointercancel', this.onUp);
    this.ro = new ResizeObserver(() => this.resize());
    this.ro.observe(host);
    this.resize();
  }

  setPoses(thetas: readonly ArrayLike<number>[]): void {
    thetas.forEach((t, k) => this.poses[k]?.setPose(t));
    this.invalidate();
  }

  setTarget(x: ArrayLike<number>): void {
    this.target.set(x[0], x[1], x[2]);
    for (const t of this.targets) t.position.copy(this.target);
    this.invalidate();
  }

  setLayout(layout: RaceLayout): void {
    this.layout = layout;
    this.resize();
  }

  /** Where the target is on screen in CSS pixels (for tests and tooltips). */
  targetScreen(): [number, number] {
    const r = this.canvas.getBoundingClientRect();
    const rect = this.viewportRect(0, r.width, r.height);
    _v.copy(this.target).project(this.camera);
    return [rect.x + ((_v.x + 1) / 2) * rect.w, r.height - (rect.y + ((_v.y + 1) / 2) * rect.h)];
  }

  dispose(): void {
    cancelAnimationFrame(this.raf);
    this.ro.disconnect();
    this.controls.dispose();
    this.canvas.removeEventListener('pointerdown', this.onDown);
    this.canvas.removeEventListener('pointermove', this.onMove);
    this.canvas.removeEventListener('pointerup', this.onUp);
    this.canvas.removeEventListener('pointercancel', this.onUp);
    for (const s of this.scenes)
      s.traverse((o) => {
        const m = o as Mesh;
        // The shared unit sphere and cylinder stay for the next scene.
        if (m.geometry && m.geometry !== sphere && m.geometry !== cylinder) m.geometry.dispose();
        const mat = m.material as { dispose?: () => void } | undefined;
        mat?.dispose?.();
      });
    this.renderer.dispose();
    this.canvas.remove();
  }

  private viewportRect(k: number, w: number, h: number): { x: number; y: number; w: number; h: number } {
    if (this.layout === 'overlay') return { x: 0, y: 0, w, h };
    // A near-square grid of panes (2 × 2 for four methods), first row at the top.
    const n = this.scenes.length;
    const cols = Math.ceil(Math.sqrt(n)),
      rows = Math.ceil(n / cols);
    const cw = w / cols,
      ch = h / rows;
    const c = k % cols,
      r = Math.floor(k / cols);
    return { x: c * cw, y: h - (r + 1) * ch, w: cw, h: ch };
  }

  private lastSize = '';

  private resize(): void {
    const w = Math.max(1, this.host.clientWidth),
      h = Math.max(1, this.host.clientHeight);
    // Re-allocating the drawing buffer is costly (in software rendering ~100 ms): only on a real change.
    const key = `${w}x${h}x${this.layout}`;
    if (key === this.lastSize) return;
    this.lastSize = key;
    // The canvas is absolutely positioned in the host (CSS), so sizing it cannot resize the host.
    this.renderer.setSize(w, h, false);
    const rect = this.viewportRect(0, w, h);
    this.camera.aspect = rect.w / rect.h;
    this.camera.updateProjectionMatrix();
    this.fitCamera();
    this.invalidate();
  }

  /** Keeps the view direction and moves the camera so a sphere of 1.15 × the reach fits the pane. */
  private fitCamera(): void {
    const halfV = Math.tan(((this.camera.fov / 2) * Math.PI) / 180);
    const half = Math.min(halfV, halfV * this.camera.aspect);
    const dist = (1.15 * this.reach) / half;
    _v.copy(this.camera.position).sub(this.controls.target);
    const len = _v.length();
    if (len > 0) this.camera.position.copy(this.controls.target).addScaledVector(_v, dist / len);
    this.controls.update();
  }

  private invalidate(): void {
    if (this.raf) return;
    this.raf = requestAnimationFrame(() => {
      this.raf = 0;
      this.render();
    });
  }

  private render(): void {
    const w = this.canvas.clientWidth || 1,
      h = this.canvas.clientHeight || 1;
    if (this.layout === 'overlay') {
      // One viewport: the first scene draws its background, grid and target; the other poses are drawn over it.
      this.renderer.setViewport(0, 0, w, h);
      this.renderer.setScissor(0, 0, w, h);
      this.renderer.autoClear = true;
      this.renderer.render(this.scenes[0], this.camera);
      this.renderer.autoClear = false;
      for (let k = 1; k < this.scenes.length; k++) {
        const s = this.scenes[k];
        const bg = s.background;
        s.background = null;
        for (const c of s.children) if (c instanceof GridHelper || this.targets.includes(c as Mesh)) c.visible = false;
        this.renderer.clearDepth();
        this.renderer.render(s, this.camera);
        for (const c of s.children) c.visible = true;
        s.background = bg;
      }
      this.renderer.autoClear = true;
      return;
    }
    this.scenes.forEach((s, k) => {
      const r = this.viewportRect(k, w, h);
      this.renderer.setViewport(r.x, r.y, r.w, r.h);
      this.renderer.setScissor(r.x, r.y, r.w, r.h);
      this.renderer.render(s, this.camera);
    });
  }

  private pick(e: PointerEvent): boolean {
    const r = this.canvas.getBoundingClientRect();
    const x = e.clientX - r.left,
      y = e.clientY - r.top;
    // The pane under the pointer (rects are in GL coordinates, y up).
    const yGl = r.height - y;
    let rect = this.viewportRect(0, r.width, r.height);
    for (let k = 0; k < (this.layout === 'split' ? this.scenes.length : 1); k++) {
      const q = this.viewportRect(k, r.width, r.height);
      if (x >= q.x && x <= q.x + q.w && yGl >= q.y && yGl <= q.y + q.h) {
        rect = q;
        break;
      }
    }
    _ndc.set(((x - rect.x) / rect.w) * 2 - 1, ((yGl - rect.y) / rect.h) * 2 - 1);
    this.raycaster.setFromCamera(_ndc, this.camera);
    return true;
  }

  private readonly onDown = (e: PointerEvent) => {
    this.pick(e);
    // Grab the target when the ray passes within a few radii of it.
    const d = this.raycaster.ray.distanceToPoint(this.target);
    if (d > 0.12 * this.reach) return;
    this.dragging = true;
    this.controls.enabled = false;
    this.canvas.setPointerCapture(e.pointerId);
    this.camera.getWorldDirection(_v);
    this.dragPlane.setFromNormalAndCoplanarPoint(_v, this.target);
    e.preventDefault();
  };

  private readonly onMove = (e: PointerEvent) => {
    if (!this.dragging) return;
    this.pick(e);
    if (!this.raycaster.ray.intersectPlane(this.dragPlane, _hit)) return;
    this.setTarget([_hit.x, _hit.y, _hit.z]);
    this.options.onTargetDrag?.([_hit.x, _hit.y, _hit.z], 'move');
  };

  private readonly onUp = (e: PointerEvent) => {
    if (!this.dragging) return;
    this.dragging = false;
    this.controls.enabled = true;
    if (this.canvas.hasPointerCapture(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
    this.options.onTargetDrag?.([this.target.x, this.target.y, this.target.z], 'end');
  };
}
