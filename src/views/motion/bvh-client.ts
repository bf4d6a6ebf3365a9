/**
 * The page's way to open a BVH file or URL. Small files (under `workerThreshold`,
 * 2 MB by default) are parsed right away on the main thread, which takes a few
 * milliseconds; bigger ones go to the BVH worker, which reports progress while it
 * reads and parses, so the page stays responsive. Either way the result is a Motion
 * or a LoadFailure with the file name, line and column.
 */
import { failureOf, motionFromPayload, parseBvhPayload, type LoadFailure } from '../../motion/bvh-load';
import type { Motion } from '../../motion/motion';
import type { BvhWorkerRequest, BvhWorkerResponse, LoadPhase } from '../../motion/bvh-protocol';
import { clipSpecs, type BvhClip } from '../../bvh/clip';
import { writeBvh } from '../../bvh/write';
import { t } from '../../i18n';
import { fetchBvh } from './bvh-url';

export type LoadResult =
  { readonly ok: true; readonly motion: Motion } | { readonly ok: false; readonly failure: LoadFailure };

export interface LoadOptions {
  /** Called with the phase and bytes (reading) or characters (parsing) done so far. */
  onProgress?(phase: LoadPhase, loaded: number, total: number): void;
}

export interface BvhClient {
  openFile(file: File, options?: LoadOptions): Promise<LoadResult>;
  openUrl(url: string, options?: LoadOptions): Promise<LoadResult>;
  /**
   * The clip as a BVH file: written on the main thread when small, in the worker when
   * its text would pass the same threshold (about 10 bytes a value), so a 100 MB
   * export does not freeze the page. Rejects with the writer's message. Takes
   * ownership of `clip.motion`: the worker path transfers its buffer (it is left
   * detached, length 0), so pass a clip made for the export (clipFromMotion's is).
   */
  writeFile(clip: BvhClip): Promise<Blob>;
  dispose(): void;
}

/** The last path segment of a URL, for messages ("walk.bvh"). */
export function nameOfUrl(url: string): string {
  try {
    const u = new URL(url, location.href);
    return decodeURIComponent(u.pathname.split('/').filter(Boolean).pop() ?? u.host) || url;
  } catch {
    return url;
  }
}

