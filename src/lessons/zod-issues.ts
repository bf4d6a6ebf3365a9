/**
 * zod's issues rewritten as lesson faults: the field's path, the line it is on, and
 * a message that says what was found and what is allowed.
 */
import * as z from 'zod';
import { describeInput } from './schema';
import { listNames, type LessonIssue, type Path } from './issues';
import type { YamlBlock } from './yaml-block';

type Issue = z.core.$ZodIssue & { input?: unknown };

/** Validates `value` against `schema`; faults go to `issues` with their lines. Returns the parsed data or undefined. */
export function validate<T extends z.ZodType>(
  schema: T,
  value: unknown,
  block: YamlBlock,
  file: string,
  issues: LessonIssue[],
  pathPrefix: Path = [],
): z.output<T> | undefined {
  const r = schema.safeParse(value, { reportInput: true });
  if (r.success) return r.data;
  for (const iss of r.error.issues as Issue[]) {
    for (const [path, message] of describeIssue(schema, iss)) {
      issues.push({ file, line: block.lineOf(path), path: [...pathPrefix, ...path], message });
    }
  }
  return undefined;
}

function describeIssue(schema: z.ZodType, iss: Issue): [Path, string][] {
  const path = iss.path as (string | number)[];
  const own = iss.message && /^[a-z]/.test(iss.message);
  switch (iss.code) {
    case 'unrecognized_keys': {
      const known = keysAt(schema, path);
      return iss.keys.map((k) => [
        [...path, k],
        `unknown field "${k}"${known ? ` (expected one of ${listNames(known, 20)})` : ''}`,
      ]);
    }
    case 'invalid_type':
      if (own) return [[path, iss.message]];
      if (iss.input === undefined) return [[path, 'missing: this field is required']];
      return [[path, `expected ${article(iss.expected)}, got ${describeInput(iss.input)}`]];
    case 'invalid_value':
      if (own) return [[path, iss.message]];
      return [
        [path, `expected ${iss.values.map((v) => JSON.stringify(v)).join(' or ')}, got ${describeInput(iss.input)}`],
      ];
    case 'too_small':
    case 'too_big': {
      if (own) return [[path, iss.message]];
      const small = iss.code === 'too_small';
      const bound = small
        ? (iss as { minimum: number | bigint }).minimum
        : (iss as { maximum: number | bigint }).maximum;
      const incl = iss.inclusive !== false;
      if (iss.origin === 'array')
        return [[path, `needs ${small ? 'at least' : 'at most'} ${bound} item${Number(bound) === 1 ? '' : 's'}`]];
      if (iss.origin === 'string')
        return [
          [
            path,
            Number(bound) === 1 && small
              ? 'cannot be empty'
              : `needs ${small ? 'at least' : 'at most'} ${bound} characters`,
          ],
        ];
      return [
        [path, `must be ${small ? (incl ? '≥' : '>') : incl ? '≤' : '<'} ${bound}, got ${describeInput(iss.input)}`],
      ];
    }
    case 'invalid_union':
      if (own) return [[path, iss.message]];
      return [[path, `does not match any accepted form, got ${describeInput(iss.input)}`]];
    default:
      return [[path, own ? iss.message : iss.message.charAt(0).toLowerCase() + iss.message.slice(1)]];
  }
}

function article(type: string): string {
  const names: Record<string, string> = {
    object: 'a mapping',
    array: 'a list',
    string: 'text',
    number: 'a number',
    boolean: 'true or false',
  };
  return names[type] ?? type;
}

/** The field names of the object schema at `path`, for "expected one of …". */
function keysAt(schema: z.ZodType, path: Path): string[] | undefined {
  let s: z.ZodType | undefined = schema;
  for (const seg of path) {
    s = s && childOf(s, seg);
    if (!s) return undefined;
  }
  s = s && objectOf(s);
  return s instanceof z.ZodObject ? Object.keys(s.shape) : undefined;
}

function objectOf(s: z.ZodType): z.ZodType | undefined {
  let x: z.ZodType = s;
  for (;;) {
    if (x instanceof z.ZodOptional || x instanceof z.ZodNullable) x = x.unwrap() as z.ZodType;
    else if (x instanceof z.ZodDefault) x = x.removeDefault() as z.ZodType;
    else if (x instanceof z.ZodUnion) {
      const obj = (x.options as z.ZodType[]).map(objectOf).find((o) => o instanceof z.ZodObject);
      return obj;
    } else return x;
  }
}

function childOf(s: z.ZodType, seg: string | number): z.ZodType | undefined {
  const x = objectOf(s);
  if (x instanceof z.ZodObject) return (x.shape as Record<string, z.ZodType>)[seg as string];
  if (x instanceof z.ZodArray) return x.element as z.ZodType;
  if (x instanceof z.ZodRecord) return x._zod.def.valueType as z.ZodType;
  if (x instanceof z.ZodTuple) return (x._zod.def.items as z.ZodType[])[seg as number];
  return undefined;
}
