import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { seededRandom } from '../test-utils';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const WALK = fileURLToPath(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-main-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

const csv = join(dir, 'targets.csv');
beforeAll(() => {
  // About 3 MB of JSON lines: far more than a pipe holds, so the CLI is still writing when the reader leaves.
  const rand = seededRandom(3);
  writeFileSync(
    csv,
    Array.from({ length: 3000 }, () => `${0.3 + 0.4 * (rand() - 0.5)},${1 + 0.4 * (rand() - 0.5)},0.3`).join('\n'),
  );
});

/** bin/kinelab.mjs with stdout read up to its first line and then closed, as `| head -1` does. */
function firstLineThenClose(
  args: string[],
): Promise<{ line: string; code: number | null; signal: string | null; stderr: string }> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, ['bin/kinelab.mjs', ...args], {
      cwd: ROOT,
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let out = '',
      stderr = '',
      line: string | undefined;
    child.stderr.on('data', (b: Buffer) => {
      stderr += b.toString('utf8');
    });
    child.stdout.on('data', (b: Buffer) => {
      out += b.toString('utf8');
      const end = out.indexOf('\n');
      if (line === undefined && end >= 0) {
        line = out.slice(0, end);
        child.stdout.destroy();
      }
    });
    child.on('error', reject);
    child.on('close', (code, signal) => resolve({ line: line ?? '', code, signal, stderr }));
  });
}

describe('main', () => {
  it('does not install process handlers when imported or called with an Io', async () => {
    const before = process.stdout.listenerCount('error');
    vi.resetModules();
    const { main } = await import('../../src/cli/main');
    expect(process.stdout.listenerCount('error')).toBe(before);
    let stdout = '';
    expect(
      await main(['--version'], {
        stdout: (t) => {
          stdout += t;
        },
        stderr: () => {},
      }),
    ).toBe(0);
    expect(stdout).toBe('kinelab 0.1.0\n');
    expect(process.stdout.listenerCount('error')).toBe(before);
  });

  it('does exit quietly (code 0, nothing on stderr) when stdout closes early, as `kinelab solve … | head -1`', async () => {
    for (const threads of ['1', '3']) {
      const r = await firstLineThenClose([
        'solve',
        WALK,
        '--effector',
        'lWrist',
        '--targets',
        csv,
        '--threads',
        threads,
      ]);
      expect(r.stderr, `--threads ${threads}`).toBe('');
      expect([r.code, r.signal], `--threads ${threads}`).toEqual([0, null]);
      expect(JSON.parse(r.line).status).toBe('converged');
    }
  }, 60_000);
});
