/**
 * Units that are easy to confuse. BVH files and sliders speak degrees; the kinematics
 * core, the solvers and three.js speak radians. The brands make a mix-up a type error
 * at the edges where the conversion happens.
 */
export type Radians = number & { readonly __unit?: 'rad' };
export type Degrees = number & { readonly __unit?: 'deg' };

const DEG_PER_RAD = 180 / Math.PI;

/** Degrees to radians: θ_rad = θ_deg · π / 180. */
export function toRadians(deg: Degrees): Radians {
  return (deg / DEG_PER_RAD) as Radians;
}

/** Radians to degrees: θ_deg = θ_rad · 180 / π. */
export function toDegrees(rad: Radians): Degrees {
  return (rad * DEG_PER_RAD) as Degrees;
}
