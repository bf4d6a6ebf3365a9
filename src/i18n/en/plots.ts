/** The trace plots' words in English; the symbols (‖r‖, λ, ρ, μ) are passed in, coloured, as HTML. */
export const plots = {
  errorTitle: (r: string) => `error ${r} per iteration (log scale)`,
  lmTitle: (lambda: string, rho: string) => `LM: ${lambda} (log) and ${rho} per trial`,
  muTitle: (mu: string, step: string) => `${mu} and ${step} per trial (log)`,
  iteration: 'iteration',
  onlyLm: 'Only Levenberg–Marquardt has trials with a damping λ and a gain ratio ρ.',
};
