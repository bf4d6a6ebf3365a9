/** The convergence basins view's words in English. */
export const basin = {
  cancel: 'Cancel',
  mapSolver: (map: string) => `Solver of map ${map}`,
  clickCell: 'Click a start pose to open it in the playground',
  /** A map's axis: the start value of a DOF, named by the skeleton. */
  axis: (dof: string) => `start ${dof}`,
  mapLabel: (method: string) => `${method}: iterations to converge from each start pose`,
  computing: 'computing…',
  /** "87.5 % converge · stalled 12 · 0.42 s" */
  done: (pct: string, fails: string, seconds: string) =>
    `${pct} % converge${fails ? ` · ${fails}` : ''} · ${seconds} s`,
  failCount: (status: string, count: string) => `${status} ${count}`,
  cancelled: 'cancelled',
  legendScale: (top: string) => `iterations to converge, log scale: 0 … ${top} (dark = fast)`,
  badSolver: (key: string, v: string) => `link: ${key}=${v} must be one of ccd, gd, gn, lm`,
  badRes: (res: string) => `link: res=${res} must be an integer in [2, 400]`,
  badMaxIterations: (v: string) => `link: maxIterations=${v} must be a positive integer`,
};
