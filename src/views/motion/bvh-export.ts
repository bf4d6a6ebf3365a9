/**
 * Export of the edited motion: as BVH text (for the handle and tests), and as a .bvh
 * download. A long clip is written in the BVH worker (bvh-client.ts), so the page
 * keeps answering while 100 MB of text is made; the button says so meanwhile.
 */
import { writeBvh } from '../../bvh/write';
import { clipFromMotion } from '../../motion/bvh-motion';
import type { LoadFailure } from '../../motion/bvh-load';
import { t } from '../../i18n';
import { el } from '../../ui/el';
import type { BvhClient } from './bvh-client';
import type { ClipDocument } from './clip-document';
import { messageOf } from './fields';

export class BvhExport {
  /** Downloads started (for tests). */
  exported = 0;

  constructor(
    private readonly doc: ClipDocument,
    private readonly client: BvhClient,
    private readonly button: HTMLButtonElement,
    private readonly onError?: (message: string, failure: LoadFailure) => void,
  ) {}

  text(): string {
    return writeBvh(clipFromMotion(this.doc.motion));
  }

  /** The download's name: the motion's, in file-name characters, "-edited" once edited. */
  fileName(): string {
    const base =
      this.doc.motion.name
        .replace(/\.bvh$/i, '')
        .replace(/\s*\(built in\)$/i, '')
        .replace(/[^\w.-]+/g, '-')
        .toLowerCase() || 'motion';
    return `${base}${this.doc.canUndo ? '-edited' : ''}.bvh`;
  }

  async download(): Promise<void> {
    const button = this.button;
    if (button.disabled) return;
    const motion = this.doc.motion;
    const name = this.fileName();
    const label = button.textContent;
    button.disabled = true;
    button.textContent = t().motion.toolbar.exporting;
    let blob: Blob;
    try {
      blob = await this.client.writeFile(clipFromMotion(motion));
    } catch (err) {
      const message = t().motion.toolbar.exportFailed(messageOf(err));
      this.onError?.(message, { name: motion.name, message });
      return;
    } finally {
      button.disabled = false;
      button.textContent = label;
    }
    this.exported++;
    const url = URL.createObjectURL(blob);
    const a = el('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }
}
