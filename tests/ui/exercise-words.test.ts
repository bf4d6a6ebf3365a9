import { afterEach, describe, expect, it } from 'vitest';
import { useLanguage } from '../../src/i18n';
import { exerciseLinks } from '../../src/ui/exercise/exercise-list';
import { exerciseWords, pageExercise, type PageExercise } from '../../src/ui/exercise/library';
import { readExerciseWords } from '../../src/exercises/content';

afterEach(() => useLanguage('en'));

const ZH = `---
title: 关节链的正向运动学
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
  // Its faults, with their lines, are tested with the reader itself (tests/exercises/words.test.ts).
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
