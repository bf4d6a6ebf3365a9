/**
 * Parses a BVH file off the main thread, so a 100 MB file never freezes the page, and
 * writes one for an export of the same size (the text is built here and handed back
 * as a Blob).
 * Reads a File in chunks (reporting bytes as they arrive) or takes the chunks the page
 * downloaded, parses with the
 * project's reader, converts to θ and posts it back as a transferred buffer.
 * Messages: src/motion/bvh-protocol.ts.
 */
import { failureOf, parseBvhPayload } from '../motion/bvh-load';
import { makeClip } from '../bvh/clip';
import { writeBvh } from '../bvh/write';
import type { BvhWorkerRequest, BvhWorkerResponse } from '../motion/bvh-protocol';

const post = (m: BvhWorkerResponse, transfer: Transferable[] = []) =>
  (self as unknown as Worker).postMessage(m, transfer);

/** Reads a byte stream to text, reporting progress at most every 1 % (or every 4 MB). */
async function readStream(id: number, stream: ReadableStream<Uint8Array>, total: number): Promise<string> {
  const reader = stream.getReader();
  const decoder = new TextDecoder('utf-8');
  const parts: string[] = [];
  let loaded = 0,
    reported = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    loaded += value.byteLength;
    parts.push(decoder.decode(value, { stream: true }));
    if (loaded - reported >= Math.min(4 << 20, Math.max(1 << 16, total / 100))) {
      reported = loaded;
      post({ type: 'progress', id, phase: 'reading', loaded, total });
    }
  }
  parts.push(decoder.decode());
  post({ type: 'progress', id, phase: 'reading', loaded, total: total || loaded });
  return parts.join('');
}

self.addEventListener('message', async (e: MessageEvent<BvhWorkerRequest>) => {
  const req = e.data;
  if (req.type === 'write') {
    try {
      const text = writeBvh(makeClip(req.specs, req.motion, req.frameCount, req.frameTime));
      post({ type: 'written', id: req.id, blob: new Blob([text], { type: 'text/plain' }) });
    } catch (err) {
      post({ type: 'write-error', id: req.id, message: err instanceof Error ? err.message : String(err) });
    }
    return;
  }
  if (req.type !== 'parse') return;
  const { id, name } = req;
  try {
    let text: string;
    if (req.file) text = await readStream(id, req.file.stream(), req.file.size);
    else if (req.chunks) {
      const decoder = new TextDecoder('utf-8');
      text = req.chunks.map((c, i) => decoder.decode(c, { stream: i < req.chunks!.length - 1 })).join('');
    } else text = req.text ?? '';
    post({ type: 'progress', id, phase: 'parsing', loaded: text.length, total: text.length });
    const payload = parseBvhPayload(text, name);
    post({ type: 'done', id, payload }, [payload.theta.buffer]);
  } catch (err) {
    post({ type: 'error', id, failure: failureOf(name, err) });
  }
});
