import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { JointLabels, type LabelScene } from '../../src/ui/joint-labels';
import { ViewWatch } from '../../src/ui/view-watch';
import { chainPreset } from '../../src/explain/chains';
import { createFkState, forwardKinematics } from '../../src/kinematics/fk';
import { FakeElement, installFakeDom } from './fake-dom';

/** A camera as ViewWatch reads it: a view matrix and a projection, both plain arrays. */
function fakeCamera() {
  const camera = {
    matrixWorld: { elements: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1] },
    projectionMatrix: { elements: [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, -1, -1, 0, 0, -0.2, 0] },
    updates: 0,
    updateMatrixWorld() {
      camera.updates++;
    },
  };
  return camera;
}

describe('ViewWatch', () => {
  it('does report the first look, then only a change of view, projection scale or size', () => {
    const cam = fakeCamera();
    const w = new ViewWatch();
    expect(w.changed(cam, 800, 600)).toBe(true);
    expect(w.changed(cam, 800, 600)).toBe(false);
    expect(cam.updates).toBe(2);
    cam.matrixWorld.elements[12] = 0.5;
    expect(w.changed(cam, 800, 600)).toBe(true);
    expect(w.changed(cam, 800, 600)).toBe(false);
    cam.projectionMatrix.elements[0] = 1.5;
    expect(w.changed(cam, 800, 600)).toBe(true);
    expect(w.changed(cam, 801, 600)).toBe(true);
    expect(w.changed(cam, 801, 601)).toBe(true);
    expect(w.changed(cam, 801, 601)).toBe(false);
  });

  it('does tell a resize from the first size, without remembering it', () => {
    const cam = fakeCamera();
    const w = new ViewWatch();
    // No size seen yet: the first one is not a resize.
    expect(w.resized(800, 600)).toBe(false);
    w.changed(cam, 800, 600);
    expect(w.resized(800, 600)).toBe(false);
    expect(w.resized(700, 600)).toBe(true);
    expect(w.resized(700, 600)).toBe(true);
    expect(w.resized(800, 500)).toBe(true);
  });
});

describe('JointLabels', () => {
  beforeEach(installFakeDom);
  afterEach(() => {
    vi.unstubAllGlobals();
  });

  /** A scene that counts its layout reads and projections: x, y straight to pixels. */
  function fakeScene() {
    const counts = { rects: 0, projections: 0 };
    const scene: LabelScene & { camera: ReturnType<typeof fakeCamera> } = {
      camera: fakeCamera(),
      viewport: {
        camera: undefined as never,
        canvas: {
          getBoundingClientRect() {
            counts.rects++;
            return { width: 800, height: 600 };
          },
        } as unknown as Element,
      },
      toScreenIn(size, x, y) {
        counts.projections++;
        return { x: ((x + 1) * size.width) / 2, y: ((1 - y) * size.height) / 2 };
      },
    };
    (scene.viewport as { camera: unknown }).camera = scene.camera;
    return { scene, counts };
  }

  const setup = () => {
    const preset = chainPreset('arm2');
    const fk = createFkState(preset.skeleton);
    forwardKinematics(preset.skeleton, new Float64Array(preset.skeleton.dofCount), fk);
    const host = new FakeElement('div');
    const { scene, counts } = fakeScene();
    const labels = new JointLabels(host as unknown as HTMLElement, preset.skeleton, preset.effector, scene);
    const els = (host.children[0] as FakeElement).children;
    return { preset, fk, scene, counts, labels, els };
  };

  it('does place every label with one canvas-size read, then skip ticks where nothing moved', () => {
    const { fk, counts, labels, els, preset } = setup();
    labels.place(fk.p);
    expect(counts.rects).toBe(1);
    expect(counts.projections).toBe(preset.skeleton.jointCount);
    const placed = els.map((e) => e.style.transform);
    for (const t of placed) expect(t).toMatch(/^translate\(-?\d+px, -?\d+px\)$/);
    for (let tick = 0; tick < 10; tick++) labels.place(fk.p);
    // One size read per place, and no projection while the camera and the pose stay put.
    expect(counts.rects).toBe(11);
    expect(counts.projections).toBe(preset.skeleton.jointCount);
    expect(els.map((e) => e.style.transform)).toEqual(placed);
  });

  it('does place again after a pose change and after a camera move', () => {
    const { fk, scene, counts, labels, els, preset } = setup();
    const n = preset.skeleton.jointCount;
    labels.place(fk.p);
    const before = els.map((e) => e.style.transform);
    const theta = new Float64Array(preset.skeleton.dofCount).fill(0.7);
    forwardKinematics(preset.skeleton, theta, fk);
    labels.place(fk.p);
    expect(counts.projections).toBe(2 * n);
    expect(els.map((e) => e.style.transform)).not.toEqual(before);
    scene.camera.matrixWorld.elements[13] = 0.25;
    labels.place(fk.p);
    expect(counts.projections).toBe(3 * n);
  });

  it('does nothing while hidden, and shows the last placed names when shown again', () => {
    const { fk, counts, labels, els } = setup();
    labels.place(fk.p);
    const placed = els.map((e) => e.style.transform);
    labels.visible = false;
    labels.place(fk.p);
    expect(counts.rects).toBe(1);
    expect(labels.names).toEqual([]);
    labels.visible = true;
    labels.place(fk.p);
    expect(els.map((e) => e.style.transform)).toEqual(placed);
    expect(labels.names.length).toBe(els.length);
  });
});
