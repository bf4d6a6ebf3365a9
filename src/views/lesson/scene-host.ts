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
import type { LessonRecord, RaceLessonTrace, RaceRecord } from '../../lessons/trace';
import { isNums } from '../../trace/fields';
import { ChainScene, lowestJointY } from '../../scene/chain-scene';
import { chainReach } from '../../explain/chains';
import { eventOverlay } from '../../explain/event-overlay';
import { eulerAxesOf } from '../../explain/euler-axes';
import { EulerAxesView } from '../../scene/euler-axes-view';
import { eulerAxisLength, vectorLabels, type VectorLabel } from '../../explain/vector-labels';
import { textNumber } from '../../explain/tex';
import { layoutLabels } from '../../ui/label-layout';
import { methodColors } from '../../explain/method-colors';
import type { Problem } from '../../solvers/problem';
import { stepDots } from './batch-dots';
import { ViewWatch } from '../../ui/view-watch';
import { CameraFraming } from './camera-framing';
import { raceStanding } from './standings';
import { LessonOverlays } from '../../scene/lesson-overlays';
import { SceneBody } from '../../scene/scene-body';
import { showGeometryOverlays } from './geometry-overlays';
import type { Label } from './scene-label';
import { t } from '../../i18n';
import { jointName } from '../../explain/words';

export interface SceneEvents {
  /** The student dragged the target to (x, y, z); `done` when the drag ended. */
  onTarget(x: number, y: number, z: number, done: boolean): void;
}

