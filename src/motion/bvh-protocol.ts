/** Messages between the page and src/workers/bvh.worker.ts. */
import type { LoadFailure, MotionPayload } from './bvh-load';
import type { BvhJointSpec } from '../bvh/clip';

export type BvhWorkerRequest =
  | {
      readonly type: 'parse';
      readonly id: number;
      readonly name: string;
      readonly file?: File;
      readonly chunks?: ArrayBuffer[];
      readonly text?: string;
    }
  /** Write a clip as BVH text (an export): the channel values per frame, transferred. */
  | {
      readonly type: 'write';
      readonly id: number;
      readonly specs: BvhJointSpec[];
      readonly motion: Float64Array;
      readonly frameCount: number;
      readonly frameTime: number;
    };

export type LoadPhase = 'reading' | 'parsing';

export type BvhWorkerResponse =
  | {
      readonly type: 'progress';
      readonly id: number;
      readonly phase: LoadPhase;
      readonly loaded: number;
      readonly total: number;
    }
  | { readonly type: 'done'; readonly id: number; readonly payload: MotionPayload }
  | { readonly type: 'error'; readonly id: number; readonly failure: LoadFailure }
  /** The written file, as a Blob (posting it hands over a reference, not 100 MB of text). */
  | { readonly type: 'written'; readonly id: number; readonly blob: Blob }
  | { readonly type: 'write-error'; readonly id: number; readonly message: string };
