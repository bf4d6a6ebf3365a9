/**
 * The 3D figure of a lesson step: the playground's ChainScene (src/scene), set up
 * from the step's resolved state, plus what a lesson adds on top as HTML over the
 * canvas (so no three.js is needed here): joint labels, positions, a ring around each
 * highlighted object, and the camera presets. The scene is built once per chain and
 * reused while the steps keep the same chain, so stepping is instant.
 */
import { createFkState, forwardKinematics, type FkState } from '../../kinematics/fk';
import type { Skeleton } from '../../kinematics/skeleton';
import type { LessonTrace, StepRun, StepState } from '../../lessons';
import { isNums } from '../../trace/fields';
import { ChainScene, lowestJointY } from '../../scene/chain-scene';
import { chainReach } from '../../explain/chains';
import { eventOverlay } from '../../explain/event-overlay';
import { textNumber } from '../../explain/tex';
import { layoutLabels } from '../../ui/label-layout';
import { methodColors } from '../../explain/method-colors';
import { batchDots } from './batch-dots';
import { ViewWatch } from '../../ui/view-watch';

export interface SceneEvents {
  /** The student dragged the target to (x, y, z); `done` when the drag ended. */
  onTarget(x: number, y: number, z: number, done: boolean): void;
}

/** A chain moving in the xy plane: hinges about z and bones with z = 0. */
export function isPlanar(skeleton: Skeleton): boolean {
  return skeleton.dofs.every((d) => (d.kind === 'rotation' ? Math.abs(d.axis[0]) < 1e-12 && Math.abs(d.axis[1]) < 1e-12 : Math.abs(d.axis[2]) < 1e-12))
    && skeleton.joints.every((j) => Math.abs(j.offset[2]) < 1e-12);
}

/** A lesson trace's event record: a solver event, an FK joint, a clip frame, a race or batch position. */
type LessonEvent = LessonTrace['events'][number];

/** The empty points and colours of a step without a batch. */
const NO_POINTS = new Float64Array(0);

const DIRECTIONS: Record<string, [number, number, number]> = {
  front: [0, 0, 1], side: [1, 0, 0], top: [0, 1, 0.01], iso: [1.1, 0.7, 1.6],
};

interface Label { el: HTMLElement; joint: number; special?: string; hl: boolean; w?: number; h?: number }


export class LessonScene {
  readonly scene: ChainScene;
  readonly planar: boolean;
  private readonly fk: FkState;
  private readonly fkGhost: FkState;
  private readonly ghostTheta: Float64Array;
  /** A race's poses at the cursor, one FK state per contestant (made on first use). */
  private readonly contestantFk: FkState[] = [];
  /** How many of a batch's targets the figure shows (for tests). */
  batchTargetsShown = 0;
  /** What the figure shows of a race at the cursor: each contestant's colour and effector (for tests). */
  racePosesShown: { colour: string; effector: [number, number, number] }[] = [];
  private readonly layer = document.createElement('div');
  private labels: Label[] = [];
  private readonly rings: HTMLElement[] = [];
  private readonly unsubscribe: () => void;
  private readonly view = new ViewWatch();
  private cameraKey = '';
  private target: [number, number, number] | null = null;
  private effector: number;
  private dragging = false;
  private pointMarker: [number, number, number] | null = null;
  private markerEl = document.createElement('div');

