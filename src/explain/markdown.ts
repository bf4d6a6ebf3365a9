/**
 * Narration Markdown to HTML, without a DOM (so the CLI's lesson check can run it):
 * markdown-it with raw HTML off, KaTeX for $…$ (inline) and $$…$$ (display), and
 * live values {{ name }} as placeholders that narration.ts fills from the trace
 * cursor. In maths a live value needs spaces inside the braces, `{{ lambda }}`, so
 * that TeX's own `x_{{i}}` is left alone.
 *
 * This stage is already safe by construction (no raw HTML passes, links only to
 * http(s), mailto, relative paths and #anchors, images only from relative paths,
 * KaTeX with trust off so \href, \url and \includegraphics are refused); narration.ts
 * runs DOMPurify over the result as a second line of defence.
 */
import MarkdownIt, { type MarkdownIt as Md, type StateBlock, type StateInline, type Token } from 'markdown-it';
import katex from 'katex';
import { parseLiveRef, type LiveRef } from '../lessons/values';
import { MAX_FORMULA_CHARS, MAX_LESSON_MATH_CHARS, type MathBudget } from '../lessons/limits';
import { formatValue } from './format';
import { joinCjkLines } from './cjk-breaks';

/** The value of a live reference at the cursor (undefined shows as —). */
export type LiveValues = (ref: LiveRef) => unknown;

/** A live value in code (`{{ name }}`), which the page would show as written. */
const LIVE_IN_CODE = /\{\{\s*[^{}\s][^{}]*?\s*\}\}/;

/** `{{ name }}` inside TeX: spaces required on both sides. */
export const LIVE_IN_TEX = /\{\{\s+([^{}]+?)\s+\}\}/g;

const KATEX_OPTIONS = {
  throwOnError: false,
  trust: false,
  strict: 'ignore' as const,
  maxExpand: 1000,
  maxSize: 20,
  output: 'htmlAndMathml' as const,
};

interface Env {
  values?: LiveValues;
}

const SCHEME = /^([a-z][a-z0-9+.-]*):/i;

/** Links: http(s), mailto, relative paths and #anchors only. */
export function isAllowedLink(url: string): boolean {
  const u = url.trim();
  const m = SCHEME.exec(u);
  if (m) return ['http', 'https', 'mailto'].includes(m[1].toLowerCase());
  return !/^[\\/]{2}/.test(u);
}

/** Images: relative paths only, so a lesson never loads anything from another host. */
export function isLocalImage(src: string): boolean {
  const u = src.trim();
  return !SCHEME.test(u) && !/^[\\/]{2}/.test(u);
}

