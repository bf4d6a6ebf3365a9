/**
 * How many function evaluations f(θ) and Jacobian evaluations J(θ) each event of a
 * trace stands for, so methods can be compared by work done rather than iterations
 * (one LM iteration may try several steps; one CCD iteration turns every joint).
 *
 * If an event carries its own cumulative counts as numbers `functionEvaluations` and
 * `jacobianEvaluations`, those are used. Otherwise the counts follow from the event
 * types, by what each method must compute (documented per rule below):
 *
 * | event           | f(θ)                                   | J(θ)                                      |
 * |-----------------|----------------------------------------|-------------------------------------------|
 * | start           | 1 (the error at θ₀)                    | 0                                         |
 * | ccd-joint       | 1 (the effector after the joint turns) | 0 (CCD never forms J)                     |
 * | gd-iteration    | 1, or 0 when its iteration has line-search events (they count the f's) | 1 |
 * | line-search     | 1 (one trial α)                        | 0                                         |
 * | gn-iteration    | 1 (the error at the new θ)             | 1                                         |
 * | lm-trial        | 1 (the error at θ + Δθ)                | 1 on a trial at a new θ (the first, or after an accepted trial); 0 after a rejection, which reuses J |
 * | two-joint-phase | 1                                      | 0                                         |
 * | end, other      | 0                                      | 0                                         |
 */
import type { Trace, TraceEvent } from '../trace/trace';

export interface EvaluationCounts {
  /** After event k: the iteration it belongs to. */
  readonly iteration: Int32Array;
  /** After event k: function evaluations so far (cumulative). */
  readonly functionEvaluations: Int32Array;
  /** After event k: Jacobian evaluations so far (cumulative). */
  readonly jacobianEvaluations: Int32Array;
  /** True when every count came from the events' own fields rather than the table above. */
  readonly fromEvents: boolean;
}

const isCount = (v: unknown): v is number => typeof v === 'number' && Number.isInteger(v) && v >= 0;

export function countEvaluations(trace: Pick<Trace, 'events'>): EvaluationCounts {
  const events = trace.events;
  const n = events.length;
  const iteration = new Int32Array(n);
  const fe = new Int32Array(n);
  const je = new Int32Array(n);
  const fromEvents = n > 0 && events.every((e) => isCount(e.functionEvaluations) && isCount(e.jacobianEvaluations));
  const withLineSearch = new Set<number>();
  for (const e of events) if (e.type === 'line-search') withLineSearch.add(e.iteration);
  let f = 0,
    j = 0;
  let lmNeedsJ = true;
  for (let k = 0; k < n; k++) {
    const e: TraceEvent = events[k];
    iteration[k] = e.iteration;
    if (fromEvents) {
      // Cumulative counts as the solver reported them; kept non-decreasing for the cursor.
      f = Math.max(f, e.functionEvaluations ?? 0);
      j = Math.max(j, e.jacobianEvaluations ?? 0);
    } else {
      switch (e.type) {
        case 'start':
          f += 1;
          break;
        case 'ccd-joint':
          f += 1;
          break;
        case 'gd-iteration':
          j += 1;
          if (!withLineSearch.has(e.iteration)) f += 1;
          break;
        case 'line-search':
          f += 1;
          break;
        case 'gn-iteration':
          j += 1;
          f += 1;
          break;
        case 'lm-trial':
          f += 1;
          if (lmNeedsJ) j += 1;
          // A rejected trial keeps θ, so the next trial reuses this J.
          lmNeedsJ = e.accepted !== false;
          break;
        case 'two-joint-phase':
          f += 1;
          break;
        default:
          break;
      }
    }
    fe[k] = f;
    je[k] = j;
  }
  return { iteration, functionEvaluations: fe, jacobianEvaluations: je, fromEvents };
}
