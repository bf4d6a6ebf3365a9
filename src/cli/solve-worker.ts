/**
 * A solver thread of `kinelab solve --targets --threads N` (started by
 * commands/solve-threads.ts, bundled as build/cli/solve-worker.mjs). Its first message
 * is the job: it sets up the same problem as the main thread from the start frame
 * alone. Then it answers each chunk of targets with their JSON lines, solved by the
 * same TargetRunner loop (one state, reset to θ₀ per target). The lines' buffers are
 * transferred back, not copied.
 */
import { parentPort } from 'node:worker_threads';
import { makeClip } from '../bvh';
import { JsonLines } from './commands/solve-output';
import { setUpSolve } from './commands/solve-setup';
import { TargetRunner } from './commands/solve-targets';
import type { ChunkReply, WorkerJob, WorkerMessage, WorkerReply } from './commands/solve-threads';

const port = parentPort;
if (!port) throw new Error('solve-worker.ts runs as a worker thread of kinelab solve --targets');

/** Set up by the first message, the job. */
let job: WorkerJob | undefined;
let runner: TargetRunner | undefined;
let parts: Uint8Array[] = [];
// Chunks of 2 MB: most replies are one buffer. Text is never made here (bytes only).
const out = new JsonLines(() => { throw new Error('solve-worker writes bytes only'); }, 2 << 20, (bytes) => parts.push(bytes));

port.on('message', (message: WorkerMessage) => {
  if ('job' in message) {
    job = message.job;
    const clip = makeClip(job.specs, job.motion, 1, job.frameTime);
    // The targets come in chunks; any finite stand-in does for the setup (each solve sets its own).
    runner = new TargetRunner(setUpSolve(clip, 0, job.spec, job.spec.effectors.map(() => [0, 0, 0] as const)));
    const ready: WorkerReply = { ready: true };
    port.postMessage(ready);
    return;
  }
  if (!job || !runner) throw new Error('a chunk of targets came before the job');
  if (job.test === 'fail') throw new Error(`injected fault (KINELAB_TEST_THREADS=fail) at chunk ${message.id}`);
  runner.run(message.xyz, 0, message.xyz.length / 3, out);
  out.flush();
  const reply: ChunkReply = { id: message.id, parts };
  port.postMessage(reply, parts.map((b) => b.buffer as ArrayBuffer));
  parts = [];
});
