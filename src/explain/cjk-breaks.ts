/**
 * A line break inside a Chinese sentence is not a space. Markdown turns a soft break
 * into a newline, which the browser shows as a space (Chromium applies no CJK segment
 * break rule), so a narration wrapped in its source reads "十几圈 还多". This core rule
 * drops a soft break whose neighbours on both sides are CJK characters or CJK
 * punctuation; between Latin words, or a Latin word and a CJK one, it stays a space.
 */
import type { MarkdownIt, Token } from 'markdown-it';

/** Han ideographs, CJK punctuation and full-width forms. */
const CJK = /[\u2e80-\u9fff\u3000-\u303f\uf900-\ufaff\ufe30-\ufe4f\uff00-\uffef]/;

/** The text beside a token, looking through markup (strong, em, links) but not through maths or code. */
function neighbour(children: readonly Token[], from: number, step: -1 | 1): string {
  for (let i = from + step; i >= 0 && i < children.length; i += step) {
    const t = children[i];
    if (t.type === 'text') {
      if (t.content === '') continue;
      return step < 0 ? t.content.slice(-1) : t.content[0];
    }
    if (!/_open$|_close$/.test(t.type)) return '';
  }
  return '';
}

export function joinCjkLines(md: MarkdownIt): void {
  md.core.ruler.push('cjk_soft_breaks', (state) => {
    for (const block of state.tokens) {
      const children = block.children;
      if (block.type !== 'inline' || !children) continue;
      for (let i = 0; i < children.length; i++) {
        const t = children[i];
        if (t.type !== 'softbreak') continue;
        if (CJK.test(neighbour(children, i, -1)) && CJK.test(neighbour(children, i, 1))) {
          t.type = 'text';
          t.content = '';
        }
      }
    }
  });
}
