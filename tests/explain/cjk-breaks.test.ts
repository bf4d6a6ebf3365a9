import { describe, expect, it } from 'vitest';
import { narrationToHtml } from '../../src/explain/markdown';

describe('joinCjkLines', () => {
  it('joins a wrapped Chinese sentence without a space', () => {
    expect(narrationToHtml('误差下降得比模型预测的\n还多，所以接受。')).toBe(
      '<p>误差下降得比模型预测的还多，所以接受。</p>\n',
    );
  });

  it('joins across bold and full-width punctuation', () => {
    expect(narrationToHtml('它通过**增益比**\n（gain ratio）来比较。')).toBe(
      '<p>它通过<strong>增益比</strong>（gain ratio）来比较。</p>\n',
    );
  });

  it('puts no space beside full-width punctuation, even next to Latin letters', () => {
    expect(narrationToHtml('例如 Madsen、\nNielsen 的讲义')).toBe('<p>例如 Madsen、Nielsen 的讲义</p>\n');
    expect(narrationToHtml('the lecture\n（第 3 讲）')).toBe('<p>the lecture（第 3 讲）</p>\n');
  });

  it('keeps the space between Chinese and Latin letters, digits or English lines', () => {
    expect(narrationToHtml('目标点为\nx。')).toBe('<p>目标点为\nx。</p>\n');
    expect(narrationToHtml('the error\nfalls')).toBe('<p>the error\nfalls</p>\n');
  });

  it('keeps paragraphs apart', () => {
    expect(narrationToHtml('第一段。\n\n第二段。')).toBe('<p>第一段。</p>\n<p>第二段。</p>\n');
  });
});
