/**
 * The building blocks of the lesson schema (schema.ts): choices whose errors list what is
 * allowed, finite numbers, coordinates within ±MAX_COORDINATE, [x, y, z] and [min, max].
 *
 * Units at this edge: angles in degrees, lengths in metres.
 */
import * as z from 'zod';
import { MAX_COORDINATE } from '../kinematics/magnitudes';

// No code generated with new Function: the page's Content-Security-Policy forbids eval, and zod's
// test for it would itself be reported as a violation. Checking a lesson takes microseconds either way.
z.config({ jitless: true });

/** A list of choices whose error names what was given and what is allowed. */
export function oneOf<const T extends readonly [string, ...string[]]>(values: T, noun: string) {
  return z.enum(values, {
    error: (iss) => `unknown ${noun} ${JSON.stringify(iss.input)} (expected one of ${values.join(', ')})`,
  });
}

export const finite = z
  .number({ error: (iss) => `expected a number, got ${describeInput(iss.input)}` })
  .refine(Number.isFinite, { message: 'expected a finite number' });

/**
 * A length, offset, target, position or DOF value: finite and within ±MAX_COORDINATE, so that
 * every sum and square of the kinematics stays finite (src/kinematics/magnitudes.ts).
 */
export const coordinate = finite.refine((v) => Math.abs(v) <= MAX_COORDINATE, {
  message: `beyond ±${MAX_COORDINATE} (MAX_COORDINATE), the largest coordinate kinelab accepts`,
});

/** How an unexpected input reads in an error message. */
export function describeInput(input: unknown): string {
  if (input === undefined) return 'nothing';
  if (input === null) return 'null';
  if (Array.isArray(input)) return `a list of ${input.length}`;
  if (typeof input === 'object') return 'a mapping';
  if (typeof input === 'string') return JSON.stringify(input);
  return String(input);
}

export const Vec3Schema = z
  .tuple([coordinate, coordinate, coordinate], {
    error: (iss) => `expected [x, y, z], got ${describeInput(iss.input)}`,
  })
  .describe('A point or vector [x, y, z] in metres.');

/** A [min, max] pair; degrees for rotations, metres for translations. */
export const RangeSchema = z.tuple([coordinate, coordinate], {
  error: (iss) => `expected [min, max], got ${describeInput(iss.input)}`,
});
