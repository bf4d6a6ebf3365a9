// Writes lessons/schema.json, the JSON Schema of a lesson's YAML (front matter and
// steps), from the zod schema in src/lessons/schema.ts. Run it after changing the
// schema: `node scripts/lesson-schema.mjs` (tests/lessons/schema.test.ts fails
// while the file is out of date). `--check` only compares and exits 1 if stale.
import { build } from 'esbuild';
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const out = join(root, 'lessons/schema.json');

const result = await build({
  entryPoints: [join(root, 'src/lessons/json-schema.ts')],
  bundle: true,
  platform: 'node',
  format: 'esm',
  write: false,
  logLevel: 'error',
});
const code = result.outputFiles[0].text;
const { lessonJsonSchemaText } = await import(`data:text/javascript;base64,${Buffer.from(code).toString('base64')}`);
const text = lessonJsonSchemaText();

if (process.argv.includes('--check')) {
  let current = '';
  try {
    current = readFileSync(out, 'utf8');
  } catch {
    /* missing counts as stale */
  }
  if (current !== text) {
    process.stderr.write('lessons/schema.json is out of date: run node scripts/lesson-schema.mjs\n');
    process.exit(1);
  }
} else {
  writeFileSync(out, text);
  process.stdout.write(`wrote ${out}\n`);
}
