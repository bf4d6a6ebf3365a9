import { describe, expect, it } from 'vitest';
import '../test-utils';
import { planarArm } from '../../src/kinematics';
import { createProblem } from '../../src/solvers/problem';
import { createAnalysisHost } from '../../src/analysis/worker-host';
import type { AnalysisRequest, AnalysisResponse } from '../../src/analysis/worker-protocol';
import { AnalysisCancelled, createAnalysisClient, type WorkerLike } from '../../src/ui/analysis-client';

const problem = createProblem({ skeleton: planarArm([1, 0.7]), effectors: [{ joint: 'end', target: [0.6, 0.9, 0] }] });

/** The worker's host in this process, behind the WorkerLike shape the client expects. */
function inProcessWorker(): WorkerLike & { terminated: boolean } {
  const listeners: ((e: MessageEvent<AnalysisResponse>) => void)[] = [];
  let alive = true;
  const host = createAnalysisHost(
    (m) => {
      if (alive) for (const l of listeners) l({ data: structuredClone(m) } as MessageEvent<AnalysisResponse>);
    },
    () => {
      throw new Error('no solvers here');
    },
  );
  return {
    terminated: false,
    postMessage: (m: AnalysisRequest) => host(structuredClone(m)),
    addEventListener: ((type: string, l: (e: MessageEvent<AnalysisResponse>) => void) => {
      if (type === 'message') listeners.push(l);
    }) as WorkerLike['addEventListener'],
    terminate() {
      alive = false;
      this.terminated = true;
    },
  };
}

describe('createAnalysisClient', () => {
  it('resolves a landscape with progress reports', async () => {
    const client = createAnalysisClient(inProcessWorker);
    const seen: number[] = [];
    const { result, ms } = await client.landscape(problem, { resolution: 200 }, { onProgress: (d) => seen.push(d) });
    expect(result.nx).toBe(200);
    expect(result.values.length).toBe(40_000);
    expect(seen[seen.length - 1]).toBe(200);
    expect(ms).toBeGreaterThanOrEqual(0);
    client.dispose();
  });

  it('rejects with AnalysisCancelled when the signal aborts, and serves the next job', async () => {
    const client = createAnalysisClient(inProcessWorker);
    const ctrl = new AbortController();
    const slow = client.landscape(
      problem,
      { resolution: 2000 },
      { signal: ctrl.signal, onProgress: () => ctrl.abort() },
    );
    await expect(slow).rejects.toBeInstanceOf(AnalysisCancelled);
    const next = await client.landscape(problem, { resolution: 10 });
    expect(next.result.values.length).toBe(100);
    client.dispose();
  });

  it("rejects at once for an already aborted signal, and with the worker's message for bad input", async () => {
    const client = createAnalysisClient(inProcessWorker);
    const ctrl = new AbortController();
    ctrl.abort();
    await expect(client.landscape(problem, {}, { signal: ctrl.signal })).rejects.toBeInstanceOf(AnalysisCancelled);
    await expect(client.landscape(problem, { resolution: 1 })).rejects.toThrow(
      /analysis worker: grid.resolution: nx = 1/,
    );
    client.dispose();
  });

  it('rejects pending jobs on dispose and terminates the worker', async () => {
    let w: ReturnType<typeof inProcessWorker> | null = null;
    const client = createAnalysisClient(() => (w = inProcessWorker()));
    const p = client.landscape(problem, { resolution: 300 });
    client.dispose();
    await expect(p).rejects.toBeInstanceOf(AnalysisCancelled);
    expect(w!.terminated).toBe(true);
  });
});
