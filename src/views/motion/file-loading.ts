/**
 * Opening motions: a File (picker or drop), a URL, or a built-in clip. Files go
 * through the BVH client (a Web Worker for big ones) with progress in the status
 * strip; a newer load makes an older one's result stale, and a failure leaves the
 * loaded motion as it is.
 */
import { builtInMotion, type BuiltInId } from '../../motion/builtins';
import type { LoadFailure } from '../../motion/bvh-load';
import type { Motion } from '../../motion/motion';
import type { BvhClient, LoadResult } from './bvh-client';
import type { LoadStatus } from './load-status';
import { t } from '../../i18n';

export interface LoadTarget {
  /** Shows a newly loaded motion. */
  show(motion: Motion): void;
  /** The name of the motion loaded now, or null before the first. */
  currentName(): string | null;
  onError?(message: string, failure: LoadFailure): void;
  /** A motion opened (any error shown before is gone). */
  onLoad?(name: string): void;
}

export class FileLoading {
  private token = 0;

  constructor(
    private readonly client: BvhClient,
    private readonly status: LoadStatus,
    private readonly target: LoadTarget,
  ) {}

  openBuiltIn(id: BuiltInId): void {
    this.token++;
    const { motion } = builtInMotion(id);
    this.target.show(motion);
    this.opened(motion.name);
  }

  openFile(file: File): Promise<boolean> {
    const onProgress = (ph: string, l: number, t: number) => this.status.showProgress(file.name, ph, l, t);
    return this.finish(file.name, this.client.openFile(file, { onProgress }));
  }

  openUrl(url: string): Promise<boolean> {
    const onProgress = (ph: string, l: number, t: number) => this.status.showProgress(url, ph, l, t);
    return this.finish(url, this.client.openUrl(url, { onProgress }));
  }

  /** Makes any load still running stale (the view is going away). */
  cancel(): void {
    this.token++;
  }

  /** Opens a .bvh file dropped anywhere on `area`. */
  acceptDrops(area: HTMLElement): void {
    const over = (e: DragEvent) => {
      if (!e.dataTransfer?.types.includes('Files')) return;
      e.preventDefault();
      area.classList.add('dropping');
    };
    const drop = (e: DragEvent) => {
      area.classList.remove('dropping');
      const f = e.dataTransfer?.files?.[0];
      if (!f) return;
      e.preventDefault();
      void this.openFile(f);
    };
    area.addEventListener('dragover', over);
    area.addEventListener('dragleave', () => area.classList.remove('dropping'));
    area.addEventListener('drop', drop);
  }

  private async finish(what: string, pending: Promise<LoadResult>): Promise<boolean> {
    const token = ++this.token;
    this.status.showProgress(what, 'reading', 0, 0);
    const result = await pending;
    // A newer load (or a built-in) started meanwhile: this result is stale.
    if (token !== this.token) return false;
    if (!result.ok) {
      const text = this.status.showError(result.failure, this.target.currentName());
      this.target.onError?.(t().motion.load.toast(text), result.failure);
      return false;
    }
    // Measured so that the load's main-thread cost can be read from the performance timeline.
    const t0 = performance.now();
    this.target.show(result.motion);
    performance.measure('kinelab:motion-show', { start: t0, end: performance.now() });
    this.opened(result.motion.name);
    return true;
  }

  /** A motion is on screen: the progress ends and an older file's error no longer applies. */
  private opened(name: string): void {
    this.status.clearError();
    this.target.onLoad?.(name);
  }
}
