import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { chainPreset } from '../../src/explain/chains';
import { fromDegrees, PlaygroundSession } from '../../src/views/playground/session';
import { createAnalysisClient } from '../../src/ui/analysis-client';
import { mountThetaSpacePanel } from '../../src/ui/theta-space/panel';
import { FakeElement, installFakeDom } from './fake-dom';
import { endOfTask, RecordingWorker } from './recording-worker';

describe('mountThetaSpacePanel', () => {
  beforeEach(installFakeDom);
  afterEach(() => {
    vi.unstubAllGlobals();
  });

  function mount() {
    const preset = chainPreset('arm3');
    const session = new PlaygroundSession(preset, 'lm', {}, true, preset.target);
    const worker = new RecordingWorker();
    const client = createAnalysisClient(() => worker);
    const container = new FakeElement('div');
    const theta = fromDegrees(preset, preset.theta0Deg);
    const panel = mountThetaSpacePanel(container as unknown as HTMLElement, {
      problem: session.problem,
      dofs: [0, 1],
      theta,
      client,
      resolution: 40,
    });
    return { session, worker, client, panel, theta };
  }

  it('does post one landscape job for the changes made in one task, of their sum', async () => {
    const { session, worker, client, panel, theta } = mount();
    // Mounting and changing at once (a host whose view moved while the panel loaded).
    session.setTarget(0.2, 1.6, 0);
    panel.setDofs([1, 2]);
    panel.setProblem(session.problem, theta);
    const ready = panel.ready();
    expect(panel.element.dataset.state).toBe('computing');
    await endOfTask();
    expect(worker.jobs.length).toBe(1);
    expect(worker.jobs[0].grid.dofs).toEqual([1, 2]);
    expect(Array.from(worker.jobs[0].problem.effectors[0].target)).toEqual([0.2, 1.6, 0]);
    // ready() taken after the changes resolves once that job's landscape is drawn.
    await ready;
    expect(panel.element.dataset.state).toBe('ready');
    panel.dispose();
    client.dispose();
  });

  it('does post one job per task when changes come in separate tasks', async () => {
    const { session, worker, client, panel } = mount();
    await endOfTask();
    panel.setDofs([0, 2]);
    await endOfTask();
    panel.setDofs([1, 2]);
    panel.setProblem(session.problem);
    await panel.ready();
    expect(worker.jobs.map((j) => j.grid.dofs)).toEqual([
      [0, 1],
      [0, 2],
      [1, 2],
    ]);
    expect(panel.element.dataset.state).toBe('ready');
    panel.dispose();
    client.dispose();
  });

  it('does post nothing once disposed within the task', async () => {
    const { worker, client, panel } = mount();
    panel.setDofs([1, 2]);
    panel.dispose();
    await endOfTask();
    expect(worker.jobs.length).toBe(0);
    client.dispose();
  });
});
