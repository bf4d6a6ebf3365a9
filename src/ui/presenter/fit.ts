/**
 * On a projector a lesson step must fit its screen: nobody scrolls a slide. The text
 * column (step title, narration, formula) is fitted by shrinking its type (the CSS
 * variable --fit, a factor on the column's font size, present-fit.css), by bisection
 * between 1 and a floor below which a room can no longer read it. Formulas and tables
 * wider than the column are scaled to its width first (a formula's rows wrap, see
 * tex-breaks.ts, but a matrix cannot). When even the floor does not fit, the formula
 * folds behind a "Show the formula" toggle (M): the narration gets the column, and the
 * toggle swaps the two, each fitted on its own.
 *
 * A new step fits from full size; as the cursor moves and numbers change length the
 * type only shrinks (never grows back within a step), so it does not jitter during playback.
 */
import './present-fit.css';
import { t } from '../../i18n';

export interface FitParts {
  /** The lesson view's root: carries the fold classes. */
  readonly root: HTMLElement;
  /** The text column that must not scroll. */
  readonly box: HTMLElement;
  /** The formula panel, folded when the column does not fit. */
  readonly formulaBox: HTMLElement;
  /** The button that shows the folded formula or goes back to the text. */
  readonly toggle: HTMLButtonElement;
}

/** Things wider than the column that are scaled down to its width. */
const WIDE = '.lv-narration .katex-display, .lv-narration table, .lv-formula .row, .lv-step-title';
/** Below this factor the type is too small to read from the back of a room (about 13 px at 1280 × 720). */
const FLOOR = 0.66;
/** A wide item is never scaled below this, whatever its width. */
const WIDE_FLOOR = 0.45;
const BISECTIONS = 6;

export class PresentFit {
  /** The factor on the column's type now. */
  scale = 1;
  /** Whether the formula is folded behind its toggle, and whether it is shown instead of the text. */
  folded = false;
  formulaOpen = false;
  private readonly observer: ResizeObserver;
  private frame = 0;
  private boxSize = '';

  constructor(private readonly parts: FitParts) {
    parts.toggle.addEventListener('click', () => this.toggleFormula());
    this.observer = new ResizeObserver(() => this.later());
    this.observer.observe(parts.box);
    for (const child of Array.from(parts.box.children)) this.observer.observe(child);
    this.showFold();
  }

  /** A new step (or a new screen size): full size, formula unfolded, then as large as fits. */
  refit(): void {
    this.folded = false;
    this.formulaOpen = false;
    this.showFold();
    this.fitOrFold(1);
    this.boxSize = this.sizeOf(this.parts.box);
  }

  /** Shows the folded formula instead of the text, or the text again (M). Returns whether it is folded. */
  toggleFormula(): boolean {
    if (!this.folded) return false;
    this.formulaOpen = !this.formulaOpen;
    this.showFold();
    this.scale = this.fitBetween(FLOOR, 1);
    return true;
  }

  /** Whether the column's content fits its box now. */
  fits(): boolean {
    const b = this.parts.box;
    return b.scrollHeight <= b.clientHeight + 1 && b.scrollWidth <= b.clientWidth + 1;
  }

  dispose(): void {
    this.observer.disconnect();
    cancelAnimationFrame(this.frame);
    this.parts.box.style.removeProperty('--fit');
    this.parts.root.classList.remove('lv-fold-formula', 'lv-formula-open');
  }

  /** Content or box changed size: a new box refits; new content only shrinks the type if it must. */
  private later(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      if (this.sizeOf(this.parts.box) !== this.boxSize) this.refit();
      else if (!this.fitsAt(this.scale)) this.fitOrFold(this.scale);
    });
  }

  /** The largest factor up to `hi` that fits; when even the floor does not, the formula folds and the text fits alone. */
  private fitOrFold(hi: number): void {
    this.scale = this.fitBetween(FLOOR, hi);
    if (this.fits() || this.folded || !this.formulaShown()) return;
    this.folded = true;
    this.showFold();
    this.scale = this.fitBetween(FLOOR, 1);
  }

  /** The largest factor in [lo, hi] at which the column fits (lo when none does), applied. */
  private fitBetween(lo: number, hi: number): number {
    if (this.fitsAt(hi)) return hi;
    if (!this.fitsAt(lo)) return lo;
    for (let i = 0; i < BISECTIONS; i++) {
      const mid = (lo + hi) / 2;
      if (this.fitsAt(mid)) lo = mid;
      else hi = mid;
    }
    this.fitsAt(lo);
    return lo;
  }

  /** Applies factor `s` (and scales wide items to the column) and says whether the column then fits. */
  private fitsAt(s: number): boolean {
    const box = this.parts.box;
    box.style.setProperty('--fit', s.toFixed(4));
    const wide = Array.from(box.querySelectorAll<HTMLElement>(WIDE));
    for (const w of wide) w.style.removeProperty('font-size');
    // Read every width first, then write: one layout for all of them.
    const ratios = wide.map((w) => (w.scrollWidth > w.clientWidth + 1 ? w.clientWidth / w.scrollWidth : 1));
    wide.forEach((w, i) => {
      if (ratios[i] < 1) w.style.fontSize = `${Math.max(WIDE_FLOOR, ratios[i] * 0.98).toFixed(3)}em`;
    });
    return this.fits();
  }

  private formulaShown(): boolean {
    const f = this.parts.formulaBox;
    return !f.hidden && f.querySelector('.formula')?.childElementCount !== 0;
  }

  private showFold(): void {
    const { root, toggle } = this.parts;
    root.classList.toggle('lv-fold-formula', this.folded);
    root.classList.toggle('lv-formula-open', this.folded && this.formulaOpen);
    toggle.hidden = !this.folded;
    toggle.textContent = this.formulaOpen ? t().lesson.backToText : t().lesson.showFormula;
    toggle.setAttribute('aria-expanded', String(this.formulaOpen));
  }

  private sizeOf(e: HTMLElement): string {
    return `${e.clientWidth}x${e.clientHeight}`;
  }
}
