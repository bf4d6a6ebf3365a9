/** What the screen reader hears, in English: each position of the trace in one spoken line. */
export const a11y = {
  noTrace: 'no trace',
  start: 'start',
  endOfSolve: 'end of the solve',
  /** A joint by its index (CCD's). */
  joint: (index: string) => `joint ${index}`,
  /** A joint by its name (FK's). */
  jointNamed: (name: string) => `joint ${name}`,
  iteration: (n: string) => `iteration ${n}`,
  angle: (deg: string) => `angle ${deg}°`,
  error: (e: string) => `error ${e}`,
  accepted: 'step accepted',
  rejected: 'step rejected',
  position: (p: string) => `position ${p}`,
  /** "iteration 3: error 0.021, λ 0.01 (event 7 of 20)". */
  line: (head: string, bits: readonly string[], index: string, last: string) =>
    `${head}${bits.length ? `: ${bits.join(', ')}` : ''} (event ${index} of ${last})`,
};
