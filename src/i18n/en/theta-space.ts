/** The θ-space words in English: the #/theta-space page and the landscape panel it shares with the playground. */
export const thetaSpace = {
  /** The page. */
  title: (chain: string, method: string) => `θ-space of ${chain}: ${method}`,
  tracePosition: 'Trace position',
  solverMenu: 'Solver',
  formMenu: 'LM form',
  solverLabel: 'solver ',
  formLabel: 'form ',
  forms: { damped: 'damped (λ adapts)', 'trust-region': 'trust region ‖DΔθ‖ ≤ μ' },
  /** "event 3 / 12 · iteration 2 · trial accepted · error 1.2e-3 · converged" */
  where: (event: string, last: string, iteration: string, label: string, error: string, status: string) =>
    `event ${event} / ${last} · iteration ${iteration} · ${label} · error ${error} · ${status}`,
  ellipseRadii: 'ellipse radii (J Jᵀ)',
  trial: 'trial',
  accepted: 'accepted',
  rejected: 'rejected',
  badSolver: (kind: string, kinds: string) => `link: solver=${kind} must be one of ${kinds}`,
  badScaling: (scaling: string) => `link: scaling=${scaling} must be identity or marquardt`,
  badForm: (form: string) => `link: form=${form} must be damped or trust-region`,
  tooFewDofs: (chain: string, n: string) => `the chain "${chain}" has ${n} moving DOF; the θ-space view needs two`,
  badDofs: (dofs: string, moving: string) => `link: dofs=${dofs} must be two different moving DOF indices (${moving})`,
  /** The landscape panel. */
  horizontal: 'DOF along the horizontal axis',
  vertical: 'DOF along the vertical axis',
  landscape: 'θ-space landscape; click to start the solver from that pose',
  computing: 'computing the landscape…',
  computingPercent: (pct: string) => `computing the landscape… ${pct} %`,
  computed: (nx: string, ny: string, ms: string, min: string) => `${nx} × ${ny} in ${ms} ms · min F = ${min}`,
  /** The panel's legend (HTML around the swatches is the panel's). */
  legendF: (low: string, high: string) => `F(θ) = ½‖f(θ) − x̃‖², log scale, ${low} … ${high}; white lines: iso-levels`,
  legendIterates: (method: string) => `${method} iterates (ring: start)`,
  legendEllipse: 'ellipse ‖DΔθ‖ ≤ μ (Marquardt D)',
  legendCircle: 'circle ‖Δθ‖ ≤ μ (D = I)',
  legendTrust: (shape: string) => `trust region, ${shape}`,
  legendRejected: '× rejected trial (ρ too small)',
  legendClick: 'click: start from that pose',
};
