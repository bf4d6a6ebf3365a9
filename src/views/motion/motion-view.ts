/**
 * The motion view: open and play BVH files, drag a character's hands and feet with
 * IK, hold targets over a whole clip, export the edited motion.
 *
 * A self-contained module. Mount it into any element:
 *
 *   const view = mountMotionView(container, { bvhUrl, onError });
 *   await view.openFile(file);     // a File from a picker or a drop
 *   await view.openUrl(url);       // same site or any CORS-enabled host
 *   view.openBuiltIn('wave');      // the project's own humanoid clips
 *   view.exportBvh();              // the edited motion as BVH text (also a download button)
 *   view.dispose();
 *
 * Without a URL it opens the built-in walk (made and written by the project itself).
 * A file that fails to load shows "name:line:column: message" in the view and goes
 * to `onError`; the previous motion stays loaded. Files over 2 MB are parsed in a
 * Web Worker with a progress bar. For tests, `window.kinelab.motion` exposes the
 * same handle plus `probe()`, a read-only summary of what is on screen.
 *
 * This file puts the parts together and draws each frame; each part has its module:
 * the toolbar, loading and its status strip, playback, joint picking, the IK panel
 * and drag, clip targets, export, keys and the probe.
 */
import type { BuiltInId } from '../../motion/builtins';
import type { LoadFailure } from '../../motion/bvh-load';
import { clampFrame, frameView, type Motion } from '../../motion/motion';
import { MotionScene } from '../../scene/motion/motion-scene';
import { createAnnouncer } from '../../ui/a11y/announcer';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { createBvhClient } from './bvh-client';
import { BvhExport } from './bvh-export';
import { ClipDocument } from './clip-document';
import { ClipTargetsPanel } from './clip-targets-panel';
import { FileLoading } from './file-loading';
import { HierarchyPanel } from './hierarchy-panel';
import { IkDrag } from './ik-drag';
import { IkPanel } from './ik-panel';
import { JointPicking } from './joint-picking';
import { listenForMotionKeys, viewKeysLabel } from './keyboard';
import { LoadStatus } from './load-status';
import { motionBounds } from './motion-bounds';
import { MotionPlayback } from './playback';
import { PoseMarkers } from './pose-markers';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { probeMotionView } from './probe';
import { MotionToolbar } from './toolbar';
import './motion.css';

export interface MotionViewOptions {
  /** Open this URL instead of the built-in walk. */
  readonly bvhUrl?: string;
  /** Open this built-in clip when there is no URL (default 'walk'). */
  readonly builtIn?: BuiltInId;
  /** Called with "name:line:column: message" when a file fails to load. */
  readonly onError?: (message: string, failure: LoadFailure) => void;
  /** Called with the motion's name when a file or a built-in clip opens. */
  readonly onLoad?: (name: string) => void;
  /** Draw a body around the skeleton from the start (default false: the sticks alone). */
  readonly body?: boolean;
  /** Called when the student shows or hides the body (for the link). */
  readonly onBodyChange?: (on: boolean) => void;
}

export interface MotionViewHandle {
  openFile(file: File): Promise<boolean>;
  openUrl(url: string): Promise<boolean>;
  openBuiltIn(id: BuiltInId): void;
  exportBvh(): string;
  /** Shows or hides the body (as the Body box does, without calling onBodyChange). */
  setBody(on: boolean): void;
  dispose(): void;
}

class MotionView {
  private readonly root = el('div', 'motion-view');
  private readonly stage = el('div', 'stage motion-stage');
  private readonly sidebar = el('aside', 'sidebar motion-sidebar');
  private readonly hierarchyHost = el('div');
  private readonly doc = new ClipDocument();
  private readonly client = createBvhClient();
  private readonly status = new LoadStatus();
  private readonly toolbar: MotionToolbar;
  private readonly scene: MotionScene;
  private readonly playback: MotionPlayback;
  private readonly ik: IkPanel;
  private readonly picking: JointPicking;
  private readonly drag: IkDrag;
  private readonly clipTargets: ClipTargetsPanel;
  private readonly markers: PoseMarkers;
  private readonly loading: FileLoading;
  private readonly exporter: BvhExport;
  private hierarchy: HierarchyPanel | null = null;
  private readonly disposers: (() => void)[] = [];
  /** Says where a key press moved the IK handle. */
  private readonly announcer = createAnnouncer(this.stage);
  /** Whether the pose or its markers changed since the last drawn frame (paused, nothing else draws). */
  private stale = true;
  /** How far one key press moves the IK handle: a fiftieth of the character's size. */
  private keyStep = 0.02;

