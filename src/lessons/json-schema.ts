/**
 * lessons/schema.json, generated from the zod schema (z.toJSONSchema) for editor
 * completion: `frontMatter` describes the YAML between the first two `---` lines,
 * `step` a step's ```yaml block. scripts/lesson-schema.mjs writes it; a test checks
 * that the file is up to date.
 */
import * as z from 'zod';
import { LessonMetaSchema } from './schema';
import { StepSchema } from './partial';

function definition(schema: z.ZodType): Record<string, unknown> {
  const { $schema: _drop, ...rest } = z.toJSONSchema(schema, { io: 'input', unrepresentable: 'any' }) as Record<
    string,
    unknown
  >;
  return rest;
}

export function lessonJsonSchema(): Record<string, unknown> {
  return {
    $schema: 'https://json-schema.org/draft/2020-12/schema',
    title: 'Kinelab lesson',
    description:
      "The YAML of a Kinelab lesson file (lessons/README.md): the front matter, and each step's state. " +
      'Generated from src/lessons/schema.ts by scripts/lesson-schema.mjs; do not edit by hand.',
    $defs: { frontMatter: definition(LessonMetaSchema), step: definition(StepSchema) },
    anyOf: [{ $ref: '#/$defs/frontMatter' }, { $ref: '#/$defs/step' }],
  };
}

/** The file's text: two-space JSON and a final newline. */
export function lessonJsonSchemaText(): string {
  return `${JSON.stringify(lessonJsonSchema(), null, 2)}\n`;
}
