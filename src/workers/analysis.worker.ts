/**
 * The analysis Web Worker: landscapes, basin maps and batch statistics off the main
 * thread. All logic is in src/analysis/worker-host.ts (tested in Vitest); this file
 * only connects it to the worker's global scope and to the solvers by kind.
 */
import { createAnalysisHost } from '../analysis/worker-host';
import type { AnalysisRequest, AnalysisResponse } from '../analysis/worker-protocol';
import { getSolver } from '../solvers/registry';

const scope = self as unknown as {
  postMessage(message: AnalysisResponse, transfer?: Transferable[]): void;
  addEventListener(type: 'message', listener: (e: MessageEvent<AnalysisRequest>) => void): void;
};

const handle = createAnalysisHost((message, transfer) => scope.postMessage(message, transfer ?? []), getSolver);
scope.addEventListener('message', (e) => handle(e.data));
