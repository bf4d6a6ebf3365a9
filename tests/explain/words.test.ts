import { afterEach, describe, expect, it } from 'vitest';
import { t, useLanguage } from '../../src/i18n';
import { jointName, methodName, statusWord, valueWord, yesNo } from '../../src/explain/words';
import { formatValue } from '../../src/explain/format';

afterEach(() => useLanguage('en'));

describe('statusWord', () => {
  it('names a status in Chinese with the glossary’s terms, and as the trace has it in English', () => {
    useLanguage('zh');
    expect(statusWord('converged')).toBe('已收敛');
    expect(statusWord('diverged')).toBe('发散');
    expect(statusWord('stalled')).toBe('停滞');
    useLanguage('en');
    expect(statusWord('converged')).toBe('converged');
  });

  it('shows a status it does not know as it is', () => {
    useLanguage('zh');
    expect(statusWord('exploded')).toBe('exploded');
  });
});

describe('methodName', () => {
  it("gives each method's name in the page's language, keyed by its kind", () => {
    expect(methodName('lm')).toBe('Levenberg–Marquardt');
    useLanguage('zh');
    expect(methodName('lm')).toBe('列文伯格-马夸尔特法（LM）');
    expect(methodName('gn')).toBe('高斯-牛顿法');
    expect(methodName('gd')).toBe('梯度下降');
  });
});

describe('jointName', () => {
  it("names the lessons' joints in Chinese and keeps any other name (a BVH file's) as it is", () => {
    useLanguage('zh');
    expect(jointName('elbow')).toBe('肘关节');
    expect(jointName('shoulder')).toBe('肩关节');
    expect(jointName('hand')).toBe('手');
    expect(jointName('joint3')).toBe('关节 3');
    expect(jointName('LeftUpLeg')).toBe('LeftUpLeg');
  });

  it('keeps every name as it is in English', () => {
    expect(jointName('elbow')).toBe('elbow');
    expect(jointName('joint3')).toBe('joint3');
  });
});

describe('valueWord', () => {
  it('turns a ranking’s method kinds, statuses and joint names into Chinese words', () => {
    useLanguage('zh');
    expect(['lm', 'converged', 'wrist', 'ZYX'].map(valueWord)).toEqual([
      '列文伯格-马夸尔特法（LM）',
      '已收敛',
      '腕关节',
      'ZYX',
    ]);
  });

  it('leaves them as the trace holds them in English', () => {
    expect(['lm', 'converged', 'wrist'].map(valueWord)).toEqual(['lm', 'converged', 'wrist']);
  });
});

describe('formatValue', () => {
  it('shows live words and booleans in Chinese in text and keeps numbers to the same digits', () => {
    useLanguage('zh');
    expect(formatValue('converged', {}, 'text')).toBe('已收敛');
    expect(formatValue(true, {}, 'text')).toBe('是');
    expect(formatValue(false, {}, 'text')).toBe('否');
    expect(formatValue(0.000123456, {}, 'text')).toBe('1.235×10⁻⁴');
    expect(formatValue([1, 2.5, 0], {}, 'text')).toBe('(1, 2.5, 0)');
    expect(yesNo(true)).toBe('是');
  });

  it('writes a word inside a formula in the page’s language too, as TeX text', () => {
    useLanguage('zh');
    expect(formatValue('converged', {}, 'tex')).toBe('\\text{已收敛}');
    expect(formatValue(true, {}, 'tex')).toBe('\\text{是}');
    useLanguage('en');
    expect(formatValue('converged', {}, 'tex')).toBe('\\text{converged}');
  });

  it('reads yes and no in English as before', () => {
    expect(formatValue(true, {}, 'text')).toBe('yes');
    expect(formatValue('converged', {}, 'text')).toBe('converged');
  });
});

describe('explain.reason', () => {
  it("puts a converged solve's reason into Chinese with its numbers as they are, and quotes any other", () => {
    useLanguage('zh');
    const w = t().explain;
    expect(w.reason('error 6.232e-8 ≤ tolerance 0.000001')).toBe('误差 6.232e-8 ≤ 容差 0.000001');
    expect(w.reason('maxIterations is 0')).toBe('maxIterations is 0');
    useLanguage('en');
    expect(t().explain.reason('error 6.232e-8 ≤ tolerance 0.000001')).toBe('error 6.232e-8 ≤ tolerance 0.000001');
  });
});
