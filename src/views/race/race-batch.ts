/**
 * The race view's batch section: every contestant solved over many random reachable
 * targets in the analysis worker, with progress and cancel, then one card per method with
 * its success rate and iteration histogram. The view's root carries
 * data-batch = running | done | cancelled | error.
 */
import type { Problem } from '../../solvers/problem';
import type { RaceContestant } from '../../analysis/race';
import type { BatchResult, BatchSolverStats } from '../../analysis/batch';
import { AnalysisCancelled, type AnalysisClient } from '../../ui/analysis-client';
import { methodColors, methodLabels, methodShort } from '../../explain/method-colors';
import { el } from '../../ui/el';
import { drawHistogram } from './histogram';
import { labelled } from './race-controls';
import { t } from '../../i18n';
import type { SolveStatus } from '../../trace/trace';

export interface RaceBatchSource {
  /** The element whose data-batch tells the batch's state. */
  readonly root: HTMLElement;
  /** Number of random targets shown at first. */
  readonly count: number;
  problem(): Problem;
  theta0(): Float64Array;
  contestants(): readonly RaceContestant[];
  /** The client to run the batch in, made on first use if the view has none. */
  client(): AnalysisClient;
  /** The number of targets was edited (to put it in the URL). */
  onCount?(): void;
}

export interface RaceBatch {
  readonly element: HTMLElement;
  /** The number of targets in the field, or the first one while the field holds no valid number. */
  readonly count: number;
  /** Stops a running batch. */
  abort(): void;
}

export function mountRaceBatch(source: RaceBatchSource): RaceBatch {
  const { root } = source;
  const batchBox = el('section', 'race-batch');
  const batchHead = el('div', 'race-batch-bar');
  const countInput = el('input');
  countInput.type = 'number';
  countInput.min = '1';
  countInput.max = '100000';
  countInput.value = String(source.count);
  const w = t().race;
  countInput.setAttribute('aria-label', w.targetsCount);
  const runBatch = el('button', 'race-batch-run', w.runBatch);
  const cancelBatch = el('button', 'race-batch-cancel', w.cancel);
  cancelBatch.disabled = true;
  const progress = el('progress');
  progress.max = 1;
  progress.value = 0;
  const batchStatus = el('span', 'race-batch-status', '');
  batchHead.append(
    el('strong', undefined, w.batch),
    labelled(w.randomTargets, countInput),
    runBatch,
    cancelBatch,
    progress,
    batchStatus,
  );
  const batchResults = el('div', 'race-batch-results');
  batchBox.append(batchHead, batchResults);

  let batchAbort: AbortController | null = null;
  let lastProgress = 0;
  runBatch.addEventListener('click', () => {
    const count = Math.round(Number(countInput.value));
    if (!validCount(count)) {
      batchStatus.textContent = w.badCount;
      return;
    }
    batchAbort?.abort();
    const ctrl = new AbortController();
    batchAbort = ctrl;
    const client = source.client();
    runBatch.disabled = true;
    cancelBatch.disabled = false;
    progress.value = 0;
    batchStatus.textContent = w.running;
    root.dataset.batch = 'running';
    client
      .batch(
        source.problem(),
        source.contestants().map((c) => ({ kind: c.kind, options: c.options })),
        { count, seed: 1, theta0: source.theta0() },
        {
          signal: ctrl.signal,
          onProgress: (d, t) => {
            // At most ~8 updates a second: the numbers stay readable and the page does no needless layout.
            const now = performance.now();
            if (now - lastProgress < 120 && d < t) return;
            lastProgress = now;
            progress.value = d / t;
            batchStatus.textContent = w.solves(String(d), String(t));
          },
        },
      )
      .then(
        ({ result, ms }) => {
          batchStatus.textContent = w.batchDone(
            String(result.count),
            String(result.solvers.length),
            (ms / 1000).toFixed(2),
          );
          root.dataset.batch = 'done';
          showBatch(result);
        },
        (e: unknown) => {
          root.dataset.batch = e instanceof AnalysisCancelled ? 'cancelled' : 'error';
          batchStatus.textContent =
            e instanceof AnalysisCancelled ? w.cancelled : e instanceof Error ? e.message : String(e);
        },
      )
      .finally(() => {
        if (batchAbort === ctrl) {
          runBatch.disabled = false;
          cancelBatch.disabled = true;
          batchAbort = null;
        }
      });
  });
  cancelBatch.addEventListener('click', () => batchAbort?.abort());

  function showBatch(result: BatchResult) {
    batchResults.replaceChildren(...result.solvers.map(batchCard));
  }

  countInput.addEventListener('change', () => source.onCount?.());
  return {
    element: batchBox,
    get count() {
      const n = Number(countInput.value);
      return validCount(n) ? n : source.count;
    },
    abort: () => batchAbort?.abort(),
  };
}

/** A number of random targets the batch takes: a whole number from 1 to 100000. */
export const validCount = (n: number): boolean => Number.isInteger(n) && n >= 1 && n <= 100_000;

/** One method's card: its success rate as a bar and in words, and its histogram of iterations. */
function batchCard(s: BatchSolverStats): HTMLDivElement {
  const card = el('div', 'race-batch-card');
  card.dataset.method = s.kind;
  const h = el('h4');
  const sw = el('span', 'swatch');
  sw.style.background = methodColors[s.kind];
  h.append(sw, methodShort[s.kind]);
  const pct = (100 * s.successRate).toFixed(1);
  const bar = el('div', 'race-success');
  const fill = el('div', 'race-success-fill');
  fill.style.width = `${pct}%`;
  fill.style.background = methodColors[s.kind];
  bar.append(fill);
  const w = t();
  const fails = (Object.entries(s.statusCounts) as [SolveStatus, number][])
    .filter(([k, v]) => k !== 'converged' && v > 0)
    .map(([k, v]) => w.race.failCount(w.analysis.statuses[k], String(v)))
    .join(w.analysis.listSeparator);
  const text = el('p', undefined, w.race.card(pct, s.meanIterations.toFixed(1), fails));
  const canvas = el('canvas', 'race-histogram');
  canvas.setAttribute('aria-label', w.race.histogram(methodLabels[s.kind]));
  card.append(h, bar, text, canvas);
  requestAnimationFrame(() => drawHistogram(canvas, s.histogram, methodColors[s.kind]));
  return card;
}
