/**
 * The plots under a lesson's figure: the trace plots of a solve (the error, LM's λ and
 * ρ, and its trust radius μ beside ‖DΔθ‖ when the step lists them) or, for a race, every
 * method's error on one log chart against the shared axis. A click on a plot asks for
 * the stop nearest to it. Every curve grows with the cursor, on axes fixed by the whole
 * trace: a step shows only what has happened up to it.
 */
import type { RaceAxisSpec, StepRun } from '../../lessons';
import type { LessonLink } from '../../ui/lesson-catalog/link';
import { plotX, TracePlots } from '../../ui/plots';
import { RacePlot } from '../../ui/race/race-plot';
import { methodColors, methodShort } from '../../explain/method-colors';
import { raceSeries } from '../../analysis/race';
import { el } from '../../ui/el';
import { nearestStop, solveSeries } from '../../ui/plot-series';
import { raceMeasureNames } from '../../explain/race-measures';
import { exposeView, withdrawView } from '../../ui/test-hooks';
import { t } from '../../i18n';

export class LessonPlots {
  private readonly plots: TracePlots;
  /** The race plot and its title (made on first use). */
  private racePlot: RacePlot | null = null;
  private raceTitle: HTMLElement | null = null;
  private run: StepRun | null = null;
  /** The plots' x of each event of the solve shown (plotX). */
  private xs: number[] = [];

  constructor(
    private readonly plotsEl: HTMLElement,
    private readonly racePlotEl: HTMLElement,
    private readonly link: Pick<LessonLink, 'mode' | 'figure'>,
    /** A click on a plot at x: `stopAt` gives the stop (an index into `stops`) nearest to it. */
    private readonly onPick: (stopAt: (stops: ArrayLike<number>) => number) => void,
  ) {
    this.plots = new TracePlots(plotsEl, (x) => this.onPick((stops) => nearestStop(stops, (i) => this.xs[i], x)), {
      reveal: true,
    });
    exposeView('lessonPlots', this.plots);
  }

  /**
   * Which plots a step shows (`wanted`: its view.plots) for its run; none for a step that cannot run.
   * `raceAxis`: how a race's shared axis is drawn (view.raceAxis).
   */
  update(wanted: readonly string[], run: StepRun | null, raceAxis?: RaceAxisSpec): void {
    this.run = run;
    if (!run) {
      this.plotsEl.hidden = true;
      this.racePlotEl.hidden = true;
      return;
    }
    const solve = run.trace.solve;
    const embed = this.link.mode === 'embed';
    // An embed of the plots shows at least the error curve, whatever the step lists.
    if (embed && this.link.figure === 'plots' && wanted.length === 0) wanted = ['error'];
    const show = wanted.length > 0 && !!solve && (!embed || this.link.figure === 'plots');
    this.plotsEl.hidden = !show;
    this.updateRace(wanted, run, raceAxis);
    if (!show || !solve) return;
    const trials = wanted.some((p) => p === 'lambda' || p === 'rho');
    const mu = wanted.includes('mu') && solve.events.some((e) => e.type === 'lm-trial');
    const error = wanted.includes('error') || (!trials && !mu);
    this.plots.trialHost.parentElement!.hidden = !trials;
    this.plots.muHost.parentElement!.hidden = !mu;
    this.plots.errorHost.parentElement!.hidden = !error;
    const boxes = Number(trials) + Number(mu) + Number(error);
    this.plotsEl.classList.toggle('one', boxes === 1);
    // Three plots side by side (the stylesheet lays out one or two).
    this.plotsEl.style.gridTemplateColumns = boxes === 3 ? 'repeat(3, minmax(0, 1fr))' : '';
    this.xs = plotX(solve.events);
    this.plots.setData(solveSeries(solve.events, this.xs));
  }

  /** Moves the plots' cursor line to event `cursor`. */
  setCursor(cursor: number): void {
    const trace = this.run?.trace;
    if (!trace) return;
    if (trace.solve) this.plots.setCursor(this.xs[cursor] ?? 0);
    if (trace.kind === 'race' && !this.racePlotEl.hidden) this.racePlot?.setCursor(trace.events[cursor]?.x ?? 0);
  }

  /** A race's error curves (event x of a race trace is position x on the shared axis). */
  private updateRace(wanted: readonly string[], run: StepRun, axis: RaceAxisSpec = { scale: 'linear' }): void {
    const trace = run.trace;
    const here = this.link.mode !== 'embed' || this.link.figure === 'plots';
    const show = trace.kind === 'race' && wanted.includes('error') && here;
    this.racePlotEl.hidden = !show;
    if (!show || trace.kind !== 'race') return;
    if (!this.racePlot || !this.raceTitle) {
      const wrap = el('div', 'plot');
      this.raceTitle = el('h3');
      const host = el('div');
      wrap.append(this.raceTitle, host);
      this.racePlotEl.append(wrap);
      this.racePlot = new RacePlot(host, (x) => this.onPick((stops) => nearestStop(stops, (i) => this.raceX(i), x)));
      exposeView('lessonRacePlot', this.racePlot);
    }
    const race = trace.race;
    const align = trace.summary.align;
    const measure = t().lesson.measureNames[align] ?? raceMeasureNames[align];
    this.raceTitle.textContent = t().lesson.raceTitle(measure);
    const colours = race.entries.map((e) => methodColors[e.kind]);
    this.racePlot.setData(
      raceSeries(race, align),
      colours,
      race.entries.map((e) => methodShort[e.kind]),
      measure,
      { ...axis, reveal: true },
    );
  }

  /** Position x on a race's shared axis of event i. */
  private raceX(i: number): number {
    const trace = this.run?.trace;
    return trace?.kind === 'race' ? (trace.events[i]?.x ?? 0) : 0;
  }

  dispose(): void {
    this.plots.dispose();
    withdrawView('lessonPlots', this.plots);
    this.racePlot?.dispose();
    withdrawView('lessonRacePlot', this.racePlot);
  }
}
