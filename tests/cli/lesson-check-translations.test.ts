import { afterAll, describe, expect, it } from 'vitest';
import { cpSync, mkdirSync, mkdtempSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { main } from '../../src/cli/main';

async function check(files: string[]) {
  let out = '',
    err = '';
  const code = await main(['lesson', 'check', ...files], {
    stdout: (t) => void (out += t),
    stderr: (t) => void (err += t),
  });
  return { code, out, err };
}

const dir = mkdtempSync(join(tmpdir(), 'kinelab-zh-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
cpSync('tests/lessons/fixtures/valid.md', join(dir, 'valid.md'));
const lesson = join(dir, 'valid.md');

describe('kinelab lesson check, languages', () => {
  it('asks nothing of a folder with no zh/ folder: it is written in English only', async () => {
    expect((await check([lesson])).code).toBe(0);
  });

  it("fails a lesson of a folder with a zh/ folder when the lesson's Chinese file is missing", async () => {
    mkdirSync(join(dir, 'zh'), { recursive: true });
    const r = await check([lesson]);
    expect(r.code).toBe(1);
    expect(r.err).toContain(`${lesson}:1: no zh words for this lesson: ${join(dir, 'zh', 'valid.md')} is missing`);
  });

  it('reports a fault of the Chinese file at its own line', async () => {
    writeFileSync(join(dir, 'zh', 'valid.md'), '---\nid: valid\ntitle: 有效\n---\n');
    const r = await check([lesson]);
    expect(r.code).toBe(1);
    expect(r.err).toContain(`${join(dir, 'zh', 'valid.md')}:2: summary: missing: this field is required`);
  });
});

describe('the lessons of this repository', () => {
  // lesson check asks for the Chinese words of a folder that has zh/: this keeps lessons/ such a folder.
  it('are written in English and Chinese: lessons/zh holds a file for every lesson', () => {
    const lessons = readdirSync('lessons').filter((f) => f.endsWith('.md') && f !== 'README.md');
    expect(lessons.length).toBeGreaterThanOrEqual(12);
    expect(readdirSync('lessons/zh').sort()).toEqual(lessons.sort());
  });
});
