/**
 * The explain layer's tables of words (method names, overlay labels, race measures,
 * preset names) and its link errors follow the page's language when they are read,
 * so a module that took the table once still shows the current language.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { chainPreset } from '../../src/explain/chains';
import { ChainSpecError, parseChainSpec } from '../../src/explain/chain-spec';
import { parseEffectorSpec } from '../../src/explain/effector-spec';
import { methodLabels, methodShort } from '../../src/explain/method-colors';
import { OVERLAY_LABELS } from '../../src/explain/overlays';
import { raceMeasureNames } from '../../src/explain/race-measures';
import { useLanguage } from '../../src/i18n';
import { thenChinese } from '../../src/i18n/zh/latin-space';

afterEach(() => useLanguage('en'));

describe('methodLabels', () => {
  it('gives the registry’s English names, then the course’s Chinese ones once the language is zh', () => {
    expect([methodLabels.gn, methodLabels.lm, methodShort['two-joint']]).toEqual([
      'Gauss–Newton',
      'Levenberg–Marquardt',
      '2-joint',
    ]);
    useLanguage('zh');
    expect([methodLabels.gn, methodLabels.lm, methodLabels.gd, methodShort.ccd]).toEqual([
      '高斯-牛顿法',
      '列文伯格-马夸尔特法（LM）',
      '梯度下降',
      'CCD',
    ]);
    expect(Object.keys(methodLabels)).toEqual(['two-joint', 'ccd', 'gd', 'gn', 'lm']);
  });
});

describe('OVERLAY_LABELS', () => {
  it('labels each overlay in the current language', () => {
    expect(OVERLAY_LABELS.labels).toBe('joint names');
    useLanguage('zh');
    expect(OVERLAY_LABELS.labels).toBe('关节名称');
  });
});

describe('raceMeasureNames', () => {
  it('names the measures in the current language', () => {
    useLanguage('zh');
    expect(raceMeasureNames.iteration).toBe('迭代次数');
  });
});

describe('chainPreset', () => {
  it('titles a preset made before the switch in the language after it', () => {
    const arm = chainPreset('arm4');
    useLanguage('zh');
    expect(arm.title).toBe('平面机械臂，4 节，带限位（±120°）');
  });
});

describe('parseChainSpec', () => {
  it('says in Chinese which bone is wrong and quotes the link’s input as typed', () => {
    useLanguage('zh');
    expect(() => parseChainSpec('1,0.8:hinge:q')).toThrow(
      '第 2 根骨骼：未知的轴 “q”（应为 x、y、z 或 0/1/1 这样的向量）',
    );
    const thrown = (() => {
      try {
        parseChainSpec('1,abc');
      } catch (e) {
        return e;
      }
      return null;
    })();
    expect(thrown).toBeInstanceOf(ChainSpecError);
    expect((thrown as ChainSpecError).detail).toBe('长度 “abc” 不是数字');
  });
});

describe('parseEffectorSpec', () => {
  it('says in Chinese which effector is wrong, quoting the item', () => {
    const arm = chainPreset('arm3');
    useLanguage('zh');
    expect(() => parseEffectorSpec('joint1@1,2', arm.skeleton, arm.base)).toThrow(
      '第 1 个末端执行器（“joint1@1,2”）：目标点 “1,2” 需要三个数字 x,y,z',
    );
  });
});

describe('thenChinese', () => {
  it('puts a space between a Latin word and Chinese, none between Chinese and Chinese', () => {
    expect(thenChinese('CCD', '的迭代点')).toBe('CCD 的迭代点');
    expect(thenChinese('两关节解析 IK', '无法')).toBe('两关节解析 IK 无法');
    expect(thenChinese('梯度下降', '的迭代点')).toBe('梯度下降的迭代点');
    expect(thenChinese('循环坐标下降（CCD）', '无法')).toBe('循环坐标下降（CCD）无法');
  });
});