  constructor(host: HTMLElement, readonly key: string, readonly skeleton: Skeleton, run: StepRun, events: SceneEvents) {
    this.planar = isPlanar(skeleton);
    this.fk = createFkState(skeleton);
    this.fkGhost = createFkState(skeleton);
    this.ghostTheta = new Float64Array(skeleton.dofCount);
    this.effector = run.problem?.effectors[0].joint ?? skeleton.jointCount - 1;
    const base = run.problem?.base ?? 0;
    const reach = chainReach(skeleton, base, this.effector);
    forwardKinematics(skeleton, run.theta0, this.fk);
    this.scene = new ChainScene(host, {
      // The floor under the start pose: a character's feet, wherever its root channels put the hips.
      floor: lowestJointY(this.fk, skeleton.jointCount),
      skeleton, planar: this.planar, effector: this.effector,
      base: [this.fk.p[3 * base], this.fk.p[3 * base + 1], this.fk.p[3 * base + 2]],
      rMin: reach.rMin, rMax: Math.max(reach.rMax, 1e-3), target: [0, 0, 0],
      handle: {
        onDragStart: () => { this.dragging = true; },
        onMove: (x, y, z) => events.onTarget(x, y, z, false),
        onDragEnd: () => {
          this.dragging = false;
          const p = this.scene.handle.object.position;
          events.onTarget(p.x, p.y, p.z, true);
        },
      },
    });
    this.layer.className = 'lv-labels';
    this.layer.setAttribute('aria-hidden', 'true');
    this.markerEl.className = 'lv-point';
    host.appendChild(this.layer);
    this.unsubscribe = this.scene.onFrame(() => { this.placeIfMoved(); return false; });
  }

  get canvas(): HTMLCanvasElement { return this.scene.viewport.canvas; }
  get isDragging(): boolean { return this.dragging; }

  /** Draws the event at `cursor` of the step's trace, with the step's overlays and highlights. */
  show(state: StepState, run: StepRun, cursor: number, highlights: readonly string[], targetEditable: boolean): void {
    const { trace } = run;
    const e = trace.events[cursor];
    const solved = trace.solve?.events[cursor];
    const ov = new Set(state.view.overlays);
    const s = this.scene;
    // A step about the Jacobian shows the pose J was taken at: the start of the iteration.
    const atJ = state.view.formula === 'jacobian' && trace.kind === 'solve' && cursor > 0 && solved !== undefined && 'J' in solved;
    const shown = atJ ? trace.solve?.events[cursor - 1] : solved;
    const theta = shown?.theta ?? (isNums(e?.theta) ? e.theta : Array.from(run.theta0));
    forwardKinematics(this.skeleton, theta, this.fk);
    s.setPose(this.fk);
    s.showFrames = ov.has('frames');
    s.showHinges = ov.has('hinge-axes') || ov.has('limits');
    s.showWorkspace = ov.has('workspace');

    // The target: only where the step has one (not in an FK step).
    const t = run.problem ? run.problem.effectors[0].target : null;
    this.target = t ? [t[0], t[1], t[2]] : null;
    // A batch's event is one of its targets: the handle shows that one.
    const batchTarget = trace.kind === 'batch' && e && isNums(e.target) ? e.target : null;
    if (batchTarget) this.target = [batchTarget[0], batchTarget[1], batchTarget[2]];
    s.handle.object.visible = this.target !== null && (ov.has('target') || trace.kind === 'solve' || batchTarget !== null);
    if (this.target && !this.dragging) s.setTarget(...this.target);
    s.handle.enabled = this.target !== null && targetEditable;

    const o = s.overlays;
    o.hideAll();
    s.setGhost(null);
    this.showBatchTargets(trace, e);
    const poses = trace.kind === 'race' && e ? this.racePoses(trace, e) : null;
    s.setContestants(poses);
    const k = this.effector;
    this.racePosesShown = (poses ?? []).map(({ fk, colour }) => ({ colour, effector: [fk.p[3 * k], fk.p[3 * k + 1], fk.p[3 * k + 2]] }));
    if (solved && run.problem && trace.kind === 'solve') {
      const prev = cursor > 0 ? trace.solve?.events[cursor - 1] ?? null : null;
      const d = eventOverlay(solved, prev, run.problem, this.fk, run.problem.effectors[0].target);
      if (ov.has('residual')) o.setResidual(shown?.effectors[0] ?? d.effector, run.problem.effectors[0].target);
      if (ov.has('jacobian') && d.columns) o.setColumns(d.columns.origin, d.columns.cols, d.columns.n, d.columns.highlight);
      if (ov.has('ccd-vectors') && d.ccd) o.setCcd(d.ccd.pivot, d.ccd.effector, d.ccd.target, d.ccd.axis);
      if ((ov.has('ghost') || ov.has('step')) && d.ghostTheta && !atJ) {
        this.ghostTheta.set(d.ghostTheta);
        forwardKinematics(this.skeleton, this.ghostTheta, this.fkGhost);
        s.setGhost(this.fkGhost);
      }
    }
    this.pointMarker = null;
    if (trace.kind === 'fk-leaf-to-root' && (ov.has('leaf-to-root') || state.view.formula === 'fk-leaf-to-root')) {
      const x = trace.summary.xRootToLeaf as number[] | undefined;
      if (x) this.pointMarker = [x[0], x[1], x[2]];
    }
    this.buildLabels(state, trace, cursor, highlights);
    this.frameCamera(state, run, ov.has('workspace'));
    s.requestRender();
    this.place();
  }

