import { afterEach, describe, expect, it } from 'vitest';
import { useLanguage } from '../../src/i18n';
import { exerciseLinks } from '../../src/ui/exercise/exercise-list';
import { exerciseWords, pageExercise, type PageExercise } from '../../src/ui/exercise/library';
import { readExerciseWords } from '../../src/ui/exercise/words';

afterEach(() => useLanguage('en'));

const ZH = `---
id: fk-chain
title: 关节链的正向运动学
lesson: fk-chain
---
为 $n$ 个关节的关节链写出正向运动学。

## 提示

从单位矩阵开始。

## 提示

注意乘法的顺序。
`;

describe('readExerciseWords', () => {
  it('reads the title, the statement and each 提示 section', () => {
    const w = readExerciseWords(ZH, 'lessons/exercises/fk-chain/exercise.zh.md');
    expect(w.title).toBe('关节链的正向运动学');
    expect(w.statement).toBe('为 $n$ 个关节的关节链写出正向运动学。');
    expect(w.hints).toEqual(['从单位矩阵开始。', '注意乘法的顺序。']);
  });

  it('names the file and line of what is wrong', () => {
    const file = 'x/exercise.zh.md';
    expect(() => readExerciseWords('no front matter', file)).toThrow(/^x\/exercise\.zh\.md:1: /);
    expect(() => readExerciseWords('---\nid: a\n---\n正文\n', file)).toThrow(/:2: front matter: title/);
    expect(() => readExerciseWords('---\ntitle: 标题\n---\n正文\n', file)).toThrow(/:4: at least one "## 提示"/);
    expect(() => readExerciseWords('---\ntitle: 标题\n---\n正文\n## 提示\n\n## 提示\n二\n', file)).toThrow(
      /:5: this "## 提示" section is empty/,
    );
  });
});

describe('exerciseWords', () => {
  const en = pageExercise('fk-chain')!;
  const translated: PageExercise = { ...en, translations: { zh: readExerciseWords(ZH, 'zh.md') } };

  it('gives the Chinese words in Chinese, the English ones in English', () => {
    expect(exerciseWords(translated)?.title).toBe('Forward kinematics of a chain');
    useLanguage('zh');
    expect(exerciseWords(translated)?.title).toBe('关节链的正向运动学');
    expect(exerciseWords(translated)?.hints).toHaveLength(2);
  });

  it('falls back to the English when an exercise has no Chinese file', () => {
    useLanguage('zh');
    const english: PageExercise = { ...en, translations: {} };
    expect(exerciseWords(english)?.statement).toBe(en.content!.statement);
  });
});

describe('exerciseLinks', () => {
  it('titles each link in the page’s language: the Chinese file’s title when there is one, else the English', () => {
    useLanguage('zh');
    for (const link of exerciseLinks()) {
      const ex = pageExercise(link.id)!;
      expect(link.title, link.id).toBe(ex.translations.zh?.title ?? ex.content!.title);
    }
    useLanguage('en');
    expect(exerciseLinks().map((l) => l.title)).toEqual(exerciseLinks().map((l) => pageExercise(l.id)!.content!.title));
  });
});
