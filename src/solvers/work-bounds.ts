/**
 * The most work one solve may do. Every iterative solver refuses a larger
 * maxIterations, so that no option, flag or URL parameter can ask for a solve
 * that does not end; the CLI's --max-iter and the page's workers share it.
 * At about a microsecond per iteration on a short chain it bounds one solve
 * to seconds, and it is above the 2,000,000 iterations a traced solve is
 * expected to survive.
 */
export const MAX_ITERATIONS_CEILING = 10_000_000;

/** Refuses a maxIterations above MAX_ITERATIONS_CEILING, naming the ceiling. */
export function checkMaxIterations(maxIterations: number, solver: string): void {
  if (maxIterations > MAX_ITERATIONS_CEILING) {
    throw new RangeError(`${solver}: option maxIterations must be at most MAX_ITERATIONS_CEILING = ${MAX_ITERATIONS_CEILING}, got ${maxIterations}`);
  }
}