  /**
   * Every contestant's pose at a race event, in its method's colour (as on #/race):
   * the event names, per contestant, the index of its own trace's event at the cursor.
   */
  private racePoses(trace: LessonTrace, e: LessonEvent): { fk: FkState; colour: string }[] | null {
    const names = trace.summary.contestants as string[] | undefined;
    const entries = trace.race?.entries;
    if (!names || !entries) return null;
    const out: { fk: FkState; colour: string }[] = [];
    names.forEach((name, i) => {
      const at = e[name];
      const k = typeof at === 'object' && at !== null && 'event' in at && typeof at.event === 'number' ? at.event : undefined;
      const ev = k !== undefined ? entries[i]?.trace.events[k] : undefined;
      if (!ev) return;
      const fk = (this.contestantFk[i] ??= createFkState(this.skeleton));
      forwardKinematics(this.skeleton, ev.theta, fk);
      out.push({ fk, colour: methodColors[entries[i].kind] });
    });
    return out.length > 0 ? out : null;
  }

  /**
   * A batch's targets up to the cursor's as dots coloured by batchDotColour, so the
   * misses show where they cluster (near the edge of the reach, mostly).
   */
  private showBatchTargets(trace: LessonTrace, e: LessonEvent | undefined): void {
    const batch = trace.kind === 'batch' ? trace.batch : undefined;
    // No dots: the cloud returns at once when it shows none already (every non-batch step).
    if (!batch || !e) { this.scene.setPoints(NO_POINTS, NO_POINTS, 0); this.batchTargetsShown = 0; return; }
    const dots = batchDots(batch);
    const index = typeof e.index === 'number' ? e.index : 0;
    this.batchTargetsShown = Math.min(index, batch.count);
    // The same arrays for the whole batch: a cursor step forward writes only the new dots.
    this.scene.setPoints(dots.points, dots.rgb, this.batchTargetsShown);
  }

