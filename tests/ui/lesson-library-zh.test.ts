import { describe, expect, it } from 'vitest';
import { buildLibrary } from '../../src/ui/lesson-catalog/library';

const source = [
  '---',
  'id: arm',
  'title: The arm',
  'summary: Two bones.',
  'order: 1',
  '---',
  '',
  '```yaml',
  'id: first',
  'title: The first step',
  'scene: { chain: { bones: [{ length: 1 }, { length: 1 }] } }',
  'pose: [20, 20]',
  '```',
  '',
  'The arm at $\\theta_1$: {{ jointCount }} joints.',
  '',
  '---',
  '',
  '```yaml',
  'id: second',
  'title: The second step',
  '```',
  '',
  'Still {{ jointCount }} joints.',
  '',
].join('\n');

const words = (second: string) =>
  [
    '---',
    'id: arm',
    'title: 手臂',
    'summary: 两节骨骼。',
    '---',
    '',
    '```yaml',
    'id: first',
    'title: 第一步',
    '```',
    '',
    '$\\theta_1$ 处的手臂：{{ jointCount }} 个关节。',
    '',
    '---',
    '',
    '```yaml',
    'id: second',
    'title: 第二步',
    '```',
    '',
    second,
    '',
  ].join('\n');

const files = { '/lessons/01-arm.md': source };

describe('buildLibrary', () => {
  it('gives each lesson in Chinese from lessons/zh/, over the source’s steps', () => {
    const lib = buildLibrary(files, { '/lessons/zh/01-arm.md': words('仍是 {{ jointCount }} 个关节。') }, 'zh');
    const entry = lib.find('arm')!;
    expect(entry.issues).toEqual([]);
    expect(entry.lesson!.meta.title).toBe('手臂');
    expect(entry.lesson!.meta.summary).toBe('两节骨骼。');
    expect(entry.lesson!.steps.map((s) => s.title)).toEqual(['第一步', '第二步']);
    expect(entry.lesson!.steps[0].narration.text).toContain('个关节');
    // The steps themselves are the source's.
    expect(entry.lesson!.steps[0].state.pose).toEqual(lib.find('arm')!.lesson!.steps[0].state.pose);
    expect(entry.file).toBe('lessons/01-arm.md');
  });

  it("keeps the source's words for a step whose Chinese words are at fault, and lists the faults with its own", () => {
    const lib = buildLibrary(files, { '/lessons/zh/01-arm.md': words('仍是 {{ dofCount }} 个自由度。') }, 'zh');
    const entry = lib.find('arm')!;
    expect(entry.lesson!.steps[0].title).toBe('第一步');
    expect(entry.lesson!.steps[1].title).toBe('The second step');
    expect(entry.lesson!.steps[1].narration.text).toContain('Still');
    // The narration lacks the source's {{ jointCount }} and has a {{ dofCount }} the source has not.
    expect(entry.issues.map((i) => [i.file, i.line])).toEqual([
      ['lessons/zh/01-arm.md', 21],
      ['lessons/zh/01-arm.md', 21],
    ]);
    expect(entry.issues.map((i) => i.message).join('\n')).toMatch(/jointCount[\s\S]*dofCount/);
  });

  it('shows a lesson without Chinese words in English, and the English library ignores the words', () => {
    const zh = buildLibrary(files, {}, 'zh').find('arm')!;
    expect(zh.lesson!.meta.title).toBe('The arm');
    expect(zh.issues).toEqual([]);
    const en = buildLibrary(files, { '/lessons/zh/01-arm.md': words('x') }).find('arm')!;
    expect(en.lesson!.meta.title).toBe('The arm');
  });
});
