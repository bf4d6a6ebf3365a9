/**
 * The status strip under the toolbar: a progress bar while a file is read and
 * parsed, and the error of a file that failed ("name:line:column: message", with
 * the motion still loaded and a Dismiss button). Hidden when there is nothing to say.
 */
import { describeFailure, type LoadFailure } from '../../motion/bvh-load';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import { motionDisplayName } from './display-name';

export class LoadStatus {
  readonly element = el('div', 'motion-status');
  private readonly progress = el('progress', 'motion-progress');
  private readonly progressText = el('span', 'motion-progress-text');
  private readonly errorBox = el('div', 'motion-error');
  /** The error shown, or '' (for the probe). */
  errorText = '';

  constructor() {
    this.element.append(this.progress, this.progressText, this.errorBox);
    this.element.hidden = true;
    this.errorBox.setAttribute('role', 'alert');
  }

  showProgress(what: string, phase: string, loaded: number, total: number): void {
    this.element.hidden = false;
    this.progress.hidden = false;
    if (phase === 'parsing' || total <= 0) this.progress.removeAttribute('value');
    else {
      this.progress.max = total;
      this.progress.value = loaded;
    }
    const mb = (b: number) => (b / 1048576).toFixed(1);
    const w = t().motion.load;
    this.progressText.textContent =
      phase === 'parsing' ? w.parsing(what) : total > 0 ? w.reading(what, mb(loaded), mb(total)) : w.opening(what);
  }

  /** Ends the progress; an error stays until dismissed or a motion opens (clearError). */
  clear(): void {
    this.progress.hidden = true;
    this.progressText.textContent = '';
    if (!this.errorText) this.element.hidden = true;
  }

  /**
   * Shows the failure ("name:line:column: message", as the file's reader gives it, under a line in
   * the page's language); `kept` names the motion still loaded, if any. Returns the error's text.
   */
  showError(f: LoadFailure, kept: string | null): string {
    const w = t().motion.load;
    const text = describeFailure(f);
    this.errorText = text;
    this.progress.hidden = true;
    this.progressText.textContent = '';
    this.element.hidden = false;
    this.errorBox.innerHTML = '';
    const lead = el('p', 'motion-error-lead', w.failed);
    const pre = el('pre', 'motion-error-text', text);
    const keep = el('p', '', kept !== null ? w.stillLoaded(motionDisplayName(kept)) : '');
    const close = el('button', '', w.dismiss);
    close.type = 'button';
    close.onclick = () => this.clearError();
    this.errorBox.append(lead, pre, keep, close);
    return text;
  }

  /** Takes the error away (dismissed, or a motion opened since). */
  clearError(): void {
    this.errorText = '';
    this.errorBox.innerHTML = '';
    this.clear();
  }
}