  constructor(host: HTMLElement, options: MotionViewOptions) {
    const { doc } = this;
    this.toolbar = new MotionToolbar({
      openFile: (f) => {
        void this.openFile(f);
      },
      openBuiltIn: (id) => this.openBuiltIn(id),
      undoRedo: (d) => this.undoRedo(d),
      exportFile: () => {
        void this.exporter.download();
      },
      showBody: (on) => {
        this.setBody(on);
        options.onBodyChange?.(on);
      },
    });
    host.appendChild(this.root);
    this.root.dataset.dropText = t().motion.toolbar.dropHere;
    this.root.append(this.toolbar.element, this.status.element, this.stage, this.sidebar);
    this.scene = new MotionScene(this.stage, {
      onDragStart: () => this.drag.start(),
      onDragMove: (x, y, z) => this.drag.move(x, y, z),
      onDragEnd: () => this.drag.end(),
    });
    this.scene.viewport.canvas.setAttribute('aria-label', viewKeysLabel());
    this.setBody(options.body ?? false);
    const render = () => this.redraw();
    this.playback = new MotionPlayback({ changed: render, setFollowRoot: (on) => this.setFollowRoot(on) });
    this.ik = new IkPanel({
      choiceChanged: () => {
        this.picking.refreshMarks();
        render();
      },
      applyRange: () => this.drag.applyRange(),
    });
    this.picking = new JointPicking(this.scene, this.ik, (j) => this.hierarchy?.select(j));
    this.stage.appendChild(this.picking.hoverLabel);
    const edited = () => {
      this.toolbar.showHistory(doc);
      render();
    };
    this.drag = new IkDrag(doc, this.ik, this.scene, {
      pauseAt: () => {
        this.playback.pause();
        render();
        return this.playback.frame;
      },
      posed: (t0) => this.hierarchy?.refresh(doc.theta, doc.fk, t0, true),
      edited,
    });
    this.clipTargets = new ClipTargetsPanel(doc, this.ik, {
      requestRender: render,
      edited,
      open: (m) => this.setMotion(m),
    });
    this.markers = new PoseMarkers(this.scene);
    this.exporter = new BvhExport(doc, this.client, this.toolbar.exportBtn, options.onError);
    this.loading = new FileLoading(this.client, this.status, {
      show: (m) => this.setMotion(m),
      currentName: () => (doc.loaded ? doc.motion.name : null),
      onError: options.onError,
      onLoad: options.onLoad,
    });
    this.sidebar.append(this.ik.element, this.clipTargets.element, this.hierarchyHost);
    this.root.insertBefore(this.playback.bar.element, this.sidebar);
    this.openBuiltIn(options.builtIn ?? 'walk');
    this.loading.acceptDrops(this.root);
    this.disposers.push(
      listenForMotionKeys(
        {
          undoRedo: (d) => this.undoRedo(d),
          toggleLoop: () => this.playback.toggleLoop(),
          toggleBody: () => {
            this.setBody(!this.toolbar.bodyBox.checked);
            options.onBodyChange?.(this.toolbar.bodyBox.checked);
          },
          step: (d) => this.playback.step(d),
          nudge: (d) => this.nudge(d),
        },
        this.scene.viewport.canvas,
        () => this.keyStep,
      ),
      this.scene.viewport.onFrame((now) => this.tick(now)),
    );
  }

  openBuiltIn(id: BuiltInId): void {
    this.loading.openBuiltIn(id);
  }
  openFile(file: File): Promise<boolean> {
    return this.loading.openFile(file);
  }
  openUrl(url: string): Promise<boolean> {
    return this.loading.openUrl(url);
  }
  exportBvh(): string {
    return this.exporter.text();
  }

  setBody(on: boolean): void {
    this.toolbar.bodyBox.checked = on;
    this.scene.setBody(on);
    this.redraw();
  }

  private setMotion(motion: Motion): void {
    const { doc, scene } = this;
    doc.load(motion);
    this.drag.reset();
    this.clipTargets.reset();
    this.toolbar.showMotion(motion);
    scene.setCharacter(motion.skeleton, motionBounds(motion));
    scene.setFollowRoot(this.playback.followRoot);
    this.hierarchy?.dispose();
    this.hierarchy = new HierarchyPanel(motion.skeleton, (j) => this.picking.select(j));
    this.hierarchyHost.appendChild(this.hierarchy.element);
    this.picking.setSkeleton(motion.skeleton);
    this.ik.setSkeleton(motion.skeleton, motion.frameCount);
    this.playback.setClip(motion.frameCount, motion.frameTime);
    this.toolbar.showHistory(doc);
    this.keyStep = 0.02 * motionBounds(motion).size;
    this.redraw();
  }