  /** Labels and highlight rings, rebuilt per step (a handful of elements). */
  private buildLabels(state: StepState, trace: LessonTrace, cursor: number, highlights: readonly string[]): void {
    const ov = new Set(state.view.overlays);
    const e = trace.events[cursor] as Record<string, unknown> | undefined;
    this.layer.textContent = '';
    this.labels = [];
    this.rings.length = 0;
    const hl = new Set(highlights);
    // In FK the joints after the cursor's are not computed yet; leaf to root, the point is now in the parent's frame.
    const fkJoint = trace.kind === 'fk' && e && typeof e.joint === 'number' && e.type !== 'start' ? e.joint : Infinity;
    const frameJoint = trace.kind === 'fk-leaf-to-root' && e && typeof e.joint === 'number'
      ? (e.type === 'start' ? e.joint : this.skeleton.parents[e.joint]) : -2;
    // In a race the figure is four arms: names on one of them would mislead.
    const wantNames = ov.has('labels') || ov.has('positions');
    const showNames = wantNames && trace.kind !== 'race';
    // A character's two dozen names would cover it: there only the highlighted ones and the root.
    const crowded = this.skeleton.jointCount > 12;
    this.skeleton.joints.forEach((j) => {
      const isHl = hl.has(j.name);
      if ((!showNames || (crowded && j.parent >= 0)) && !isHl) return;
      const el = document.createElement('div');
      el.className = 'lv-label';
      if (isHl) el.classList.add('hl');
      if (j.index > fkJoint) el.classList.add('pending');
      if (j.index === fkJoint || j.index === frameJoint) el.classList.add('current');
      const p = this.fk.p;
      el.textContent = ov.has('positions')
        ? `${j.name} (${textNumber(p[3 * j.index], 3)}, ${textNumber(p[3 * j.index + 1], 3)}${this.planar ? '' : `, ${textNumber(p[3 * j.index + 2], 3)}`})`
        : j.name;
      if (j.index > fkJoint) el.title = 'not computed yet';
      this.layer.appendChild(el);
      this.labels.push({ el, joint: j.index, hl: isHl });
    });
    if (this.target && this.scene.handle.object.visible && (wantNames || hl.has('target'))) {
      const el = document.createElement('div');
      el.className = 'lv-label target' + (hl.has('target') ? ' hl' : '');
      el.textContent = 'target x̃';
      this.layer.appendChild(el);
      this.labels.push({ el, joint: -1, special: 'target', hl: hl.has('target') });
    }
    // Highlighted names first, so they keep their usual spot; the others step aside
    // (label-layout.ts). Ordered once here (a stable sort keeps the rest in joint order),
    // not on every camera move; the DOM order, and so what is drawn on top, is unchanged.
    this.labels.sort((a, b) => Number(b.hl) - Number(a.hl));
    for (const name of highlights) {
      const joint = name === 'effector' ? this.effector : name === 'base' || name === 'origin' ? 0 : this.skeleton.joints.findIndex((j) => j.name === name);
      if (joint < 0 && name !== 'target') continue;
      if (name === 'target' && !this.target) continue;
      const ring = document.createElement('div');
      ring.className = 'lv-ring';
      ring.dataset.object = name;
      ring.dataset.joint = String(name === 'target' ? -1 : joint);
      this.layer.appendChild(ring);
      this.rings.push(ring);
    }
    if (this.pointMarker) {
      this.markerEl.textContent = 'x';
      this.layer.appendChild(this.markerEl);
    }
  }

  /** Screen position of a joint, or of the target for −1. */
  private screenOf(joint: number): { x: number; y: number } {
    if (joint < 0) {
      const t = this.target ?? [0, 0, 0];
      return this.scene.toScreen(t[0], t[1], t[2]);
    }
    const p = this.fk.p;
    return this.scene.toScreen(p[3 * joint], p[3 * joint + 1], p[3 * joint + 2]);
  }

  private place(): void {
    // this.labels is in layout order already: highlighted first (buildLabels).
    const order = this.labels;
    const spots = layoutLabels(order.map((l) => {
      // A label's size is read once (its text is fixed until the next buildLabels), even when it is 0.
      if (l.w === undefined || l.h === undefined) { l.w = l.el.offsetWidth; l.h = l.el.offsetHeight; }
      const s = this.screenOf(l.special === 'target' ? -1 : l.joint);
      return { x: s.x, y: s.y, w: l.w, h: l.h };
    }));
    order.forEach((l, i) => { l.el.style.transform = `translate(${Math.round(spots[i].x)}px, ${Math.round(spots[i].y)}px)`; });
    for (const r of this.rings) {
      const s = this.screenOf(Number(r.dataset.joint));
      r.style.transform = `translate(${Math.round(s.x)}px, ${Math.round(s.y)}px)`;
    }
    if (this.pointMarker) {
      const s = this.scene.toScreen(...this.pointMarker);
      this.markerEl.style.transform = `translate(${Math.round(s.x)}px, ${Math.round(s.y)}px)`;
    }
  }

  /** Re-places the labels when the camera or the canvas size changed (checked once per frame). */
  private placeIfMoved(): void {
    const c = this.canvas;
    const w = c.clientWidth, h = c.clientHeight;
    // A new size (the θ-space panel opened, the window changed): frame the same content again.
    if (this.view.resized(w, h) && this.framing) this.applyFrame(this.framing.cam, this.framing.box);
    // The view matrix, the canvas size and the projection's scale (the aspect changes after a resize).
    if (this.view.changed(this.scene.viewport.camera, w, h)) this.place();
  }

