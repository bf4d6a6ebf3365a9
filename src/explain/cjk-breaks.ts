/**
 * A line break inside a Chinese sentence is no space. Markdown turns the newline of a
 * wrapped line into a space (a soft break), which is right between English words and
 * wrong between two Chinese characters: "实际\n下降量" would read "实际 下降量". This
 * rule renders a soft break as nothing when the text on both sides of it ends and starts
 * with a CJK character, or on either side with full-width punctuation ("Madsen、\nNielsen");
 * between a Chinese character and Latin letters, digits or a formula it stays a space (the
 * glossary's space between Chinese and Latin).
 */
import type { MarkdownIt as Md, Token } from 'markdown-it';

/** CJK ideographs, kana, CJK and full-width punctuation. */
const CJK = /[\u2e80-\u9fff\uf900-\ufaff\u3000-\u303f\uff00-\uffef]/;
/** CJK and full-width punctuation (、，。：；（）…): its glyph carries its own space, so no space goes beside it. */
const PUNCTUATION = /[\u3000-\u303f\uff00-\uff0f\uff1a-\uff20\uff3b-\uff40\uff5b-\uff65]/;
/** Markup that renders no text of its own (emphasis and links open and close around text). */
const WRAPPERS = new Set(['strong_open', 'strong_close', 'em_open', 'em_close', 'link_open', 'link_close']);

/** The character the rendered text has next to token `i`, looking `step` (−1 back, +1 on); '' if none. */
function neighbour(tokens: readonly Token[], i: number, step: -1 | 1): string {
  for (let k = i + step; k >= 0 && k < tokens.length; k += step) {
    const t = tokens[k];
    if (WRAPPERS.has(t.type) || (t.type === 'text' && t.content === '')) continue;
    if (t.type !== 'text') return '';
    return step < 0 ? t.content.slice(-1) : t.content[0];
  }
  return '';
}

export function joinCjkLines(md: Md): void {
  const soft = md.renderer.rules.softbreak;
  md.renderer.rules.softbreak = (tokens, i, options, env, self) => {
    const before = neighbour(tokens, i, -1);
    const after = neighbour(tokens, i, 1);
    if ((CJK.test(before) && CJK.test(after)) || PUNCTUATION.test(before) || PUNCTUATION.test(after)) return '';
    return soft ? soft(tokens, i, options, env, self) : options.breaks ? '<br>\n' : '\n';
  };
}
