/**
 * Narration in the page: Markdown + KaTeX + live values (markdown.ts), sanitised
 * with DOMPurify, mounted into an element and updated as the trace cursor moves.
 *
 *   const view = mountNarration(el, step.narration.text);
 *   view.update(liveValuesAt(run.trace, cursor));   // on every cursor change
 *
 * A lesson file cannot run script or load remote content: markdown.ts emits no raw
 * HTML, only safe links and local images, and KaTeX runs with trust off; DOMPurify
 * then removes anything executable, and a hook drops remote URLs and url() styles.
 */
import DOMPurify from 'dompurify';
import katex from 'katex';
import { lookupValue, parseLiveRef } from '../../lessons/values';
import type { LessonTrace } from '../../lessons/trace';
import { isAllowedLink, isLocalImage, narrationToHtml, substituteTex, type LiveValues } from '../../explain/markdown';
import { formatValue } from '../../explain/format';

export type { LiveValues } from '../../explain/markdown';
export { inspectNarration, narrationToHtml } from '../../explain/markdown';
export { formatNumber, formatValue } from '../../explain/format';

const FORBID_TAGS = [
  'script',
  'style',
  'iframe',
  'frame',
  'object',
  'embed',
  'form',
  'input',
  'button',
  'textarea',
  'select',
  'link',
  'meta',
  'base',
  'video',
  'audio',
  'source',
  'track',
  'picture',
  'foreignObject',
  'use',
  'image',
  'animate',
  'set',
];
const URL_ATTRS = ['href', 'src', 'xlink:href', 'action', 'formaction', 'srcset', 'poster', 'background'];

let hooked = false;
function installHooks(): void {
  if (hooked) return;
  hooked = true;
  DOMPurify.addHook('afterSanitizeAttributes', (node) => {
    const el = node as Element;
    if (!el.getAttribute) return;
    for (const a of URL_ATTRS) {
      const v = el.getAttribute(a);
      if (v === null) continue;
      const ok = el.tagName.toLowerCase() === 'img' && a === 'src' ? isLocalImage(v) : a === 'href' && isAllowedLink(v);
      if (!ok) el.removeAttribute(a);
    }
    const style = el.getAttribute('style');
    // KaTeX's inline styles are plain lengths and colours; anything that can fetch goes.
    if (style !== null && /url\s*\(|@import|expression\s*\(|javascript:/i.test(style)) el.removeAttribute('style');
    if (el.tagName.toLowerCase() === 'a' && el.getAttribute('target')) el.setAttribute('rel', 'noopener noreferrer');
  });
}

/** Sanitises HTML for the page. Needs a DOM (the page or a browser test); throws without one. */
export function sanitizeNarrationHtml(html: string): string {
  if (!DOMPurify.isSupported) throw new Error('sanitizeNarrationHtml needs a DOM (DOMPurify is not supported here)');
  installHooks();
  return DOMPurify.sanitize(html, {
    USE_PROFILES: { html: true, mathMl: true, svg: true },
    FORBID_TAGS,
    FORBID_ATTR: ['srcset', 'formaction', 'action', 'ping'],
    ADD_ATTR: ['target', 'data-live', 'data-tex', 'data-display'],
    ALLOW_DATA_ATTR: false,
  }) as string;
}

/** Narration Markdown to sanitised HTML, with live values if given. */
export function renderNarration(markdown: string, values?: LiveValues): string {
  return sanitizeNarrationHtml(narrationToHtml(markdown, values));
}

/** Live values at a trace cursor, for update(). */
export function liveValuesAt(trace: LessonTrace, cursor: number): LiveValues {
  return (ref) => {
    const r = lookupValue(trace, cursor, ref.path);
    return r.found ? r.value : undefined;
  };
}

export interface NarrationView {
  /** Writes the values at the cursor into every live value and live formula. */
  update(values: LiveValues): void;
  /** The live value texts in the narration, e.g. ['error', 'theta[2] | deg']. */
  readonly refs: readonly string[];
}

/** Renders the narration into `container` (replacing its content) and returns its updater. */
export function mountNarration(container: HTMLElement, markdown: string, values?: LiveValues): NarrationView {
  container.innerHTML = renderNarration(markdown, values);
  const spans = Array.from(container.querySelectorAll<HTMLElement>('[data-live]'));
  const maths = Array.from(container.querySelectorAll<HTMLElement>('.kl-live-math[data-tex]'));
  const parsed = spans.map((s) => parseLiveRef(s.dataset.live ?? ''));
  return {
    refs: spans.map((s) => s.dataset.live ?? ''),
    update(v: LiveValues) {
      spans.forEach((s, i) => {
        const ref = parsed[i];
        s.textContent = typeof ref === 'string' ? '?' : formatValue(v(ref), ref, 'text');
      });
      for (const m of maths) {
        const display = m.dataset.display === '1';
        katex.render(substituteTex(m.dataset.tex ?? '', v, display), m, {
          throwOnError: false,
          trust: false,
          strict: 'ignore',
          maxExpand: 1000,
          maxSize: 20,
          displayMode: display,
        });
      }
    },
  };
}
