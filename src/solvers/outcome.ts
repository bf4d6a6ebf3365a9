/**
 * How a solve that has not converged ends, decided in one place for every solver.
 *
 * The stall test. A solve has stalled when, over a window of k = STALL_WINDOW
 * iterations, its best error B (the lowest so far) fell by less than the fraction
 * ε = STALL_RATIO of itself:
 *   B(i − k) − B(i) ≤ ε · B(i − k),   tested at i = k, 2k, 3k, …
 * The best error, not the last, so that a method whose error goes up and down (a fixed
 * step, Gauss–Newton) counts only real progress. It needs no history beyond B at the
 * window's start, so it costs a few comparisons per iteration. It catches what a
 * solver's own tests miss: a gradient that never quite vanishes and steps that never
 * quite shrink, at an error that no longer changes.
 *
 * The reach test. A solve that stops short of its target (stalled, or out of
 * iterations) ends 'unreachable', with the nearest reachable point of each effector,
 * when some effector's target lies outside its path's workspace (reachability.ts's
 * classifyLinks: the sphere shell about the first pivot, or the plane and annulus of
 * parallel hinges);
 * else it keeps the status it stopped with. Every solver asks `shortOutcome`, so the
 * same problem gets the same verdict whichever method solved it.
 */
import type { Problem, Vec3Tuple } from './problem';
import { chainLinks, classifyLinks, type ChainLinks, type Reachability } from './reachability';

/** k: the iterations over which the stall test measures the decrease. */
export const STALL_WINDOW = 50;
/** ε: the smallest relative decrease over STALL_WINDOW iterations that counts as progress. */
export const STALL_RATIO = 1e-9;

/** The stall test's state: the best error so far, and the best when the current run of STALL_WINDOW iterations began. */
export class StallWatch {
  private reference = Infinity;
  private best = Infinity;
  private count = 0;

  /** Starts a window at error E (a new solve). */
  restart(error: number): void {
    this.reference = error;
    this.best = error;
    this.count = 0;
  }

  /** Counts one iteration ending at error E; true when the window just closed without progress. */
  stalled(error: number): boolean {
    if (error < this.best) this.best = error;
    if (++this.count < STALL_WINDOW) return false;
    const reference = this.reference,
      best = this.best;
    this.reference = best;
    this.count = 0;
    // B(i − k) − B(i) ≤ ε · B(i − k)
    return !(reference - best > STALL_RATIO * reference);
  }
}

/** The reason a stalled window gives. */
export const STALL_REASON = `the best error fell by less than ${STALL_RATIO} of itself over ${STALL_WINDOW} iterations`;

export interface ShortOutcome {
  /** Whether some target is out of its path's reach. */
  readonly unreachable: boolean;
  /** Per effector: its target's classification against its path. */
  readonly reach: Reachability[];
  /** Per effector: the reachable point nearest its target (the target itself when reachable). */
  readonly nearest: Vec3Tuple[];
  /** For an unreachable solve: where the first unreachable target lies, in words. */
  readonly where: string;
}

/** The links of every effector's path at θ, for shortOutcome (θ matters only through moving translations). */
export function pathLinks(problem: Problem, theta: ArrayLike<number>): ChainLinks[] {
  return problem.effectors.map((_, e) => chainLinks(problem, theta, e));
}

/**
 * Classifies every effector's target against its path's workspace (links from pathLinks).
 * `tolerance` is the boundary tolerance; the default is relative to each chain's reach.
 */
export function shortOutcome(problem: Problem, links: readonly ChainLinks[], tolerance?: number): ShortOutcome {
  const reach = problem.effectors.map((e, k) => classifyLinks(links[k], e.target, tolerance));
  const first = reach.findIndex((r) => !r.reachable);
  let where = '';
  if (first >= 0) {
    const r = reach[first];
    const who = problem.effectors.length > 1 ? ` of effector "${problem.effectors[first].name}"` : '';
    where = `the target${who} is ${whereText(r, links[first].plane !== null)}`;
  }
  return { unreachable: first >= 0, reach, nearest: reach.map((r) => r.nearest), where };
}

/** Where an unreachable target lies, in words: off the hinges' plane, or outside the (annulus's) radii. */
function whereText(r: Reachability, planar: boolean): string {
  const about = planar ? "from the hinges' axis" : 'from the first pivot';
  if (r.class === 'unreachable-off-plane') {
    return `${Math.abs(r.offPlane).toPrecision(4)} off the plane the parallel hinges keep the effector in`;
  }
  const side =
    r.class === 'unreachable-inside'
      ? `closer than the inner radius ${r.inner.toPrecision(4)}`
      : `beyond the reach ${r.outer.toPrecision(4)}`;
  const h = Math.abs(r.offPlane);
  const off = planar && h > 1e-9 * Math.max(1, r.outer) ? `, ${h.toPrecision(4)} off the hinges' plane` : '';
  return `${side} (distance ${r.distance.toPrecision(4)} ${about}${off})`;
}
