/** The race view's words in English: its controls, table, plot and batch. */
export const race = {
  layout: 'Layout',
  layouts: { overlay: 'ghost poses in one view', split: 'side by side' },
  alignBy: 'Align by',
  showLabel: 'Show: ',
  alignByLabel: 'Align by: ',
  stepBack: 'Step back (←)',
  playPause: 'Play / pause (space)',
  stepForward: 'Step forward (→)',
  scrubber: 'Shared position of every method',
  /** "3 / 12 iterations": the shared position on the measure's axis. */
  position: (position: string, extent: string, measure: string) => `${position} / ${extent} ${measure}`,
  /** The table's column heads. */
  columns: {
    method: 'method',
    status: 'status',
    iterations: 'iterations',
    fEvals: 'f evals',
    jEvals: 'J evals',
    finalError: 'final error',
    errorHere: 'error here',
  },
  /** The plot's axes. */
  xAxis: (measure: string, log: boolean, clippedAt: string | null) =>
    `${measure}${log ? ' (log scale)' : ''}${clippedAt === null ? '' : `, clipped at ${clippedAt}`}`,
  yAxis: 'error ‖r‖ (log)',
  /** The batch of random targets. */
  targetsCount: 'Number of random targets',
  runBatch: 'Run batch',
  cancel: 'Cancel',
  batch: 'Batch: ',
  randomTargets: 'random reachable targets ',
  badCount: 'the number of targets must be between 1 and 100000',
  running: 'running…',
  solves: (done: string, total: string) => `${done} / ${total} solves`,
  batchDone: (targets: string, methods: string, seconds: string) =>
    `${targets} targets × ${methods} methods in ${seconds} s`,
  cancelled: 'cancelled',
  /** One method's card: "12.5 % converged · mean 8.3 iterations · stalled 3". */
  card: (pct: string, mean: string, fails: string) =>
    `${pct} % converged · mean ${mean} iterations${fails ? ` · ${fails}` : ''}`,
  failCount: (status: string, count: string) => `${status} ${count}`,
  histogram: (method: string) => `${method}: histogram of iterations to converge`,
  histogramAxis: (top: string) => `${top} iterations`,
  /** The race link's errors: the key, its value as typed, and what it takes. */
  badMethod: (methods: string, kind: string, kinds: string) =>
    `link: methods=${methods}: "${kind}" is not one of ${kinds}`,
  noMethod: 'link: methods= names no method; use some of ccd,gd,gn,lm',
  badMeasure: (measure: string, measures: string) => `link: measure=${measure} must be one of ${measures}`,
  badLayout: (layout: string) => `link: layout=${layout} must be overlay or split`,
  badPosition: (t: string) => `link: t=${t} must be a whole number ≥ 0 (a position on the align-by axis)`,
  badBatch: (b: string) => `link: batch=${b} must be a whole number of targets from 1 to 100000`,
};
