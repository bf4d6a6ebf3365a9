/**
 * How long `kinelab --help` takes as a process, beside a bare `node -e ''`: kinelab's
 * own start-up cost is the difference of the two best runs. Target: under 200 ms
 * (about 0.3 s in all with node's own 0.1 s). A bench row, not a test: on a loaded
 * machine a timed assertion fails for reasons that are not kinelab's.
 *
 *   npx vitest bench --run --project bench bench/cli-startup.bench.ts
 */
import { spawnSync } from 'node:child_process';
import { statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, bench, describe } from 'vitest';

const root = fileURLToPath(new URL('..', import.meta.url));
const best = { kinelab: Infinity, node: Infinity };

function timed(key: keyof typeof best, args: string[]): () => void {
  return () => {
    const t0 = performance.now();
    spawnSync(process.execPath, args, { cwd: root, stdio: 'ignore' });
    best[key] = Math.min(best[key], performance.now() - t0);
  };
}

// Rebuilds the CLI bundle if a source changed, outside the timed runs.
spawnSync(process.execPath, ['bin/kinelab.mjs', '--version'], { cwd: root });

describe('start-up', () => {
  bench('kinelab --help', timed('kinelab', ['bin/kinelab.mjs', '--help']), { iterations: 10, time: 0 });
  bench('node -e ""', timed('node', ['-e', '']), { iterations: 10, time: 0 });
});

afterAll(() => {
  const own = best.kinelab - best.node;
  const bundleMB = statSync(join(root, 'build/cli/kinelab.mjs')).size / 1e6;
  const verdict = own < 200 ? 'met' : 'NOT met';
  console.log(
    `\n  kinelab --help: ${own.toFixed(0)} ms more than a bare node (best of 10 each;` +
      ` target < 200 ms: ${verdict});` +
      ` the entry module is ${bundleMB.toFixed(2)} MB\n`,
  );
});
