import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { readRegularFile, realPathInside, type ReadRules } from '../../src/cli/commands/lesson-check-files';

const posix = process.platform !== 'win32';
let dir = '';
const rules: ReadRules = {
  maxBytes: 8,
  tooLarge: (n) => `too large (${n ?? '?'})`,
  notRegular: (kind) => `not regular: ${kind}`,
  hardLinked: (links) => `${links} links`,
};

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'kinelab-files-'));
  mkdirSync(join(dir, 'lessons'));
  writeFileSync(join(dir, 'lessons/small.bvh'), 'HIERARCHY');
  writeFileSync(join(dir, 'lessons/ok.bvh'), 'ok');
  writeFileSync(join(dir, 'outside.bvh'), 'SECRET');
  symlinkSync(join(dir, 'outside.bvh'), join(dir, 'lessons/out.bvh'));
  symlinkSync('ok.bvh', join(dir, 'lessons/in.bvh'));
  if (posix) execFileSync('mkfifo', [join(dir, 'lessons/fifo.bvh')]);
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('readRegularFile', () => {
  it('reads a regular file within the limit', () => {
    expect(readRegularFile(join(dir, 'lessons/ok.bvh'), 'ok.bvh', rules)).toBe('ok');
  });

  it('refuses a file over the limit by its size, before reading it', () => {
    expect(() => readRegularFile(join(dir, 'lessons/small.bvh'), 's', rules)).toThrow('too large (9)');
  });

  it('refuses a directory and a character device by their type', () => {
    expect(() => readRegularFile(join(dir, 'lessons'), 'd', rules)).toThrow('not regular: a directory');
    if (posix) expect(() => readRegularFile('/dev/zero', 'z', rules)).toThrow('not regular: a character device');
  });

  it.skipIf(!posix)('refuses a FIFO without opening it, so it never waits for a writer', () => {
    expect(() => readRegularFile(join(dir, 'lessons/fifo.bvh'), 'f', rules)).toThrow(
      'not regular: a FIFO (named pipe)',
    );
  });

  it('says "no such file" with the name it was given', () => {
    expect(() => readRegularFile(join(dir, 'none.bvh'), 'none.bvh', rules)).toThrow(/^no such file none\.bvh$/);
  });
});

describe('realPathInside', () => {
  it('follows a symbolic link that stays in the folder', () => {
    expect(realPathInside(join(dir, 'lessons'), join(dir, 'lessons/in.bvh'), 'in.bvh')).toMatch(/ok\.bvh$/);
  });

  it('refuses a symbolic link that leads out, naming the link and not the target', () => {
    let message = '';
    try {
      realPathInside(join(dir, 'lessons'), join(dir, 'lessons/out.bvh'), 'lessons/out.bvh');
    } catch (err) {
      message = (err as Error).message;
    }
    expect(message).toBe(
      "lessons/out.bvh leads out of the lesson's folder (a symbolic link): " +
        "a lesson's BVH files live in its folder or below it",
    );
  });
});