/** A chain moving in the xy plane: hinges about z and bones with z = 0. */
export function isPlanar(skeleton: Skeleton): boolean {
  return (
    skeleton.dofs.every((d) =>
      d.kind === 'rotation' ? Math.abs(d.axis[0]) < 1e-12 && Math.abs(d.axis[1]) < 1e-12 : Math.abs(d.axis[2]) < 1e-12,
    ) && skeleton.joints.every((j) => Math.abs(j.offset[2]) < 1e-12)
  );
}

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
  private readonly framing: CameraFraming;
  private target: [number, number, number] | null = null;
  private effector: number;
  private dragging = false;
  private pointMarker: [number, number, number] | null = null;
  private markerEl = document.createElement('div');
  private readonly eulerAxes: EulerAxesView;
  private readonly reach: number;
  /** The names of the vectors the overlays draw at the cursor (e, t, a, φ; a_x, a_y, a_z). */
  private vectors: VectorLabel[] = [];
  private readonly geometry: LessonOverlays;
  /** A character's body (`view.body`), made when a step first asks for it. */
  readonly body: SceneBody;

  constructor(
    host: HTMLElement,
    readonly key: string,
    readonly skeleton: Skeleton,
    run: StepRun,
    events: SceneEvents,
  ) {
    this.planar = isPlanar(skeleton);
    this.fk = createFkState(skeleton);
    this.fkGhost = createFkState(skeleton);
    this.ghostTheta = new Float64Array(skeleton.dofCount);
    this.effector = run.problem?.effectors[0].joint ?? skeleton.jointCount - 1;
    const base = run.problem?.base ?? 0;
    const reach = chainReach(skeleton, base, this.effector);
    this.reach = reach.rMax;
    forwardKinematics(skeleton, run.theta0, this.fk);
    this.scene = new ChainScene(host, {
      // The floor under the start pose: a character's feet, wherever its root channels put the hips.
      floor: lowestJointY(this.fk, skeleton.jointCount),
      skeleton,
      planar: this.planar,
      effector: this.effector,
      base: [this.fk.p[3 * base], this.fk.p[3 * base + 1], this.fk.p[3 * base + 2]],
      rMin: reach.rMin,
      rMax: Math.max(reach.rMax, 1e-3),
      target: [0, 0, 0],
      handle: {
        onDragStart: () => {
          this.dragging = true;
        },
        onMove: (x, y, z) => events.onTarget(x, y, z, false),
        onDragEnd: () => {
          this.dragging = false;
          const p = this.scene.handle.object.position;
          events.onTarget(p.x, p.y, p.z, true);
        },
      },
    });
    this.eulerAxes = new EulerAxesView(eulerAxisLength(reach.rMax));
    this.scene.viewport.scene.add(this.eulerAxes);
    this.geometry = new LessonOverlays(this.scene.scale);
    this.scene.viewport.scene.add(this.geometry);
    this.body = new SceneBody(this.scene.viewport.scene, skeleton);
    this.framing = new CameraFraming(this.scene, skeleton, this.planar, this.effector);
    this.layer.className = 'lv-labels';
    this.layer.setAttribute('aria-hidden', 'true');
    this.markerEl.className = 'lv-point';
    host.appendChild(this.layer);
    this.unsubscribe = this.scene.onFrame(() => {
      this.placeIfMoved();
      return false;
    });
  }

  get canvas(): HTMLCanvasElement {
    return this.scene.viewport.canvas;
  }
  get isDragging(): boolean {
    return this.dragging;
  }

  /** Draws the event at `cursor` of the step's trace, with the step's overlays and highlights. */
  show(state: StepState, run: StepRun, cursor: number, highlights: readonly string[], targetEditable: boolean): void {
    const { trace } = run;
    const e = trace.events[cursor];
    const solved = trace.solve?.events[cursor];
    const ov = new Set(state.view.overlays);
    const s = this.scene;
    // A step about the Jacobian shows the pose J was taken at: the start of the iteration.
    const atJ =
      state.view.formula === 'jacobian' &&
      trace.kind === 'solve' &&
      cursor > 0 &&
      solved !== undefined &&
      'J' in solved;
    const shown = atJ ? trace.solve?.events[cursor - 1] : solved;
    const theta = shown?.theta ?? (isNums(e?.theta) ? e.theta : Array.from(run.theta0));
    forwardKinematics(this.skeleton, theta, this.fk);
    s.setPose(this.fk);
    this.body.show(state.view.body, this.fk);
    s.showFrames = ov.has('frames');
    s.showHinges = ov.has('hinge-axes') || ov.has('limits');
    s.showWorkspace = ov.has('workspace');

    // The target: only where the step has one (not in an FK step).
    const t = run.problem ? run.problem.effectors[0].target : null;
    this.target = t ? [t[0], t[1], t[2]] : null;
    // A batch's event is one of its targets: the handle shows that one.
    const batchTarget = trace.kind === 'batch' && e && isNums(e.target) ? e.target : null;
    if (batchTarget) this.target = [batchTarget[0], batchTarget[1], batchTarget[2]];
    s.handle.object.visible =
      this.target !== null &&
      (ov.has('target') || trace.kind === 'solve' || trace.kind === 'null-space' || batchTarget !== null);
    if (this.target && !this.dragging) s.setTarget(...this.target);
    s.handle.enabled = this.target !== null && targetEditable;

    const o = s.overlays;
    o.hideAll();
    s.setGhost(null);
    this.showBatchTargets(trace, cursor, run.problem);
    this.vectors = [];
    const euler = ov.has('euler-axes') ? eulerAxesOf(this.skeleton, theta, this.fk) : [];
    this.eulerAxes.set(euler);
    const poses = trace.kind === 'race' && e ? this.racePoses(trace, trace.events[cursor]) : null;
    s.setContestants(poses);
    const k = this.effector;
    this.racePosesShown = (poses ?? []).map(({ fk, colour }) => ({
      colour,
      effector: [fk.p[3 * k], fk.p[3 * k + 1], fk.p[3 * k + 2]],
    }));
    if (solved && run.problem && trace.kind === 'solve') {
      const prev = cursor > 0 ? (trace.solve?.events[cursor - 1] ?? null) : null;
      const d = eventOverlay(solved, prev, run.problem, this.fk, run.problem.effectors[0].target);
      if (ov.has('residual')) o.setResidual(shown?.effectors[0] ?? d.effector, run.problem.effectors[0].target);
      if (ov.has('jacobian') && d.columns)
        o.setColumns(d.columns.origin, d.columns.cols, d.columns.n, d.columns.highlight);
      if (ov.has('ccd-vectors') && d.ccd) o.setCcd(d.ccd.pivot, d.ccd.effector, d.ccd.target, d.ccd.axis);
      if (ov.has('ccd-vectors') && d.ccd && solved.type === 'ccd-joint') this.vectors.push(...vectorLabels.ccd(d.ccd));
      if ((ov.has('ghost') || ov.has('step')) && d.ghostTheta && !atJ) {
        this.ghostTheta.set(d.ghostTheta);
        forwardKinematics(this.skeleton, this.ghostTheta, this.fkGhost);
        s.setGhost(this.fkGhost);
      }
    }
    if (ov.has('euler-axes')) this.vectors.push(...vectorLabels.euler(euler, eulerAxisLength(this.reach)));
    showGeometryOverlays(this.geometry, state, run, cursor, this.fk, this.planar);
    this.pointMarker = null;
    if (trace.kind === 'fk-leaf-to-root' && (ov.has('leaf-to-root') || state.view.formula === 'fk-leaf-to-root')) {
      const x = trace.summary.xRootToLeaf;
      this.pointMarker = [x[0], x[1], x[2]];
    }
    this.buildLabels(state, trace, cursor, highlights);
    this.framing.frame(state, run, ov.has('workspace'), this.pointMarker);
    s.requestRender();
    this.place();
  }

  /**
   * Every contestant's pose at a race event, in its method's colour (as on #/race):
   * the event names, per contestant, the index of its own trace's event at the cursor.
   */
  private racePoses(trace: RaceLessonTrace, e: RaceRecord): { fk: FkState; colour: string }[] | null {
    const entries = trace.race.entries;
    const out: { fk: FkState; colour: string }[] = [];
    trace.summary.contestants.forEach((name, i) => {
      const k = raceStanding(e, name)?.event;
      const ev = k !== undefined ? entries[i]?.trace.events[k] : undefined;
      if (!ev) return;
      const fk = (this.contestantFk[i] ??= createFkState(this.skeleton));
      forwardKinematics(this.skeleton, ev.theta, fk);
      out.push({ fk, colour: methodColors[entries[i].kind] });
    });
    return out.length > 0 ? out : null;
  }

  /** The batch's targets up to the cursor, or the other effectors' targets, as dots (stepDots). */
  private showBatchTargets(trace: LessonTrace, cursor: number, problem?: Problem): void {
    const d = stepDots(trace, cursor, problem);
    this.batchTargetsShown = d.batchShown;
    this.scene.setPoints(d.points, d.rgb, d.count);
  }

  /** Labels and highlight rings, rebuilt per step (a handful of elements). */
  private buildLabels(state: StepState, trace: LessonTrace, cursor: number, highlights: readonly string[]): void {
    const ov = new Set(state.view.overlays);
    const e: LessonRecord | undefined = trace.events[cursor];
    this.layer.textContent = '';
    this.labels = [];
    this.rings.length = 0;
    const hl = new Set(highlights);
    // In FK the joints after the cursor's are not computed yet; leaf to root, the point is now in the parent's frame.
    const fkJoint = trace.kind === 'fk' && e && typeof e.joint === 'number' && e.type !== 'start' ? e.joint : Infinity;
    const frameJoint =
      trace.kind === 'fk-leaf-to-root' && e && typeof e.joint === 'number'
        ? e.type === 'start'
          ? e.joint
          : this.skeleton.parents[e.joint]
        : -2;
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
      const xyz = [0, 1, 2].slice(0, this.planar ? 2 : 3).map((k) => textNumber(p[3 * j.index + k], 3));
      el.textContent = ov.has('positions') ? `${jointName(j.name)} (${xyz.join(', ')})` : jointName(j.name);
      if (j.index > fkJoint) el.title = t().lesson.notComputed;
      this.layer.appendChild(el);
      this.labels.push({ el, joint: j.index, hl: isHl });
    });
    if (this.target && this.scene.handle.object.visible && (wantNames || hl.has('target'))) {
      const el = document.createElement('div');
      el.className = 'lv-label target' + (hl.has('target') ? ' hl' : '');
      el.textContent = t().lesson.target;
      this.layer.appendChild(el);
      this.labels.push({ el, joint: -1, special: 'target', hl: hl.has('target') });
    }
    for (const v of this.vectors) {
      const el = document.createElement('div');
      el.className = 'lv-label lv-vector';
      el.style.color = v.colour;
      el.style.fontWeight = '700';
      el.textContent = v.text;
      if (v.sub) el.appendChild(document.createElement('sub')).textContent = v.sub;
      el.dataset.vector = v.text + (v.sub ?? '');
      this.layer.appendChild(el);
      this.labels.push({ el, joint: -2, at: v.at, hl: false });
    }
    // Highlighted names first, so they keep their usual spot; the others step aside
    // (label-layout.ts). Ordered once here (a stable sort keeps the rest in joint order),
    // not on every camera move; the DOM order, and so what is drawn on top, is unchanged.
    this.labels.sort((a, b) => Number(b.hl) - Number(a.hl));
    for (const name of highlights) {
      const joint =
        name === 'effector'
          ? this.effector
          : name === 'base' || name === 'origin'
            ? 0
            : this.skeleton.joints.findIndex((j) => j.name === name);
      if (joint < 0 && name !== 'target') continue;
      if (name === 'target' && !this.target) continue;
      const ring = document.createElement('div');
      ring.className = 'lv-ring';
      ring.dataset.object = name;
      ring.dataset.joint = String(name === 'target' ? -1 : joint);
      this.layer.appendChild(ring);
      this.rings.push(ring);
    }
    for (const { text, at, colour } of this.geometry.labels) {
      const el = document.createElement('div');
      el.className = 'lv-label overlay';
      el.style.color = colour;
      el.textContent = text;
      this.layer.appendChild(el);
      this.labels.push({ el, joint: -1, special: 'overlay', at, hl: false });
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
    const spots = layoutLabels(
      order.map((l) => {
        // A label's size is read once (its text is fixed until the next buildLabels), even when it is 0.
        if (l.w === undefined || l.h === undefined) {
          l.w = l.el.offsetWidth;
          l.h = l.el.offsetHeight;
        }
        const s = l.at ? this.scene.toScreen(...l.at) : this.screenOf(l.special === 'target' ? -1 : l.joint);
        return { x: s.x, y: s.y, w: l.w, h: l.h };
      }),
    );
    order.forEach((l, i) => {
      l.el.style.transform = `translate(${Math.round(spots[i].x)}px, ${Math.round(spots[i].y)}px)`;
    });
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
    const w = c.clientWidth,
      h = c.clientHeight;
    // A new size (the θ-space panel opened, the window changed): frame the same content again.
    if (this.view.resized(w, h)) this.framing.refit();
    // The view matrix, the canvas size and the projection's scale (the aspect changes after a resize).
    if (this.view.changed(this.scene.viewport.camera, w, h)) this.place();
  }

  requestRender(): void {
    this.scene.requestRender();
  }

  dispose(): void {
    this.unsubscribe();
    // Release the WebGL context now: stepping through many lessons must not pile them up.
    this.scene.viewport.renderer.forceContextLoss();
    this.body.dispose();
    this.scene.dispose();
    this.layer.remove();
  }
}
