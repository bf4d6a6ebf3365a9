/**
 * The most work one solve may do. Every iterative solver refuses a larger
 * maxIterations, so that no option, flag or URL parameter can ask for a solve
 * that does not end; the CLI's --max-iter and the page's workers share it.
 * At about a microsecond per iteration on a short chain it bounds one solve
 * to seconds, and it is above the 2,000,000 iterations a traced solve is
 * expected to survive.
 */
export const MAX_ITERATIONS_CEILING = 10_000_000;

/**
 * The most objective evaluations one GD iteration's line search may try (maxEvaluations).
 * The default is 40 and the page offers up to 100; at the default backtrack β = 0.5,
 * 1,100 halvings take α from 1 below the smallest double, so a larger count only repeats
 * the same point. 10,000 evaluations (one FK each) keep an iteration to tens of
 * milliseconds and its recorded events (one per evaluation, about 1 KB each) to about 10 MB.
 * With β close to 1 the halvings needed to make α negligible, log(α₀‖g‖/ε)/log(1/β), can be
 * far more; maxEvaluations caps them, so β needs no bound of its own beyond (0, 1).
 */
export const MAX_EVALUATIONS_CEILING = 10_000;

/**
 * The most trials one LM iteration may make (maxTrials). The default is 40 and the page
 * offers up to 200; Nielsen's update doubles ν with each rejection, so λ overflows its
 * runaway test long before 1,000 trials. Each trial records one event.
 */
export const MAX_TRIALS_CEILING = 1_000;

/**
 * The most secular (Newton) iterations one trust-region trial may make to find λ with
 * ‖DΔθ(λ)‖ ≈ μ (maxSecularIterations). The default is 10 and the page offers up to 100;
 * Moré's iteration converges in two or three. With MAX_TRIALS_CEILING it bounds one
 * iteration to 1,000 × (1,000 + 2) linear solves of the n × n (or 3 × 3) normal equations.
 */
export const MAX_SECULAR_ITERATIONS_CEILING = 1_000;

/**
 * The most events record() keeps in memory for one trace. A lesson's longest solve
 * (2,000 GD iterations with a line search of up to 40 evaluations) records about 80,000;
 * at a few hundred bytes to a kilobyte each, 1,000,000 events are under a gigabyte.
 * Longer traces go to a sink that writes them out (runRecorded, the CLI's --trace).
 */
export const MAX_RECORDED_EVENTS = 1_000_000;

/** Refuses a maxIterations above MAX_ITERATIONS_CEILING, naming the ceiling. */
export function checkMaxIterations(maxIterations: number, solver: string): void {
  checkCount(maxIterations, 'maxIterations', 'MAX_ITERATIONS_CEILING', MAX_ITERATIONS_CEILING, solver);
}

/**
 * Refuses an option that counts the work of one iteration (or one solve) above its
 * ceiling, naming the ceiling: `${solver}: option ${name} must be at most ${ceilingName} = ${ceiling}`.
 */
export function checkCount(value: number, name: string, ceilingName: string, ceiling: number, solver: string): void {
  if (value > ceiling) {
    throw new RangeError(`${solver}: option ${name} must be at most ${ceilingName} = ${ceiling}, got ${value}`);
  }
}
