/**
 * The largest coordinate the project accepts anywhere: a BVH offset or position
 * channel, a bone length, a target component. Far beyond any body or scene
 * (a kilometre is 1e5 cm), it keeps every sum and square of the kinematics
 * finite on chains of a million joints: (1e6 · 1e9)² = 1e30 ≪ 1.8e308. Input
 * beyond it is refused where it is read, with this limit named in the error.
 */
export const MAX_COORDINATE = 1e9;

/** Whether v is a number the kinematics can take: finite and within ±MAX_COORDINATE. */
export function isCoordinate(v: number): boolean {
  return Number.isFinite(v) && Math.abs(v) <= MAX_COORDINATE;
}
