/**
 * Words shared by the views that compare methods (playground, race, θ-space, basins):
 * the methods' names, how a solve ended, the race's measures, and the analysis links' errors.
 */
export const analysis = {
  /** Menu, legend and title names by solver kind. */
  methods: {
    'two-joint': 'Two-joint (analytic)',
    ccd: 'CCD',
    gd: 'Gradient descent',
    gn: 'Gauss–Newton',
    lm: 'Levenberg–Marquardt',
  },
  /** Short names for legends and plot series. */
  methodsShort: { ccd: 'CCD', gd: 'GD', gn: 'GN', lm: 'LM', 'two-joint': '2-joint' },
  /** How a solve ended (a trace's status), as tables, legends and status lines show it. */
  statuses: {
    running: 'running',
    converged: 'converged',
    stalled: 'stalled',
    diverged: 'diverged',
    'max-iterations': 'max-iterations',
    unreachable: 'unreachable',
  },
  /** Between the items of a short list ("stalled 3, diverged 1"). */
  listSeparator: ', ',
  /** What a race's shared axis counts. */
  measures: { iteration: 'iterations', jacobian: 'Jacobian evaluations', function: 'function evaluations' },
  notNumbers: (key: string, raw: string) => `link: ${key}=${raw} must be numbers separated by commas`,
  countNumbers: (key: string, raw: string, count: string, got: string) =>
    `link: ${key}=${raw} needs ${count} numbers, got ${got}`,
  workerError: (message: string) => `analysis worker: ${message}`,
  workerFailed: (message: string) => `analysis worker failed: ${message}`,
  workerNoStart: 'could not start',
};
