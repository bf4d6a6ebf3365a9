import { describe, expect, it } from 'vitest';
import { narrationToHtml } from '../../src/explain/markdown';

describe('joinCjkLines', () => {
  it('joins a Chinese sentence wrapped in its source without a space', () => {
    expect(narrationToHtml('第一步让肩关节转了十几圈\n还多。')).toBe('<p>第一步让肩关节转了十几圈还多。</p>\n');
    expect(narrationToHtml('它收敛了，\n误差很小')).toBe('<p>它收敛了，误差很小</p>\n');
  });

  it('looks through bold and emphasis to the characters beside the break', () => {
    expect(narrationToHtml('**信赖域**\n的半径')).toBe('<p><strong>信赖域</strong>的半径</p>\n');
  });

  it('keeps the break between Latin words, and between a Latin word and a Chinese one', () => {
    expect(narrationToHtml('the hand\nmoves')).toBe('<p>the hand\nmoves</p>\n');
    expect(narrationToHtml('用 CCD\n求解')).toBe('<p>用 CCD\n求解</p>\n');
  });
});
