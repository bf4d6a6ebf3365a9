/**
 * A solver thread of `kinelab solve --targets --threads N` (started by
 * commands/solve-threads.ts, bundled as build/cli/solve-worker.mjs). Its first message
 * is the job: it sets up the same problem as the main thread from the start frame
 * alone. Then it answers each chunk of targets with their JSON lines, solved by the
 * same TargetRunner.solveChunk as the main thread's chunks (one state, reset to θ₀ per
 * target). The lines' buffers are transferred back, not copied.
 */
import { parentPort } from 'node:worker_threads';
import { makeClip } from '../bvh';
import { setUpTargets } from './commands/solve-setup';
import { TargetRunner } from './commands/solve-targets';
import type { ChunkReply, WorkerJob, WorkerMessage, WorkerReply } from './commands/solve-threads';

const port = parentPort;
if (!port) throw new Error('solve-worker.ts runs as a worker thread of kinelab solve --targets');

/** Set up by the first message, the job. */
let job: WorkerJob | undefined;
let runner: TargetRunner | undefined;

port.on('message', (message: WorkerMessage) => {
  if ('job' in message) {
    job = message.job;
    const clip = makeClip(job.specs, job.motion, 1, job.frameTime);
    runner = new TargetRunner(setUpTargets(clip, 0, job.spec));
    const ready: WorkerReply = { ready: true };
    port.postMessage(ready);
    return;
  }
  if (!job || !runner) throw new Error('a chunk of targets came before the job');
  if (job.test === 'fail') throw new Error(`injected fault (KINELAB_TEST_THREADS=fail) at chunk ${message.id}`);
  const parts = runner.solveChunk(message.xyz, 0, message.xyz.length / 3);
  const reply: ChunkReply = { id: message.id, parts };
  port.postMessage(
    reply,
    parts.map((b) => b.buffer as ArrayBuffer),
  );
});
