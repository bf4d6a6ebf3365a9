/**
 * The formula panel: a list of TeX rows rendered by KaTeX. KaTeX (and its CSS and
 * fonts) is loaded on first use, so the first view does not pay for it. Rows that did
 * not change are not re-rendered, so stepping through a trace stays instant.
 */
import type { FormulaRow } from '../explain/tex';
import { wrappingDisplayTex } from './presenter/tex-breaks';
import { t } from '../i18n';

type Katex = typeof import('katex').default;

let katexPromise: Promise<Katex> | null = null;

export function loadKatex(): Promise<Katex> {
  katexPromise ??= Promise.all([import('katex'), import('katex/dist/katex.min.css')]).then(([k]) => k.default);
  return katexPromise;
}

/** Runs `f` after the next frame has been painted, so that loading it never delays the first picture. */
export function afterFirstPaint(f: () => void): void {
  requestAnimationFrame(() => setTimeout(f, 0));
}

export class FormulaPanel {
  readonly element = document.createElement('div');
  private rendered: string[] = [];
  private katex: Katex | null = null;
  private pending: readonly FormulaRow[] | null = null;

  /** `wrap`: rows wrap to the panel's width (at relations, operators and top-level commas) instead of scrolling. */
  constructor(private readonly options: { readonly wrap?: boolean } = {}) {
    this.element.className = 'formula';
    this.element.setAttribute('aria-live', 'off');
    afterFirstPaint(
      () =>
        void loadKatex().then(
          (k) => {
            this.katex = k;
            if (this.pending) this.show(this.pending);
          },
          (err) => {
            this.element.textContent = t().explain.rendererFailed((err as Error).message);
          },
        ),
    );
  }

  show(rows: readonly FormulaRow[]): void {
    if (!this.katex) {
      this.pending = rows;
      return;
    }
    this.pending = null;
    const el = this.element;
    while (el.children.length > rows.length) el.lastElementChild!.remove();
    rows.forEach((row, i) => {
      const src = row.tex !== undefined ? `tex:${row.tex}` : `text${row.hint ? '-hint' : ''}:${row.text ?? ''}`;
      let div = el.children[i] as HTMLElement | undefined;
      if (!div) {
        div = document.createElement('div');
        el.appendChild(div);
      }
      div.className = row.tex !== undefined ? 'row' : row.hint ? 'row hint' : 'row event-title';
      if (row.tex !== undefined && this.options.wrap) div.classList.add('wrap');
      if (row.key) div.dataset.key = row.key;
      else delete div.dataset.key;
      if (this.rendered[i] === src) return;
      this.rendered[i] = src;
      if (row.tex !== undefined) {
        div.dataset.tex = row.tex;
        const wrap = this.options.wrap === true;
        this.katex!.render(wrap ? wrappingDisplayTex(row.tex) : row.tex, div, {
          displayMode: !wrap,
          throwOnError: false,
          strict: 'ignore',
          output: 'htmlAndMathml',
        });
      } else {
        delete div.dataset.tex;
        div.textContent = row.text ?? '';
      }
    });
    this.rendered.length = rows.length;
  }
}
