// Bundles the command-line tool (src/cli) into build/cli/ with esbuild, so that
// `npx kinelab` starts fast on Node 20, which cannot run TypeScript itself.
// It runs on `npm install` (the prepare script) and again from bin/kinelab.mjs
// whenever one of the bundle's own source files is newer than the bundle.
//
// Code splitting keeps `kinelab --help` small: a command's heavy dependencies (the
// lesson runner with KaTeX, markdown-it, zod and yaml) sit in chunks that load only
// when that command runs. Source maps are separate files, so Node does not parse them
// at start-up.
import { build } from 'esbuild';
import { existsSync, lstatSync, mkdirSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, join, relative } from 'node:path';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outdir = join(root, 'build/cli');

export async function buildCli({ quiet = false } = {}) {
  const result = await build({
    // The solver thread of `solve --targets --threads N` is an entry of its own: a Worker
    // loads it by file (src/cli/commands/solve-threads.ts finds it beside kinelab.mjs).
    entryPoints: { kinelab: join(root, 'src/cli/main.ts'), 'solve-worker': join(root, 'src/cli/solve-worker.ts') },
    outdir,
    outExtension: { '.js': '.mjs' },
    chunkNames: 'chunks/[name]-[hash]',
    bundle: true,
    splitting: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    sourcemap: 'linked',
    metafile: true,
    logLevel: quiet ? 'error' : 'warning',
    // Bundled CommonJS may call require; ESM output has none of its own.
    banner: {
      js: "import { createRequire as __kinelabCreateRequire } from 'node:module'; const require = __kinelabCreateRequire(import.meta.url);",
    },
  });
  // The project's own files that went into the bundle: bin/kinelab.mjs compares their
  // times with the bundle's, so an edit to the page does not rebuild the CLI.
  const inputs = Object.keys(result.metafile.inputs)
    .map((p) => relative(root, join(process.cwd(), p)))
    .filter((p) => p.startsWith('src/'));
  writeFileSync(join(outdir, 'inputs.json'), JSON.stringify(inputs));
  // Old chunks (other hashes) are removed after the new ones are written, never before,
  // so a kinelab process started meanwhile still finds every file it imports.
  const fresh = new Set(Object.keys(result.metafile.outputs).map((p) => join(process.cwd(), p)));
  const chunks = join(outdir, 'chunks');
  for (const name of existsSync(chunks) ? readdirSync(chunks) : []) {
    if (!fresh.has(join(chunks, name))) rmSync(join(chunks, name), { force: true });
  }
}

// npm links the bins of dependencies into node_modules/.bin but not the project's own;
// linking it there lets `npx kinelab` find it without resolving the whole tree (about
// 0.5 s faster) and lets npm scripts call `kinelab` by name.
function linkOwnBin() {
  const dir = join(root, 'node_modules/.bin');
  const link = join(dir, 'kinelab');
  if (!existsSync(join(root, 'node_modules'))) return;
  mkdirSync(dir, { recursive: true });
  try {
    lstatSync(link);
    return;
  } catch {
    /* not there yet */
  }
  symlinkSync('../../bin/kinelab.mjs', link);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  await buildCli();
  linkOwnBin();
}