  /** The pose, the markers or the bar changed: draw the next frame. */
  private redraw(): void {
    this.stale = true;
    this.scene.viewport.requestRender();
  }

  private nudge(d: [number, number, number]): void {
    const said = this.drag.nudge(d);
    if (said) this.announcer.announce(said);
    else if (this.ik.effector < 0) this.announcer.announce(t().motion.ik.keysNeedEffector);
  }

  private setFollowRoot(on: boolean): void {
    const { scene, doc } = this;
    scene.setFollowRoot(on);
    if (on) scene.frameAt(doc.fk, doc.motion.skeleton.roots[0] ?? 0);
    else scene.frameAll(motionBounds(doc.motion));
    this.redraw();
  }

  private undoRedo(d: -1 | 1): void {
    if (d < 0) this.doc.undo();
    else this.doc.redo();
    this.clipTargets.clipChanged();
    this.toolbar.showHistory(this.doc);
    this.redraw();
  }

  /** Draws the frame: the clip at the playback position, or the live clip-target solve of its frame. */
  private tick(now: number): boolean {
    const { doc, playback, clipTargets } = this;
    if (this.drag.dragging) {
      // While dragging, the pose is the drag's: at most one solve a frame, towards the latest pointer position.
      playback.refresh();
      return this.drag.frame(now);
    }
    const m = doc.motion;
    const playing = playback.playing,
      loop = playback.loop;
    // Paused, a frame is drawn only when something changed (render on demand).
    if (!playing && !this.stale) return false;
    this.stale = false;
    const time = playback.time();
    if (clipTargets.live) {
      const k = clampFrame(m, Math.floor(doc.sampler.framePosition(time, loop)));
      if (!clipTargets.solveLive(k, doc.theta, doc.fk, now, playing)) return false;
    } else {
      doc.sampler.sample(time, loop);
      doc.fk.Q.set(doc.sampler.fk.Q);
      doc.fk.p.set(doc.sampler.fk.p);
      doc.theta.set(frameView(m, playback.frame));
    }
    this.scene.draw(doc.fk, m.skeleton.roots[0] ?? 0);
    // The handle sits on the effector only when paused on the clip's own pose.
    const handle = !playing && !clipTargets.live ? this.ik.effector : -1;
    this.markers.place(doc.fk, handle, this.ik.pins, clipTargets.targets);
    playback.refresh();
    this.hierarchy?.refresh(doc.theta, doc.fk, now, !playing);
    return playing;
  }

  probe(): Record<string, unknown> {
    const { doc, scene, playback, ik, drag } = this;
    return probeMotionView({
      doc,
      scene,
      playback,
      ik,
      drag,
      clipStatus: this.clipTargets.status.textContent ?? '',
      error: this.status.errorText,
      exported: this.exporter.exported,
    });
  }

  /** θ of frame k of the loaded motion (for round-trip checks). */
  frameValues(k: number): number[] {
    return Array.from(frameView(this.doc.motion, k));
  }

  dispose(): void {
    this.loading.cancel();
    for (const d of this.disposers) d();
    this.client.dispose();
    this.playback.dispose();
    this.announcer.dispose();
    this.hierarchy?.dispose();
    this.scene.dispose();
    this.root.remove();
  }
}

export function mountMotionView(container: HTMLElement, options: MotionViewOptions = {}): MotionViewHandle {
  const view = new MotionView(container, options);
  if (options.bvhUrl) void view.openUrl(options.bvhUrl);
  const handle: MotionViewHandle = {
    openFile: (f) => view.openFile(f),
    openUrl: (u) => view.openUrl(u),
    openBuiltIn: (id) => view.openBuiltIn(id),
    exportBvh: () => view.exportBvh(),
    setBody: (on) => view.setBody(on),
    dispose: () => {
      view.dispose();
      withdrawView('motion', testApi);
    },
  };
  const testApi = { ...handle, probe: () => view.probe(), frameValues: (k: number) => view.frameValues(k) };
  exposeView('motion', testApi);
  return handle;
}
