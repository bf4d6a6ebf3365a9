import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { chainPreset } from '../../../src/explain/chains';
import { ThetaSpaceHost, type ThetaView } from '../../../src/views/playground/theta-host';
import { fromDegrees, PlaygroundSession } from '../../../src/views/playground/session';
import { installFakeDom, type FakeElement } from '../../ui/fake-dom';
import { endOfTask, RecordingWorker } from '../../ui/recording-worker';

describe('ThetaSpaceHost', () => {
  beforeEach(installFakeDom);
  afterEach(() => {
    vi.unstubAllGlobals();
  });

  async function setup() {
    const preset = chainPreset('arm3');
    const session = new PlaygroundSession(preset, 'lm', {}, true, preset.target);
    const trace = session.recordFrom(preset.theta0Deg);
    const worker = new RecordingWorker();
    let view: ThetaView = {
      problem: session.problem,
      trace,
      cursor: 0,
      theta0: fromDegrees(preset, preset.theta0Deg),
      dofs: [0, 1],
    };
    // As the playground does: a pick in the panel moves the host's view.
    const host: ThetaSpaceHost = new ThetaSpaceHost(
      {
        onStartPose: () => {},
        onError: (m) => {
          throw new Error(m);
        },
        onDofs: (d) => {
          view = { ...view, dofs: d };
          host.show(view);
        },
      },
      () => worker,
    );
    host.show(view);
    await vi.waitFor(() => expect(host.loaded).not.toBeNull());
    await endOfTask();
    return {
      session,
      worker,
      host,
      get view() {
        return view;
      },
      set view(v: ThetaView) {
        view = v;
        host.show(v);
      },
    };
  }

  it('does start one landscape job when the host changes the DOFs and the problem together', async () => {
    const t = await setup();
    expect(t.worker.jobs.length).toBe(1);
    // The target moves and other DOFs are shown: one change of the host.
    t.session.setTarget(-0.4, 1.5, 0);
    t.view = { ...t.view, dofs: [1, 2] };
    await endOfTask();
    expect(t.worker.jobs.length).toBe(2);
    // The job is of the sum of the changes: the new DOFs, the new target.
    const last = t.worker.jobs[1];
    expect(last.grid.dofs).toEqual([1, 2]);
    expect(Array.from(last.problem.effectors[0].target)).toEqual([-0.4, 1.5, 0]);
    // The one job's landscape is drawn.
    await t.host.loaded!.ready();
    expect(t.host.loaded!.element.dataset.state).toBe('ready');
    t.host.dispose();
  });

  it('does start no job when only the cursor or the start within the slice moves', async () => {
    const t = await setup();
    t.view = { ...t.view, cursor: 3 };
    const theta0 = Float64Array.from(t.view.theta0);
    theta0[0] += 0.3;
    theta0[1] -= 0.2;
    t.view = { ...t.view, theta0 };
    await endOfTask();
    expect(t.worker.jobs.length).toBe(1);
    t.host.dispose();
  });

  it('does start one job when the user picks other DOFs and the host follows', async () => {
    const t = await setup();
    const [pickA] = (t.host.element as unknown as FakeElement).querySelectorAll('select');
    pickA.value = '2';
    pickA.dispatch('change');
    await endOfTask();
    expect(t.view.dofs).toEqual([2, 1]);
    expect(t.worker.jobs.length).toBe(2);
    expect(t.worker.jobs[1].grid.dofs).toEqual([2, 1]);
    t.host.dispose();
  });
});
