#!/usr/bin/env node
// Entry point of `kinelab`. Runs the bundled CLI; in a checkout it first rebuilds the
// bundle if any of the source files it was built from is newer (build/cli/inputs.json
// lists them; a stat of each costs well under a millisecond in all).
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const bundle = join(root, 'build/cli/kinelab.mjs');
const inputsFile = join(root, 'build/cli/inputs.json');

function isStale() {
  if (!existsSync(bundle) || !existsSync(inputsFile)) return true;
  const built = statSync(bundle).mtimeMs;
  for (const file of JSON.parse(readFileSync(inputsFile, 'utf8'))) {
    try {
      if (statSync(join(root, file)).mtimeMs > built) return true;
    } catch {
      return true; // a source file was removed or renamed
    }
  }
  // A new command module is picked up through main.ts/commands.ts, which are inputs too.
  return false;
}

if (existsSync(join(root, 'src')) && isStale()) {
  const { buildCli } = await import(pathToFileURL(join(root, 'scripts/build-cli.mjs')).href);
  await buildCli({ quiet: true });
}
const { main } = await import(pathToFileURL(bundle).href);
process.exitCode = await main(process.argv.slice(2));
