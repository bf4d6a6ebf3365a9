/**
 * The playground's composed lines in Chinese: the same numbers as in English, in the
 * catalogue's Chinese sentences, and back to English when the language switches back.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { chainPreset } from '../../../src/explain/chains';
import { customChainPreset } from '../../../src/explain/custom-chain';
import { parseChainSpec } from '../../../src/explain/chain-spec';
import { useLanguage } from '../../../src/i18n';
import { legendItems } from '../../../src/views/playground/legend';
import { stackedShape } from '../../../src/views/playground/effector-editor';
import { PlaygroundSession } from '../../../src/views/playground/session';
import { dragStatus, fkStatus, noTraceStatus, traceStatus } from '../../../src/views/playground/status';

afterEach(() => useLanguage('en'));

describe('traceStatus', () => {
  it('names the method, the error, the iteration and the ending in Chinese, with the English numbers', () => {
    const t = new PlaygroundSession(chainPreset('arm2'), 'gn', {}, true, [0.4, 1.3, 0]).recordFrom([20, 40]);
    const english = traceStatus(t, t.events[1], 1);
    useLanguage('zh');
    const mid = traceStatus(t, t.events[1], 1);
    expect(mid).toMatch(
      /^高斯-牛顿法 · <span class="err">误差 [^<]+<\/span> · <span class="st ">第 1 \/ \d+ 次迭代<\/span>/,
    );
    // The same error, written the same way.
    expect(mid.match(/误差 ([^<]+)</)?.[1]).toBe(english.match(/error ([^<]+)</)?.[1]);
    const last = t.events.length - 1;
    expect(traceStatus(t, t.events[last], last)).toContain('<span class="st converged">已收敛</span>');
  });
});

describe('dragStatus', () => {
  it('gives the live error and the frame’s iterations in Chinese', () => {
    useLanguage('zh');
    expect(dragStatus(0.5, 3)).toMatch(/^拖动中 · <span class="err">误差 .*0\.5.*<\/span>，本帧 3 次迭代$/);
  });
});

describe('fkStatus', () => {
  it('gives the effector position in Chinese', () => {
    useLanguage('zh');
    expect(fkStatus([1, 2, 0])).toMatch(/^FK · 末端位于 \(1.*, 2.*, 0.*\)$/);
    expect(noTraceStatus()).toBe('尚未记录求解过程。');
  });
});

describe('legendItems', () => {
  it('names what is drawn in Chinese, with the ellipsoid’s step as in English', () => {
    useLanguage('zh');
    const items = legendItems({ mode: 'ik', solver: 'ccd', overlays: ['manipulability'], ellipsoidStep: 0.25 });
    expect(items.map((i) => i.text)).toEqual([
      '末端执行器 f(θ)',
      '目标点 x̃',
      'e：关节 → 末端',
      't：关节 → 目标点',
      '椭球：f + JΔθ（‖Δθ‖ ≤ 0.25 rad）',
    ]);
  });
});

describe('stackedShape', () => {
  it('says J’s shape and the pseudoinverse Gauss–Newton takes, in each language', () => {
    const s = new PlaygroundSession(chainPreset('arm3'), 'gn', {}, true, [1.2, 1, 0]);
    expect(stackedShape(s.problem)).toBe('J is 3×3 (1 effector × 3 rows, 3 DOFs): square.');
    useLanguage('zh');
    expect(stackedShape(s.problem)).toBe('J 为 3×3（1 个末端执行器 × 3 行，3 个自由度）：方阵。');
  });
});

describe('customChainPreset', () => {
  it('titles the chain by its bone count in the language of the moment it is shown', () => {
    const one = customChainPreset(parseChainSpec('1'));
    const two = customChainPreset(parseChainSpec('1,0.8'));
    expect([one.title, two.title]).toEqual(['Your chain, 1 bone', 'Your chain, 2 bones']);
    useLanguage('zh');
    expect([one.title, two.title]).toEqual(['自定义关节链，1 根骨骼', '自定义关节链，2 根骨骼']);
  });
});
