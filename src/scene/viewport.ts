/**
 * The 3D viewport: renderer, camera, orbit controls, lights and the render loop.
 *
 * It renders on demand (a frame is drawn only after something changed) because the
 * page shares a laptop with a lecture's slides; `onFrame` callbacks run before each
 * frame (the live re-solve while dragging lives there) and may ask for another one.
 */
import {
  AmbientLight,
  Color,
  DirectionalLight,
  HemisphereLight,
  PerspectiveCamera,
  Scene,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { palette } from '../explain/palette';
import { t } from '../i18n';

export type FrameCallback = (now: number) => boolean | void;

export interface FrameStats {
  /** JS time of the last frame's callbacks (solve and scene update), ms. */
  update: number;
  /** JS time of the last renderer.render call, ms. */
  render: number;
  frames: number;
}

export class Viewport {
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(40, 1, 0.01, 500);
  readonly renderer: WebGLRenderer;
  readonly controls: OrbitControls;
  readonly canvas: HTMLCanvasElement;
  readonly stats: FrameStats = { update: 0, render: 0, frames: 0 };
  /** JS time of the callbacks of the last frames that had work (ms), newest last, at most 600. */
  readonly updateTimes: number[] = [];
  private readonly callbacks = new Set<FrameCallback>();
  private dirty = true;
  private raf = 0;
  private disposed = false;
  private readonly resizeObserver: ResizeObserver;

  constructor(private readonly host: HTMLElement) {
    this.renderer = new WebGLRenderer({ antialias: true, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.canvas = this.renderer.domElement;
    this.canvas.className = 'viewport-canvas';
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute('aria-label', t().scene.viewport);
    host.appendChild(this.canvas);
    this.scene.background = new Color(palette.background);

    // A hemisphere light keeps the unlit side readable; the key light gives the
    // joints their shape. No shadows: they cost frames and add no information.
    this.scene.add(new HemisphereLight(0xffffff, 0xb8bfcc, 1.6));
    this.scene.add(new AmbientLight(0xffffff, 0.35));
    const key = new DirectionalLight(0xffffff, 1.6);
    key.position.set(3, 6, 8);
    this.scene.add(key);

    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(host);
    this.resize();
    this.loop = this.loop.bind(this);
    this.raf = requestAnimationFrame(this.loop);
  }

  /** Looks at `center` from a direction, at a distance that shows a sphere of `radius`. */
  frame(center: Vector3, radius: number, direction: Vector3): void {
    const fov = (this.camera.fov * Math.PI) / 180;
    const fit = Math.min(fov, 2 * Math.atan(Math.tan(fov / 2) * this.camera.aspect));
    const distance = (radius * 1.15) / Math.sin(fit / 2);
    this.camera.position.copy(direction).normalize().multiplyScalar(distance).add(center);
    this.camera.near = distance / 100;
    this.camera.far = distance * 20;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(center);
    this.controls.update();
    this.requestRender();
  }

  onFrame(cb: FrameCallback): () => void {
    this.callbacks.add(cb);
    this.requestRender();
    return () => this.callbacks.delete(cb);
  }

  requestRender(): void {
    this.dirty = true;
  }

  resize(): void {
    const w = Math.max(1, this.host.clientWidth);
    const h = Math.max(1, this.host.clientHeight);
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setSize(w, h, false);
    this.canvas.style.width = '100%';
    this.canvas.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderNow();
  }

  /** Renders immediately (also used by tests to read pixels in the same task). */
  renderNow(): void {
    const t0 = performance.now();
    this.renderer.render(this.scene, this.camera);
    this.stats.render = performance.now() - t0;
    this.dirty = false;
  }

  /**
   * Renders, then reads the whole drawing buffer and returns how many distinct
   * colours it holds: 1 means a blank canvas. Reads right after rendering, in the same
   * task, so it needs no preserveDrawingBuffer. For tests and diagnostics only.
   */
  distinctColours(): number {
    this.renderNow();
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth,
      h = gl.drawingBufferHeight;
    const px = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const seen = new Set<number>();
    for (let i = 0; i < px.length; i += 4) seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
    return seen.size;
  }

  private loop(now: number): void {
    if (this.disposed) return;
    this.raf = requestAnimationFrame(this.loop);
    if (this.callbacks.size > 0) {
      const t0 = performance.now();
      let again = false;
      for (const cb of this.callbacks) if (cb(now)) again = true;
      if (again) this.dirty = true;
      if (again) {
        this.stats.update = performance.now() - t0;
        if (this.updateTimes.push(this.stats.update) > 600) this.updateTimes.shift();
      }
    }
    if (this.dirty) {
      this.renderNow();
      this.stats.frames++;
    }
  }

  dispose(): void {
    this.disposed = true;
    cancelAnimationFrame(this.raf);
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.renderer.dispose();
    this.canvas.remove();
  }
}
