import { afterEach, describe, expect, it, vi } from 'vitest';
import { makeClip, type BvhJointSpec } from '../../src/bvh/clip';
import { createBvhClient } from '../../src/views/motion/bvh-client';
import type { BvhWorkerRequest } from '../../src/motion/bvh-protocol';

/** A Worker stand-in that records what the page posts and answers a write with a blob. */
class PostRecorder {
  static last: PostRecorder | null = null;
  readonly posts: { message: BvhWorkerRequest; transfer: Transferable[] }[] = [];
  private listener: ((e: { data: unknown }) => void) | null = null;
  constructor() {
    PostRecorder.last = this;
  }
  addEventListener(type: string, l: (e: { data: unknown }) => void): void {
    if (type === 'message') this.listener = l;
  }
  postMessage(message: BvhWorkerRequest, transfer: Transferable[]): void {
    this.posts.push({ message, transfer });
    queueMicrotask(() => this.listener?.({ data: { type: 'written', id: message.id, blob: new Blob(['ok']) } }));
  }
  terminate(): void {}
}

const specs: BvhJointSpec[] = [
  {
    name: 'Hips',
    parent: -1,
    offset: [0, 0, 0],
    channels: ['Xposition', 'Yposition', 'Zposition', 'Zrotation', 'Xrotation', 'Yrotation'],
  },
  { parent: 0, offset: [0, 1, 0], endSite: true },
];

describe('createBvhClient', () => {
  afterEach(() => {
    vi.unstubAllGlobals();
  });

  it("does hand a big export's motion to the worker by transferring its own buffer, without a copy", async () => {
    vi.stubGlobal('Worker', PostRecorder);
    const frames = 50;
    const motion = Float64Array.from({ length: 6 * frames }, (_, k) => k * 0.5);
    const clip = makeClip(specs, motion, frames, 1 / 30);
    const buffer = clip.motion.buffer;
    // A threshold below 10 bytes a value × 300 values sends the write to the worker.
    const client = createBvhClient(100);
    const blob = await client.writeFile(clip);
    expect(await blob.text()).toBe('ok');
    const [post] = PostRecorder.last!.posts;
    expect(post.message.type).toBe('write');
    expect(post.transfer).toEqual([buffer]);
    expect(post.transfer[0]).toBe(buffer);
    if (post.message.type !== 'write') throw new Error('not a write');
    expect(post.message.motion).toBe(clip.motion);
    expect(post.message.frameCount).toBe(frames);
    client.dispose();
  });
});
