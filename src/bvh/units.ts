/**
 * From θ back to the number a BVH file stores. The reader makes θ = value · scale
 * (scale = π/180 for a rotation channel, 1 for a position); the plain inverse θ / scale
 * is often a hair off the file's own number (7.606260000000001 for 7.60626), because
 * both operations round. fileValue gives the shortest decimal d with d · scale = θ
 * exactly: the file's own number for a value that came from a file, and for any other θ
 * a number that the reader turns into that same θ.
 */

/** The shortest decimal d with d · scale === θ, or θ / scale when no double gives θ back. */
export function fileValue(theta: number, scale: number): number {
  if (scale === 1) return theta;
  const v = theta / scale;
  // Motion capture files mostly print 6 decimals: try that first, without making a string.
  // Below 1e9 two such decimals are further apart than the doubles that give one θ.
  if (Math.abs(v) < 1e9) {
    const d6 = Math.round(v * 1e6) / 1e6;
    if (d6 * scale === theta) return d6;
  }
  for (let p = 1; p <= 17; p++) {
    const d = Number(v.toPrecision(p));
    if (d * scale === theta) return d;
  }
  // Only a neighbour of v may give θ back (θ / scale rounded the other way).
  for (const d of [nextDouble(v, 1), nextDouble(v, -1)]) if (d * scale === theta) return d;
  return v;
}

const F = new Float64Array(1);
const I = new BigInt64Array(F.buffer);

/** The double next to a finite v ≠ 0 towards +∞ (dir 1) or −∞ (dir −1). */
function nextDouble(v: number, dir: 1 | -1): number {
  if (v === 0 || !Number.isFinite(v)) return v;
  F[0] = v;
  // The bits of a double of one sign are ordered like its magnitude.
  I[0] += v > 0 === dir > 0 ? 1n : -1n;
  return F[0];
}