  /**
   * Frames the step's content (every pose of its trace and its target) from the
   * step's camera preset. It keeps the framing between steps of the same scene and
   * camera unless the new content leaves it, so the picture does not jump.
   */
  private frameCamera(state: StepState, run: StepRun, workspace: boolean): void {
    const cam = state.view.camera;
    const box = this.contentBox(run, workspace);
    const key = JSON.stringify(cam) + String(workspace);
    if (key === this.cameraKey && !this.outside(box)) return;
    this.cameraKey = key;
    this.framing = { cam, box };
    this.applyFrame(cam, box);
  }

  private framing: { cam: StepState['view']['camera']; box: number[] } | null = null;

  private applyFrame(cam: StepState['view']['camera'], box: number[]): void {
    const center = cam.lookAt ?? [(box[0] + box[3]) / 2, (box[1] + box[4]) / 2, (box[2] + box[5]) / 2];
    const v = this.scene.viewport;
    const camera = v.camera;
    let dir = DIRECTIONS[cam.preset ?? (this.planar ? 'front' : 'iso')] ?? DIRECTIONS.iso;
    if (cam.position) dir = [cam.position[0] - center[0], cam.position[1] - center[1], cam.position[2] - center[2]];
    const len = Math.hypot(dir[0], dir[1], dir[2]) || 1;
    const d = [dir[0] / len, dir[1] / len, dir[2] / len];
    // The camera's right r = up × d and true up u = d × r (up is y): the box's half
    // extents across and up the picture, and along the view, decide the distance.
    let r = [d[2], 0, -d[0]];
    const rl = Math.hypot(r[0], r[1], r[2]);
    r = rl > 1e-9 ? [r[0] / rl, r[1] / rl, r[2] / rl] : [1, 0, 0];
    const u = [d[1] * r[2] - d[2] * r[1], d[2] * r[0] - d[0] * r[2], d[0] * r[1] - d[1] * r[0]];
    const tanV = Math.tan((camera.fov * Math.PI) / 360);
    // The canvas's size now (the camera's aspect follows a resize only after layout).
    const host = this.canvas.parentElement ?? this.canvas;
    const aspect = host.clientWidth > 0 && host.clientHeight > 0 ? host.clientWidth / host.clientHeight : camera.aspect;
    const tanH = tanV * aspect;
    // Each corner of the box, at depth q·d towards the camera and q·r, q·u across and up,
    // is in the picture when distance ≥ q·d + |q·r| / tanH and ≥ q·d + |q·u| / tanV; the
    // largest over the corners frames the box exactly (a ball's box seen from iso is no
    // longer pushed back by its nearest corner's depth plus its widest corner's width).
    // Room around the content: across, about 90 px a side for the markers and the labels
    // to their right (a target at the edge of the box kept only half its ring and label),
    // between 15 % and 35 %.
    const halfPx = host.clientWidth > 0 ? host.clientWidth / 2 : 400;
    const marginX = Math.min(1.35, Math.max(1.15, halfPx / Math.max(1, halfPx - 90)));
    // Up and down, about 80 px a side for the status line and the legend over the picture
    // (a canvas shortened by a plot needs more than 30 %), between 30 % and 60 %.
    const halfPy = host.clientHeight > 0 ? host.clientHeight / 2 : 300;
    const marginY = Math.min(1.6, Math.max(1.3, halfPy / Math.max(1, halfPy - 80)));
    const minHalf = 0.35;
    let distance = Math.max((minHalf * marginX) / tanH, (minHalf * marginY) / tanV);
    for (let c = 0; c < 8; c++) {
      const q = [(c & 1 ? box[3] : box[0]) - center[0], (c & 2 ? box[4] : box[1]) - center[1], (c & 4 ? box[5] : box[2]) - center[2]];
      const across = Math.abs(q[0] * r[0] + q[1] * r[1] + q[2] * r[2]) * marginX;
      const up = Math.abs(q[0] * u[0] + q[1] * u[1] + q[2] * u[2]) * marginY;
      const depth = q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
      distance = Math.max(distance, depth + across / tanH, depth + up / tanV);
    }
    if (cam.position) distance = len;
    distance /= cam.zoom ?? 1;
    camera.position.set(center[0] + d[0] * distance, center[1] + d[1] * distance, center[2] + d[2] * distance);
    camera.near = distance / 100;
    camera.far = distance * 20;
    camera.updateProjectionMatrix();
    v.controls.target.set(center[0], center[1], center[2]);
    v.controls.update();
    camera.updateMatrixWorld();
    this.framedBox = box;
    v.requestRender();
  }

