/**
 * Whether a 3D view moved since it was last looked at: the check that lets HTML placed
 * over the canvas (joint names, lesson labels) skip the many animation-frame ticks on
 * which nothing changed. Used by joint-labels.ts and views/lesson/scene-host.ts.
 */

/** What ViewWatch reads of a camera (a three.js PerspectiveCamera fits; no three.js import here). */
export interface WatchedCamera {
  readonly matrixWorld: { readonly elements: ArrayLike<number> };
  readonly projectionMatrix: { readonly elements: ArrayLike<number> };
  updateMatrixWorld(): void;
}

/** A canvas size in CSS pixels. */
export interface ScreenSize {
  readonly width: number;
  readonly height: number;
}

/**
 * Remembers the camera's view matrix, its projection's scale and the canvas size it
 * last saw, so that work placing HTML over a 3D view can be skipped on the many
 * animation-frame ticks where none of them changed.
 */
export class ViewWatch {
  /** The view matrix (16), the canvas width and height, then P[0] and P[5] (they change with the aspect). */
  private readonly last = new Float64Array(20);
  private seen = false;

  /** True when a size was seen before and (width, height) differs from it. Does not remember it. */
  resized(width: number, height: number): boolean {
    const last = this.last;
    return last[16] !== 0 && (last[16] !== width || last[17] !== height);
  }

  /**
   * True on the first call and whenever the camera's view, its projection's scale or
   * the canvas size differ from the last call's; remembers what it saw.
   */
  changed(camera: WatchedCamera, width: number, height: number): boolean {
    camera.updateMatrixWorld();
    const m = camera.matrixWorld.elements;
    const P = camera.projectionMatrix.elements;
    const last = this.last;
    let moved = !this.seen || last[16] !== width || last[17] !== height || last[18] !== P[0] || last[19] !== P[5];
    for (let i = 0; i < 16 && !moved; i++) moved = last[i] !== m[i];
    if (!moved) return false;
    for (let i = 0; i < 16; i++) last[i] = m[i];
    last[16] = width;
    last[17] = height;
    last[18] = P[0];
    last[19] = P[5];
    this.seen = true;
    return true;
  }
}
