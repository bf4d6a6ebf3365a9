/**
 * `kinelab solve --targets` on several threads (node:worker_threads): N − 1 workers
 * and the main thread. Each worker (solve-worker.ts) sets up the same problem from the
 * same frame and solves the chunks of targets it is handed with the same loop as the
 * main thread (TargetRunner), one state reset to θ₀ per target, so a target's line is
 * the same bytes whichever thread solved it. Chunks go out dynamically (two in flight
 * per worker, so none waits for the main thread), come back as JSON bytes in
 * transferred buffers, and are written strictly in input order.
 */
import { existsSync } from 'node:fs';
import { availableParallelism, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import type { BvhJointSpec } from '../../bvh';
import { RunError } from '../errors';
import type { SolveSpec } from './solve-setup';
import type { TargetRunner } from './solve-targets';

/** What each worker needs to set up the problem: plain data (structured clone). */
export interface WorkerJob {
  /** The clip's joints and channels (clipSpecs) … */
  readonly specs: readonly BvhJointSpec[];
  /** … and the start frame's channel values: the worker's clip is that one frame. */
  readonly motion: Float64Array;
  readonly frameTime: number;
  readonly spec: SolveSpec;
  /**
   * Test hooks, from KINELAB_TEST_THREADS (tests/cli/solve-threads.test.ts): "fail" makes
   * each worker throw on its first chunk; "workers-only" leaves every chunk to the
   * workers, so that a test sees their lines and not the main thread's.
   */
  readonly test?: string;
}

/** main → worker: first the job (once), then chunks of targets xyz (x, y, z of each in turn). */
export type WorkerMessage = { readonly job: WorkerJob } | ChunkRequest;
export interface ChunkRequest {
  readonly id: number;
  readonly xyz: Float64Array;
}
/** worker → main: set up and ready for chunks; then each chunk's JSON lines, in order, in buffers handed over with the message. */
export type WorkerReply = { readonly ready: true } | ChunkReply;
export interface ChunkReply {
  readonly id: number;
  readonly parts: Uint8Array[];
}

/** The most threads `auto` uses: past this, writing and memory bandwidth gain little. */
export const MAX_AUTO_THREADS = 8;
/**
 * Below this many targets per thread a worker does not pay for itself: starting one
 * (a new V8 isolate, the bundle's solver chunk, the setup, a cold JIT) costs about
 * 0.1 s of wall clock and 0.2–0.3 s of CPU, what the main thread needs for about 5,000
 * targets of a 10-bone chain (bench/README.md, `--threads`).
 */
export const MIN_TARGETS_PER_THREAD = 5000;

/**
 * The worker script, next to the bundle (build/cli/solve-worker.mjs), or undefined
 * when there is none: running from TypeScript source (Vitest imports src/cli), or a
 * bundle built without it. Then --targets runs on the main thread alone.
 */
export function workerUrl(): URL | undefined {
  const here = import.meta.url;
  if (!here.startsWith('file:') || !here.endsWith('.mjs')) return undefined;
  // This module is bundled either into the entry (build/cli) or a chunk (build/cli/chunks).
  for (const rel of ['./solve-worker.mjs', '../solve-worker.mjs']) {
    const url = new URL(rel, here);
    if (existsSync(fileURLToPath(url))) return url;
  }
  return undefined;
}

/**
 * How many threads solve `count` targets: `requested` (a number ≥ 1) or, for auto,
 * one per core that is free (the cores less the 1-minute load average, rounded down,
 * plus this thread; at most MAX_AUTO_THREADS) while each thread gets at least
 * MIN_TARGETS_PER_THREAD targets. On a machine whose cores are all busy a second
 * thread costs more than it brings: every worker boots its own V8 (about 0.1 s of CPU),
 * warms its own JIT and runs its own GC and compiler work on V8's helper threads. On 2
 * shared cores at load 2–4.5, two threads were at best 1.06–1.09× faster than one at
 * 50,000 targets and slower at 2,000–20,000; at load 8–9 they took 1.5× as long
 * (bench/README.md). Never more threads than chunks; 1 without workers.
 */
export function threadCount(
  requested: number | 'auto',
  count: number,
  haveWorkers: boolean,
  cores = availableParallelism(),
  load = loadavg()[0],
): number {
  if (!haveWorkers) return 1;
  const free = Math.max(0, Math.floor(cores - load));
  const wanted =
    requested === 'auto'
      ? Math.min(cores, MAX_AUTO_THREADS, 1 + free, Math.floor(count / MIN_TARGETS_PER_THREAD))
      : requested;
  return Math.max(1, Math.min(wanted, Math.ceil(count / chunkSize(count, Math.max(1, wanted)))));
}

/**
 * Targets per chunk: about 16 chunks per thread, so that the threads finish close
 * together, within [250, 4000] so that messages stay rare and a chunk's lines (about
 * 1.3 kB a target on a 10-bone chain) stay a few MB.
 */
export function chunkSize(count: number, threads: number): number {
  return Math.min(4000, Math.max(250, Math.ceil(count / (16 * threads))));
}

/** A chunk's status: 0 not yet handed out, SENT in a worker's hands, SOLVED (its lines kept or written). */
const SENT = 1,
  SOLVED = 2;

/** One run() of the pool: the targets, their chunks and what became of each. */
interface Batch {
  readonly xyz: Float64Array;
  readonly count: number;
  readonly size: number;
  readonly chunks: number;
  readonly status: Uint8Array;
  /** Lines of solved chunks not yet written. */
  readonly lines: (Uint8Array[] | undefined)[];
  /** The first chunk not handed out (to a worker or this thread), the first not yet written. */
  next: number;
  written: number;
  readonly write: (bytes: Uint8Array) => void;
  readonly finish: () => void;
}

/**
 * Worker threads started ahead of the work: they boot while the main thread reads the
 * clip and the targets. start() gives them the job; run() hands out the chunks to them
 * (once each has set up, two in flight) and to the main thread, and writes the lines in
 * input order; close() ends every worker. When no chunk is left to hand out, the main
 * thread solves the first chunk still in a worker's hands itself, rather than wait for
 * a worker that is slow (still booting, a cold JIT, a busy core): the lines are the same
 * bytes whoever solves a chunk, and whichever copy comes first is written. A failing
 * worker rejects run() with one RunError.
 */
export class SolvePool {
  private readonly workers: Worker[] = [];
  private readonly ready: boolean[] = [];
  private readonly inFlight: number[] = [];
  private batch: Batch | undefined;
  private job: WorkerJob | undefined;
  private state: 'running' | 'done' | 'failed' = 'running';
  /** The first failure, kept for run() when it came before. */
  private error: Error | undefined;
  private reject: ((err: Error) => void) | undefined;

  /** Starts `workers` worker threads (the main thread is one more solver). */
  constructor(url: URL, workers: number) {
    for (let w = 0; w < workers; w++) {
      const worker = new Worker(url);
      // An exception in a worker (its setup or a chunk) ends it and arrives here.
      worker.on('error', (err) => this.fail(new RunError(`solver thread ${w + 1} failed: ${err.message}`)));
      worker.on('exit', (code) =>
        this.fail(new RunError(`solver thread ${w + 1} stopped (exit code ${code}) before it finished its targets`)),
      );
      worker.on('message', (reply: WorkerReply) => this.received(w, reply));
      this.workers.push(worker);
      this.ready.push(false);
      this.inFlight.push(0);
    }
  }

  /** Sends every worker the problem to set up. */
  start(job: WorkerJob): void {
    this.job = job;
    const message: WorkerMessage = { job };
    for (const worker of this.workers) worker.postMessage(message);
  }

  /**
   * Solves targets xyz, chunk by chunk, on the workers and with `local` on this
   * thread, and passes each chunk's lines to `write` in input order.
   */
  async run(xyz: Float64Array, local: TargetRunner, write: (bytes: Uint8Array) => void): Promise<void> {
    if (this.error) throw this.error;
    const count = xyz.length / 3;
    const size = chunkSize(count, this.workers.length + 1);
    const chunks = Math.ceil(count / size);
    let finish: () => void = () => {};
    const finished = new Promise<void>((resolve, reject) => {
      finish = resolve;
      this.reject = reject;
    });
    // A failure while this thread is busy with a chunk is awaited below, not unhandled.
    finished.catch(() => {});
    const batch: Batch = {
      xyz,
      count,
      size,
      chunks,
      status: new Uint8Array(chunks),
      lines: new Array(chunks),
      next: 0,
      written: 0,
      write,
      finish,
    };
    this.batch = batch;
    for (let w = 0; w < this.workers.length; w++) this.feed(w);
    if (this.job?.test === 'workers-only') {
      await finished;
      return;
    }
    while (this.state === 'running') {
      let id = batch.next < chunks ? batch.next++ : -1;
      // Nothing left to hand out: take over the first chunk a worker still has.
      if (id < 0)
        for (let k = batch.written; k < chunks; k++)
          if (batch.status[k] === SENT) {
            id = k;
            break;
          }
      if (id < 0) break;
      this.solved(id, local.solveChunk(xyz, id * size, Math.min(count, (id + 1) * size)));
      // Let the workers' replies in (and send them more) before the next chunk here.
      await new Promise<void>((resolve) => setImmediate(resolve));
    }
    await finished;
  }

  /** Ends every worker (after run() settled, or to give up before it). */
  async close(): Promise<void> {
    if (this.state === 'running') this.state = 'done';
    await Promise.all(this.workers.map((w) => w.terminate()));
  }

  private received(w: number, reply: WorkerReply): void {
    if (this.state !== 'running') return;
    if ('ready' in reply) this.ready[w] = true;
    else {
      this.inFlight[w]--;
      this.solved(reply.id, reply.parts);
    }
    this.feed(w);
  }

  /** Keeps two chunks in flight at worker w (once it has set up), so it never waits for this thread. */
  private feed(w: number): void {
    const b = this.batch;
    if (!b || !this.ready[w]) return;
    while (this.inFlight[w] < 2 && b.next < b.chunks) {
      const id = b.next++;
      b.status[id] = SENT;
      // A copy of the chunk's targets, transferred (not copied again) to the worker.
      const part = b.xyz.slice(3 * id * b.size, 3 * Math.min(b.count, (id + 1) * b.size));
      const request: ChunkRequest = { id, xyz: part };
      this.workers[w].postMessage(request, [part.buffer]);
      this.inFlight[w]++;
    }
  }

  /** Chunk id's lines (the first copy of them; a second is dropped), then every chunk now next in input order is written. */
  private solved(id: number, parts: Uint8Array[]): void {
    const b = this.batch;
    if (!b || b.status[id] === SOLVED) return;
    b.status[id] = SOLVED;
    b.lines[id] = parts;
    while (b.written < b.chunks && b.lines[b.written]) {
      const ready = b.lines[b.written]!;
      b.lines[b.written++] = undefined;
      for (const bytes of ready) b.write(bytes);
    }
    if (b.written === b.chunks && this.state === 'running') {
      this.state = 'done';
      b.finish();
    }
  }

  private fail(err: Error): void {
    if (this.state !== 'running') return;
    this.state = 'failed';
    this.error = err;
    this.reject?.(err);
  }
}
