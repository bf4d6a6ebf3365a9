/** Solve statuses as small integer codes, for the typed arrays of the basin map and the batch. */
import type { SolveStatus } from '../trace/trace';

export const STATUS_CODES: readonly SolveStatus[] = [
  'converged',
  'stalled',
  'diverged',
  'max-iterations',
  'unreachable',
  'running',
];

export function statusCode(status: SolveStatus): number {
  const k = STATUS_CODES.indexOf(status);
  return k < 0 ? STATUS_CODES.length - 1 : k;
}

export type StatusCounts = Record<SolveStatus, number>;

export function emptyStatusCounts(): StatusCounts {
  return { converged: 0, stalled: 0, diverged: 0, 'max-iterations': 0, unreachable: 0, running: 0 };
}
