// Bundles the command-line tool (src/cli) into build/cli/kinelab.mjs with esbuild,
// so that `npx kinelab` starts fast on Node 20, which cannot run TypeScript itself.
// It runs on `npm install` (the prepare script) and again from bin/kinelab.mjs
// whenever a source file is newer than the bundle.
import { build } from 'esbuild';
import { existsSync, mkdirSync, symlinkSync, lstatSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { dirname, join } from 'node:path';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

export async function buildCli({ quiet = false } = {}) {
  await build({
    entryPoints: [join(root, 'src/cli/main.ts')],
    outfile: join(root, 'build/cli/kinelab.mjs'),
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    sourcemap: 'inline',
    logLevel: quiet ? 'error' : 'warning',
    // Bundled CommonJS (yaml, zod are ESM; this is a safety net) may call require.
    banner: { js: "import { createRequire as __kinelabCreateRequire } from 'node:module'; const require = __kinelabCreateRequire(import.meta.url);" },
  });
}

// npm links the bins of dependencies into node_modules/.bin but not the project's own;
// linking it there lets `npx kinelab` find it without resolving the whole tree (about
// 0.5 s faster) and lets npm scripts call `kinelab` by name.
function linkOwnBin() {
  const dir = join(root, 'node_modules/.bin');
  const link = join(dir, 'kinelab');
  if (!existsSync(join(root, 'node_modules'))) return;
  mkdirSync(dir, { recursive: true });
  try { lstatSync(link); return; } catch { /* not there yet */ }
  symlinkSync('../../bin/kinelab.mjs', link);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  await buildCli();
  linkOwnBin();
}