export function escapeHtml(s: string): string {
  return s
    .replace(/&/g, '&amp;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;')
    .replace(/"/g, '&quot;')
    .replace(/'/g, '&#39;');
}

// ---- Parsing rules --------------------------------------------------------------

function mathInline(state: StateInline, silent: boolean): boolean {
  const { src, posMax } = state;
  const pos = state.pos;
  if (src.charCodeAt(pos) !== 0x24 /* $ */) return false;
  const display = src.charCodeAt(pos + 1) === 0x24;
  const open = display ? 2 : 1;
  const start = pos + open;
  if (start >= posMax) return false;
  // $…$ must not start with a space (so "costs $5 and $6" stays text).
  if (!display && /\s/.test(src[start])) return false;
  let end = start;
  for (;;) {
    end = src.indexOf(display ? '$$' : '$', end);
    if (end < 0 || end >= posMax) return false;
    if (src[end - 1] === '\\') {
      end++;
      continue;
    }
    // Inline maths never spans a code span or a blank line.
    if (/`|\n\s*\n/.test(src.slice(start, end))) return false;
    if (!display && (/\s/.test(src[end - 1]) || /\d/.test(src[end + 1] ?? ''))) {
      end++;
      continue;
    }
    break;
  }
  if (end === start) return false;
  if (!silent) {
    const token = state.push('math_inline', 'math', 0);
    token.content = src.slice(start, end);
    token.markup = display ? '$$' : '$';
    token.meta = { offset: pos };
  }
  state.pos = end + open;
  return true;
}

function mathBlock(state: StateBlock, startLine: number, endLine: number, silent: boolean): boolean {
  const begin = state.bMarks[startLine] + state.tShift[startLine];
  const max = state.eMarks[startLine];
  if (state.sCount[startLine] - state.blkIndent >= 4) return false;
  if (state.src.slice(begin, begin + 2) !== '$$') return false;
  const first = state.src.slice(begin + 2, max);
  let content: string;
  let last = startLine;
  if (first.trim().endsWith('$$') && first.trim().length >= 2) {
    content = first.trim().slice(0, -2);
  } else {
    const parts = [first];
    let found = false;
    for (let line = startLine + 1; line < endLine; line++) {
      const text = state.src.slice(state.bMarks[line] + state.tShift[line], state.eMarks[line]);
      if (text.trim().endsWith('$$')) {
        parts.push(text.trim().slice(0, -2));
        last = line;
        found = true;
        break;
      }
      parts.push(text);
    }
    if (!found) return false;
    content = parts.join('\n');
  }
  if (silent) return true;
  state.line = last + 1;
  const token = state.push('math_block', 'math', 0);
  token.block = true;
  // Untrimmed, so that a line count inside the content is a line count in the file.
  token.content = content;
  token.markup = '$$';
  token.map = [startLine, state.line];
  return true;
}

function liveInline(state: StateInline, silent: boolean): boolean {
  const { src, posMax } = state;
  const pos = state.pos;
  if (src.charCodeAt(pos) !== 0x7b || src.charCodeAt(pos + 1) !== 0x7b) return false;
  const end = src.indexOf('}}', pos + 2);
  if (end < 0 || end >= posMax) return false;
  const inner = src.slice(pos + 2, end);
  if (inner.trim() === '' || inner.includes('{') || inner.includes('\n')) return false;
  if (!silent) {
    const token = state.push('live', 'span', 0);
    token.content = inner.trim();
    token.meta = { offset: pos };
  }
  state.pos = end + 2;
  return true;
}

// ---- Rendering ------------------------------------------------------------------

/**
 * Replaces each {{ name }} in TeX with its value (or a placeholder). `display` false
 * (inline maths) writes vectors as rows, so they keep to the line's height.
 */
export function substituteTex(tex: string, values?: LiveValues, display = true): string {
  return tex.replace(LIVE_IN_TEX, (_, inner: string) => {
    const ref = parseLiveRef(inner);
    if (typeof ref === 'string') return '\\text{?}';
    return formatValue(values ? values(ref) : undefined, ref, 'tex', !display);
  });
}

/** The refusal of a formula over MAX_FORMULA_CHARS, in lesson check and on the page alike. */
export function formulaTooLongMessage(chars: number): string {
  return `maths: the formula is ${chars} characters, over the limit of ${MAX_FORMULA_CHARS}: split it`;
}

function renderMath(tex: string, display: boolean, env: Env): string {
  if (tex.length > MAX_FORMULA_CHARS) {
    return `<span class="katex-error">${escapeHtml(formulaTooLongMessage(tex.length))}</span>`;
  }
  const live = new RegExp(LIVE_IN_TEX.source).test(tex);
  const html = katex.renderToString(live ? substituteTex(tex, env.values, display) : tex, {
    ...KATEX_OPTIONS,
    displayMode: display,
  });
  const tag = display ? 'div' : 'span';
  const cls = `kl-math${display ? ' kl-math-display' : ''}${live ? ' kl-live-math' : ''}`;
  const data = live ? ` data-tex="${escapeHtml(tex)}" data-display="${display ? 1 : 0}"` : '';
  return `<${tag} class="${cls}"${data}>${html}</${tag}>`;
}

function renderLive(inner: string, env: Env): string {
  const ref = parseLiveRef(inner);
  if (typeof ref === 'string')
    return `<span class="kl-live kl-live-error" title="${escapeHtml(ref)}">${escapeHtml(`{{ ${inner} }}`)}</span>`;
  const text = formatValue(env.values ? env.values(ref) : undefined, ref, 'text');
  return `<span class="kl-live" data-live="${escapeHtml(inner)}">${escapeHtml(text)}</span>`;
}

export function createNarrationMarkdown(): Md {
  const md = new MarkdownIt({ html: false, linkify: false, typographer: true, breaks: false });
  md.validateLink = isAllowedLink;
  joinCjkLines(md);
  md.inline.ruler.after('escape', 'math_inline', mathInline);
  md.inline.ruler.after('math_inline', 'live', liveInline);
  md.block.ruler.after('blockquote', 'math_block', mathBlock, {
    alt: ['paragraph', 'reference', 'blockquote', 'list'],
  });
  md.renderer.rules.math_inline = (tokens, i, _o, env: unknown) =>
    renderMath(tokens[i].content, tokens[i].markup === '$$', env as Env);
  md.renderer.rules.math_block = (tokens, i, _o, env: unknown) =>
    `${renderMath(tokens[i].content, true, env as Env)}\n`;
  md.renderer.rules.live = (tokens, i, _o, env: unknown) => renderLive(tokens[i].content, env as Env);
  const defaultImage = md.renderer.rules.image!;
  md.renderer.rules.image = (tokens, i, options, env, self) => {
    const src = String(tokens[i].attrGet('src') ?? '');
    if (!isLocalImage(src))
      return `<span class="kl-blocked">[image not shown: ${escapeHtml(self.renderInlineAsText(tokens[i].children ?? [], options, env))}]</span>`;
    return defaultImage(tokens, i, options, env, self);
  };
  const defaultLinkOpen =
    md.renderer.rules.link_open ?? ((tokens, i, options, _env, self) => self.renderToken(tokens, i, options));
  md.renderer.rules.link_open = (tokens, i, options, env, self) => {
    const href = String(tokens[i].attrGet('href') ?? '');
    if (SCHEME.test(href)) {
      tokens[i].attrSet('rel', 'noopener noreferrer');
      tokens[i].attrSet('target', '_blank');
    }
    return defaultLinkOpen(tokens, i, options, env, self);
  };
  return md;
}

let shared: Md | undefined;
function narrationMarkdown(): Md {
  return (shared ??= createNarrationMarkdown());
}

/** Narration to HTML (not yet DOMPurify'd: use narration.ts in the page). */
export function narrationToHtml(markdown: string, values?: LiveValues): string {
  return narrationMarkdown().render(markdown, { values } satisfies Env);
}

export interface NarrationInspection {
  readonly refs: { readonly text: string; readonly line: number }[];
  readonly problems: { readonly line: number; readonly message: string }[];
}

/**
 * The live references and the maths faults of a narration, with 0-based lines (for `lesson check`).
 * Typesetting draws on `budget` (the lesson's maths so far); past it, formulas are reported, not typeset.
 */
export function inspectNarration(markdown: string, budget?: MathBudget): NarrationInspection {
  const tokens = narrationMarkdown().parse(markdown, {});
  const refs: { text: string; line: number }[] = [];
  const problems: { line: number; message: string }[] = [];
  const lineIn = (base: number, content: string, offset: number) =>
    base + (content.slice(0, offset).match(/\n/g)?.length ?? 0);
  const checkTex = (tex: string, display: boolean, line: number) => {
    for (const m of tex.matchAll(LIVE_IN_TEX)) refs.push({ text: m[1], line: lineIn(line, tex, m.index ?? 0) });
    if (tex.length > MAX_FORMULA_CHARS) {
      problems.push({ line, message: formulaTooLongMessage(tex.length) });
      return;
    }
    if (budget) {
      // Reported once, at the formula that passes the limit; the ones after it are not typeset.
      if (budget.left >= 0 && tex.length > budget.left) {
        problems.push({
          line,
          message:
            `maths: the lesson's formulas pass the limit of ${MAX_LESSON_MATH_CHARS} ` +
            'characters in all here: shorten them or split the lesson',
        });
      }
      budget.left -= tex.length;
      if (budget.left < 0) return;
    }
    try {
      katex.renderToString(
        substituteTex(tex, () => 1, display),
        { ...KATEX_OPTIONS, throwOnError: true, displayMode: display },
      );
    } catch (err) {
      problems.push({ line, message: `maths: ${(err as Error).message.replace(/^KaTeX parse error: /, '')}` });
    }
  };
  const walk = (list: Token[], base: number, content: string) => {
    // A table cell's inline token has no line of its own: it takes its row's (the last one seen).
    let blockLine = base;
    for (const t of list) {
      if (t.map) blockLine = t.map[0];
      const offset = (t.meta as { offset?: number } | null)?.offset;
      const line = t.map ? t.map[0] : offset !== undefined ? lineIn(base, content, offset) : blockLine;
      if (t.type === 'math_block') checkTex(t.content, true, line);
      else if (t.type === 'math_inline') checkTex(t.content, t.markup === '$$', line);
      else if (t.type === 'live') refs.push({ text: t.content, line });
      // Braces left in the text are a live value Markdown took apart (a `|` in a table cell).
      else if (t.type === 'text' && LIVE_IN_CODE.test(t.content)) {
        problems.push({
          line,
          message: `"${LIVE_IN_CODE.exec(t.content)?.[0] ?? ''}" is not a live value here (in a table, a | inside it splits the cell: leave out the format)`,
        });
      } else if (t.type === 'text' && /\{\{[^{}]*$/.test(t.content)) {
        problems.push({
          line,
          message: `"{{" without its "}}": a live value split apart (in a table, a | inside it splits the cell: leave out the format)`,
        });
      }
      // Code is shown as written, so a live value there would read "{{ name }}" on the page.
      else if (
        (t.type === 'code_inline' || t.type === 'fence' || t.type === 'code_block') &&
        LIVE_IN_CODE.test(t.content)
      ) {
        problems.push({
          line,
          message: `live value ${LIVE_IN_CODE.exec(t.content)?.[0] ?? ''} inside code is shown as written: take it out of the backticks`,
        });
      }
      if (t.children) walk(t.children, t.map ? t.map[0] : line, t.content);
    }
  };
  walk(tokens, 0, markdown);
  return { refs, problems };
}
