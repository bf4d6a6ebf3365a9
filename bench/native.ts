/**
 * Bundles a module of the project as the browser and the CLI run it: esbuild makes one
 * file that Node itself loads (ik.bench.ts runs it in worker threads), not vitest's module runner.
 *
 * Why: vitest runs the project's TypeScript through Vite's SSR transform, which turns
 * every imported function into a property read on a module object at each call. Our
 * hot loops call across modules (the LM step calls evaluate, evaluateFk, residual, the
 * Jacobian pass), so they ran about 20 % slower under vitest than in the built page or
 * the CLI bundle, while three.js, a dependency, is imported by Node natively and pays
 * nothing. Bundling our side as well compares the two as users run them. Dependencies
 * (three.js, closed-chain-ik) stay external: Node loads them from node_modules as before.
 */
import { build } from 'esbuild';
import { mkdirSync } from 'node:fs';
import { basename, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
// Inside the project, so that the bundle's bare imports resolve from node_modules.
const outdir = join(root, 'node_modules/.cache/kinelab-bench');

/** Bundles `entry` (a path relative to bench/) into one ES module file; returns its path. */
export async function bundleNative(entry: string): Promise<string> {
  const file = fileURLToPath(new URL(entry, import.meta.url));
  const outfile = join(outdir, `${basename(file).replace(/\.ts$/, '')}.mjs`);
  mkdirSync(outdir, { recursive: true });
  await build({
    entryPoints: [file],
    outfile,
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    packages: 'external',
    logLevel: 'error',
  });
  return outfile;
}
