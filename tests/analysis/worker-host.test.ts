import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { createAnalysisHost } from '../../src/analysis/worker-host';
import type { AnalysisResponse } from '../../src/analysis/worker-protocol';
import { landscapeJob, runJob, type Landscape } from '../../src/analysis';

const problem = createProblem({ skeleton: planarArm([1, 0.7]), effectors: [{ joint: 'end', target: [0.6, 0.9, 0] }] });
const noSolvers = () => {
  throw new Error('no solver in this test');
};

/** A host whose replies are collected; resolves when `until` sees the message it waits for. */
function harness(until: (m: AnalysisResponse) => boolean) {
  const messages: AnalysisResponse[] = [];
  let resolve!: () => void;
  const finished = new Promise<void>((r) => (resolve = r));
  const host = createAnalysisHost((m) => {
    messages.push(m);
    if (until(m)) resolve();
  }, noSolvers);
  return { host, messages, finished };
}

describe('createAnalysisHost', () => {
  it('runs a landscape in slices, reports non-decreasing progress, and returns the same values as the job run directly', async () => {
    const { host, messages, finished } = harness((m) => m.type === 'result' || m.type === 'error');
    host({ type: 'landscape', id: 7, problem, grid: { resolution: 300 } });
    await finished;
    const progress = messages.filter((m) => m.type === 'progress');
    expect(progress.length).toBeGreaterThan(0);
    for (let k = 1; k < progress.length; k++) expect(progress[k].done).toBeGreaterThanOrEqual(progress[k - 1].done);
    const last = messages[messages.length - 1];
    expect(last.type).toBe('result');
    if (last.type !== 'result') return;
    expect(last.id).toBe(7);
    const direct = runJob(landscapeJob(problem, { resolution: 300 }));
    expect((last.result as Landscape).values).toBeCloseToArray(direct.values, 0);
    expect(last.ms).toBeGreaterThanOrEqual(0);
  });

  it('stops a running job on cancel and answers cancelled, with no result', async () => {
    const { host, messages, finished } = harness((m) => m.type === 'cancelled' || m.type === 'result');
    host({ type: 'landscape', id: 1, problem, grid: { resolution: 2000 } });
    // Let it start, then cancel after the first progress report.
    await new Promise<void>((r) => {
      const poll = () => (messages.some((m) => m.type === 'progress') ? r() : setTimeout(poll, 1));
      poll();
    });
    host({ type: 'cancel', id: 1 });
    await finished;
    expect(messages.some((m) => m.type === 'result')).toBe(false);
    expect(messages[messages.length - 1]).toEqual({ type: 'cancelled', id: 1 });
  });

  it('cancels a queued job before it starts and still runs the next one', async () => {
    const { host, messages, finished } = harness((m) => m.type === 'result' && m.id === 3);
    host({ type: 'landscape', id: 2, problem, grid: { resolution: 20 } });
    host({ type: 'landscape', id: 3, problem, grid: { resolution: 20 } });
    host({ type: 'cancel', id: 2 });
    await finished;
    expect(messages.filter((m) => m.type === 'cancelled').map((m) => m.id)).toEqual([2]);
    expect(messages.some((m) => m.type === 'result' && m.id === 2)).toBe(false);
  });

  it('answers a bad request with an error naming the problem, and keeps serving', async () => {
    const { host, messages, finished } = harness((m) => m.type === 'result');
    host({ type: 'landscape', id: 4, problem, grid: { dofs: [0, 9] } });
    host({ type: 'landscape', id: 5, problem, grid: { resolution: 5 } });
    await finished;
    expect(messages.find((m) => m.type === 'error')).toEqual({
      type: 'error',
      id: 4,
      message: expect.stringMatching(/no DOF with index 9/),
    });
  });
});

describe('transferables', () => {
  it('moves every buffer of a landscape drawn in the worker (values, iso-line segments, colours), each once', async () => {
    const { transferables } = await import('../../src/analysis/worker-protocol');
    const land = runJob(landscapeJob(problem, { resolution: 20, isoLevels: 3, colourTable: new Uint8Array(768) }));
    const buffers = transferables(land);
    expect(buffers).toContain(land.values.buffer);
    expect(buffers).toContain(land.rgba!.buffer);
    for (const line of land.iso) expect(buffers).toContain(line.segments.buffer);
    expect(buffers).toHaveLength(2 + land.iso.length);
    expect(new Set(buffers).size).toBe(buffers.length);
  });
});
