/**
 * The most work one solve may do. Every iterative solver refuses a larger
 * maxIterations, so that no option, flag or URL parameter can ask for a solve
 * that does not end; the CLI's --max-iter and the page's workers share it.
 * At about a microsecond per iteration on a short chain it bounds one solve
 * to seconds, and it is above the 2,000,000 iterations a traced solve is
 * expected to survive.
 */
export const MAX_ITERATIONS_CEILING = 10_000_000;