  private framedBox: number[] = [0, 0, 0, 0, 0, 0];

  private outside(box: number[]): boolean {
    const f = this.framedBox;
    // Only the frame's own margin is spare: content past the framed box would be cut off at
    // the canvas edge (lesson 4's stretched arm put its target half outside the picture).
    const pad = 0;
    return box[0] < f[0] - pad || box[1] < f[1] - pad || box[2] < f[2] - pad || box[3] > f[3] + pad || box[4] > f[4] + pad || box[5] > f[5] + pad;
  }

  /** [minX, minY, minZ, maxX, maxY, maxZ] over the trace's poses (up to 200 of each trace) and the target. */
  private contentBox(run: StepRun, workspace: boolean): number[] {
    const b = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    const add = (x: number, y: number, z: number) => {
      b[0] = Math.min(b[0], x); b[1] = Math.min(b[1], y); b[2] = Math.min(b[2], z);
      b[3] = Math.max(b[3], x); b[4] = Math.max(b[4], y); b[5] = Math.max(b[5], z);
    };
    const fk = this.fkGhost;
    // A race draws every contestant's poses: frame all of their traces, not only the first's.
    const traces = run.trace.kind === 'race' && run.trace.race ? run.trace.race.entries.map((e) => e.trace.events) : [run.trace.events];
    for (const ev of traces) {
      const every = Math.max(1, Math.ceil(ev.length / 200));
      for (let i = 0; i < ev.length; i = i === ev.length - 1 ? ev.length : Math.min(i + every, ev.length - 1)) {
        const theta = ev[i].theta as ArrayLike<number> | undefined;
        if (!theta) continue;
        forwardKinematics(this.skeleton, theta, fk);
        for (let j = 0; j < this.skeleton.jointCount; j++) add(fk.p[3 * j], fk.p[3 * j + 1], fk.p[3 * j + 2]);
      }
    }
    if (run.trace.kind === 'batch' && run.trace.batch) {
      const { points } = batchDots(run.trace.batch);
      for (let i = 0; i < points.length; i += 3) add(points[i], points[i + 1], points[i + 2]);
    }
    if (!Number.isFinite(b[0])) add(0, 0, 0);
    if (run.problem) for (const e of run.problem.effectors) add(e.target[0], e.target[1], e.target[2]);
    if (this.pointMarker) add(...this.pointMarker);
    if (workspace) {
      // The reachable region around the base: a disc in the plane, a ball in space.
      const base = run.problem?.base ?? 0;
      const r = chainReach(this.skeleton, base, this.effector).rMax;
      forwardKinematics(this.skeleton, run.theta0, fk);
      const [x, y, z] = [fk.p[3 * base], fk.p[3 * base + 1], fk.p[3 * base + 2]];
      add(x - r, y - r, this.planar ? z : z - r);
      add(x + r, y + r, this.planar ? z : z + r);
    }
    return b;
  }

  requestRender(): void { this.scene.requestRender(); }

  dispose(): void {
    this.unsubscribe();
    // Release the WebGL context now: stepping through many lessons must not pile them up.
    this.scene.viewport.renderer.forceContextLoss();
    this.scene.dispose();
    this.layer.remove();
  }
}
