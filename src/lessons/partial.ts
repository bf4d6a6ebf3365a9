/**
 * The authoring schema of one step, derived from the state schema: a step writes
 * only what changes, so every field of every nested object becomes optional, null
 * is allowed (it removes an inherited value), and defaults are dropped (a default
 * would otherwise override what the previous step set). Arrays, tuples, unions and
 * records are kept whole, because arrays replace rather than merge.
 */
import * as z from 'zod';
import { StateSchema, StepOwnSchema } from './schema';

type AnySchema = z.ZodType;

/** Strips optional/default wrappers, keeping the description of the outermost one. */
function unwrap(schema: AnySchema): AnySchema {
  let s = schema;
  for (;;) {
    if (s instanceof z.ZodOptional || s instanceof z.ZodNullable) s = s.unwrap() as AnySchema;
    else if (s instanceof z.ZodDefault) s = s.removeDefault() as AnySchema;
    else return s;
  }
}

function describeLike<T extends AnySchema>(target: T, from: AnySchema): T {
  const d = from.description ?? unwrap(from).description;
  return d ? (target.describe(d) as T) : target;
}

/** An object schema whose fields (recursively, through objects only) are optional and nullable. */
export function deepPartialNullable(schema: AnySchema): AnySchema {
  const inner = unwrap(schema);
  if (!(inner instanceof z.ZodObject)) return describeLike(inner, schema);
  const shape: Record<string, AnySchema> = {};
  for (const [key, field] of Object.entries(inner.shape as Record<string, AnySchema>)) {
    shape[key] = describeLike(deepPartialNullable(field).nullable().optional(), field);
  }
  const catchall = inner._zod.def.catchall as AnySchema | undefined;
  let out: z.ZodObject = z.strictObject(shape);
  if (catchall && !(catchall instanceof z.ZodNever)) out = out.catchall(catchall.nullable()) as z.ZodObject;
  return describeLike(out, schema);
}

const inherited: Record<string, AnySchema> = {};
for (const [key, field] of Object.entries(StateSchema.shape as Record<string, AnySchema>)) {
  inherited[key] = describeLike(deepPartialNullable(field).nullable().optional(), field);
}

/** One step's YAML block: the state changes it makes plus its own keys. */
export const StepSchema = z.strictObject({ ...StepOwnSchema.shape, ...inherited });

/** What a step's YAML parses to: inherited keys may be partial objects or null. */
export type StepInput = Record<string, unknown>;