export function createBvhClient(workerThreshold = 2 << 20): BvhClient {
  let worker: Worker | null = null;
  let nextId = 1;
  const pending = new Map<number, { resolve(r: LoadResult): void; options?: LoadOptions }>();
  const writes = new Map<number, { resolve(b: Blob): void; reject(e: Error): void }>();

  function ensureWorker(): Worker {
    if (worker) return worker;
    worker = new Worker(new URL('../../workers/bvh.worker.ts', import.meta.url), {
      type: 'module',
      name: 'kinelab-bvh',
    });
    worker.addEventListener('message', (e: MessageEvent<BvhWorkerResponse>) => {
      const m = e.data;
      if (m.type === 'written' || m.type === 'write-error') {
        const w = writes.get(m.id);
        writes.delete(m.id);
        if (m.type === 'written') w?.resolve(m.blob);
        else w?.reject(new Error(m.message));
        return;
      }
      const job = pending.get(m.id);
      if (!job) return;
      if (m.type === 'progress') {
        job.options?.onProgress?.(m.phase, m.loaded, m.total);
        return;
      }
      pending.delete(m.id);
      if (m.type === 'done') {
        try {
          const t0 = performance.now();
          const motion = motionFromPayload(m.payload);
          performance.measure('kinelab:motion-payload', { start: t0, end: performance.now() });
          job.resolve({ ok: true, motion });
        } catch (err) {
          job.resolve({ ok: false, failure: failureOf(m.payload.name, err) });
        }
      } else job.resolve({ ok: false, failure: m.failure });
    });
    worker.addEventListener('error', (e) => {
      const words = t().motion.url;
      for (const [id, job] of pending) {
        pending.delete(id);
        job.resolve({ ok: false, failure: { name: words.worker, message: e.message || words.workerFailed } });
      }
      for (const [id, w] of writes) {
        writes.delete(id);
        w.reject(new Error(words.workerWriteFailed(e.message || words.noMessage)));
      }
    });
    return worker;
  }

  function viaWorker(
    req: Omit<Extract<BvhWorkerRequest, { type: 'parse' }>, 'id'>,
    options?: LoadOptions,
    transfer: Transferable[] = [],
  ): Promise<LoadResult> {
    const id = nextId++;
    return new Promise((resolve) => {
      pending.set(id, { resolve, options });
      ensureWorker().postMessage({ ...req, id }, transfer);
    });
  }

  function parseHere(text: string, name: string): LoadResult {
    try {
      return { ok: true, motion: motionFromPayload(parseBvhPayload(text, name)) };
    } catch (err) {
      return { ok: false, failure: failureOf(name, err) };
    }
  }

  return {
    writeFile(clip) {
      // About 10 characters per value ("-123.4567 "): the worker takes what would be a big file.
      if (clip.motion.length * 10 <= workerThreshold || typeof Worker === 'undefined') {
        try {
          return Promise.resolve(new Blob([writeBvh(clip)], { type: 'text/plain' }));
        } catch (err) {
          return Promise.reject(err as Error);
        }
      }
      const id = nextId++;
      // writeFile owns clip.motion (see BvhClient): its buffer goes to the worker as it is,
      // without a copy of what may be 10⁷ values; the caller's clip is not read again.
      const { motion } = clip;
      return new Promise<Blob>((resolve, reject) => {
        writes.set(id, { resolve, reject });
        const req: BvhWorkerRequest = {
          type: 'write',
          id,
          specs: clipSpecs(clip),
          motion,
          frameCount: clip.frameCount,
          frameTime: clip.frameTime,
        };
        ensureWorker().postMessage(req, [motion.buffer]);
      });
    },
    async openFile(file, options) {
      if (file.size > workerThreshold && typeof Worker !== 'undefined')
        return viaWorker({ type: 'parse', name: file.name, file }, options);
      try {
        return parseHere(await file.text(), file.name);
      } catch (err) {
        return { ok: false, failure: failureOf(file.name, err) };
      }
    },
    async openUrl(url, options) {
      const name = nameOfUrl(url);
      const fetched = await fetchBvh(url, location.href);
      if (!fetched.ok) return { ok: false, failure: { name, message: fetched.message } };
      const res = fetched.response;
      // Read the body here in chunks (the download does not block the page), then parse
      // a small file right away or hand the chunks to the worker without copying them.
      const total = Number(res.headers.get('content-length')) || 0;
      const chunks: ArrayBuffer[] = [];
      let loaded = 0;
      try {
        if (!res.body) chunks.push(await res.arrayBuffer());
        else {
          const reader = res.body.getReader();
          for (;;) {
            const { done, value } = await reader.read();
            if (done) break;
            loaded += value.byteLength;
            chunks.push(
              value.buffer.byteLength === value.byteLength ? (value.buffer as ArrayBuffer) : value.slice().buffer,
            );
            options?.onProgress?.('reading', loaded, Math.max(total, loaded));
          }
        }
      } catch (err) {
        return {
          ok: false,
          failure: {
            name,
            message: t().motion.url.downloadStopped(err instanceof Error ? err.message : String(err)),
          },
        };
      }
      const bytes = chunks.reduce((a, c) => a + c.byteLength, 0);
      if (bytes > workerThreshold && typeof Worker !== 'undefined')
        return viaWorker({ type: 'parse', name, chunks }, options, chunks);
      const decoder = new TextDecoder('utf-8');
      const text = chunks.map((c, i) => decoder.decode(c, { stream: i < chunks.length - 1 })).join('');
      return parseHere(text, name);
    },
    dispose() {
      worker?.terminate();
      worker = null;
      for (const [id, job] of pending) {
        pending.delete(id);
        job.resolve({ ok: false, failure: { name: t().motion.url.worker, message: t().motion.url.cancelled } });
      }
    },
  };
}
