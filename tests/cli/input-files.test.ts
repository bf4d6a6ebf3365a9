import { execFileSync, spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main';
import { readInputFile } from '../../src/cli/input-file';
import { fsReason } from '../../src/cli/fs-errors';

const WALK = fileURLToPath(new URL('../fixtures/bvh/games105_walk60.bvh', import.meta.url));
const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'kinelab-input-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

async function run(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  let stdout = '',
    stderr = '';
  const code = await main(args, {
    stdout: (t) => {
      stdout += t;
    },
    stderr: (t) => {
      stderr += t;
    },
  });
  return { code, stdout, stderr };
}

/** A named pipe at `path` fed `text` by a child process (a writer the test does not block on). */
function fifoFedWith(name: string, text: string): string {
  const path = join(dir, name);
  const source = `${path}.txt`;
  writeFileSync(source, text);
  execFileSync('mkfifo', [path]);
  // The reader reads synchronously: the writer must not need this process's event loop.
  spawn('sh', ['-c', 'cat "$1" > "$2"', 'sh', source, path], { stdio: 'ignore' });
  return path;
}

describe('readInputFile', () => {
  it('does refuse a directory and a device by their type, naming the file, before reading a byte', () => {
    expect(() => readInputFile(dir)).toThrow(/this is a directory, not a file: give a regular file or a pipe/);
    // /dev/zero never ends: refused by its type, not by reading it.
    expect(() => readInputFile('/dev/zero')).toThrow(/this is a character device, not a file/);
  });

  it('does read a pipe, as `--targets <(…)` gives one', () => {
    expect(readInputFile(fifoFedWith('ok.fifo', '1,2,3\n'))).toBe('1,2,3\n');
  });

  it('does refuse a named pipe that no writer opens, instead of waiting forever', () => {
    const path = join(dir, 'lonely.fifo');
    execFileSync('mkfifo', [path]);
    expect(() => readInputFile(path, { pipeWriterWaitMs: 200 })).toThrow(
      'a pipe that nothing wrote to in 0.2 s (no writer opened it)',
    );
  });

  it('does wait for a writer that comes late and read to its end', () => {
    const path = join(dir, 'late.fifo');
    writeFileSync(`${path}.txt`, '4,5,6\n');
    execFileSync('mkfifo', [path]);
    spawn('sh', ['-c', 'sleep 0.5; cat "$1" > "$2"', 'sh', `${path}.txt`, path], { stdio: 'ignore' });
    expect(readInputFile(path)).toBe('4,5,6\n');
  });

  it('does refuse a file over the size limit by its size, and a pipe over it while reading', () => {
    const big = join(dir, 'big.csv');
    writeFileSync(big, 'x'.repeat(5000));
    expect(() => readInputFile(big, { maxBytes: 4000 })).toThrow(/5000 bytes, over the limit of 4000 bytes/);
    const pipe = fifoFedWith('big.fifo', '1,2,3\n'.repeat(2_000_000));
    expect(() => readInputFile(pipe, { maxBytes: 1_000_000 })).toThrow(/larger than the limit of 1000000 bytes/);
  });

  it('does refuse a line over maxLineBytes at that line, so a stream with no line break stops there', () => {
    const pipe = fifoFedWith('long.fifo', `1,2,3\n4,5,6\n${'9'.repeat(3_000_000)}`);
    let message = '';
    try {
      readInputFile(pipe, { maxLineBytes: 4096, lineNoun: 'a line of --targets' });
    } catch (err) {
      message = (err as { format(): string }).format();
    }
    expect(message).toBe(`${pipe}:3: the line is longer than 4096 bytes, the limit for a line of --targets`);
  });
});

describe('fsReason', () => {
  it('does say in words what a file-system error code means, with the code', () => {
    const err = Object.assign(new Error('ENOSPC: no space left on device, write'), { code: 'ENOSPC' });
    expect(fsReason(err)).toBe('no space left on the device (ENOSPC)');
  });
});

describe('kinelab with files that are not BVH files', () => {
  it('does refuse a directory or a device for FILE and --targets in one line, with no internal error', async () => {
    for (const args of [
      ['bvh', 'info', dir],
      ['fk', '/dev/zero'],
      ['solve', dir, '--effector', 'a', '--target', '0,0,0'],
      ['solve', WALK, '--effector', 'lWrist', '--targets', '/dev/zero'],
    ]) {
      const r = await run(...args);
      expect(r.code, args.join(' ')).toBe(1);
      expect(r.stderr, args.join(' ')).toMatch(/^\S+: this is a (directory|character device), not a file[^\n]*\n$/);
    }
  });

  it('does say that a missing file is missing, naming it', async () => {
    const r = await run('fk', join(dir, 'none.bvh'));
    expect([r.code, r.stderr]).toEqual([1, `${join(dir, 'none.bvh')}: no such file or folder (ENOENT)\n`]);
  });

  it('does solve targets from a pipe', async () => {
    const pipe = fifoFedWith('t.fifo', '0.3,1,0.3\n');
    const r = await run('solve', WALK, '--effector', 'lWrist', '--targets', pipe, '--threads', '1');
    expect(r.code).toBe(0);
    expect(JSON.parse(r.stdout).status).toBe('converged');
  });
});

describe.runIf(existsSync('/dev/full'))('kinelab solve writing to a full device', () => {
  it('does report --out and --trace on a full disk in one line, exit 1, and prints no result', async () => {
    for (const flag of ['--out', '--trace']) {
      const r = await run('solve', WALK, '--effector', 'lWrist', '--target', '0.3,1,0.3', flag, '/dev/full');
      expect([r.code, r.stdout, r.stderr], flag).toEqual([
        1,
        '',
        `kinelab solve: ${flag} /dev/full: not written: no space left on the device (ENOSPC)\n`,
      ]);
    }
  });

  it('does report a full stdout in one line, exit 1', () => {
    const r = execFileSync('sh', ['-c', `node bin/kinelab.mjs fk "${WALK}" 2>&1 > /dev/full; echo "exit $?"`], {
      cwd: ROOT,
      encoding: 'utf8',
    });
    expect(r).toBe('kinelab: cannot write the output: no space left on the device (ENOSPC)\nexit 1\n');
  }, 30_000);
});
