/** The playground's "Jacobians" folder: J three ways (geometric, FD, AD) and the null space. */
export const playgroundJacobians = {
  folder: 'Jacobians',
  compareToggle: 'compare J three ways',
  nullToggle: 'null space',
  /** The null-space menu's labels by objective. */
  objectives: { off: 'off', rest: 'rest pose θ = 0', limits: 'joint-limit distance' },
  compareLabel: 'The three Jacobians compared',
  compareIntro:
    'J at the pose on screen three ways: geometric a × (x − p), finite differences of f(θ) with step h, and ' +
    'forward-mode autodiff (dual numbers). AD agrees with the geometric J to rounding; FD only to its error.',
  fdStep: 'FD step h ',
  fdStepSlider: 'FD step h (log scale)',
  fdModes: { central: 'central (h²)', forward: 'forward (h)' },
  fdDifference: 'FD difference',
  /** The table's column titles (the headers are symbols and stay). */
  columns: {
    entry: 'J row and column',
    geometric: 'geometric J: a × (x − p)',
    fd: 'finite differences with step h',
    ad: 'autodiff (dual numbers)',
    geomMinusFd: 'geometric − FD',
    geomMinusAd: 'geometric − AD',
  },
  entry: 'entry',
  tableBox: 'J entries, scrollable',
  heading: 'J three ways',
  noPose: 'No pose to differentiate while the target is dragged.',
  planarRows: ' · z rows not shown (0 in all three: a planar chain)',
  /** FD's two modes by their link word, as the slope line names them. */
  fdNames: { central: 'central', forward: 'forward' },
  slopes: (mode: string, trunc: string, best: string, round: string) =>
    `${mode}: error ∝ h^${trunc} above the best step h* ≈ ${best} (truncation), ∝ h^${round} below it (round-off ε/h).`,
  plotLabel: (central: string, forward: string, h: string) =>
    `FD error against h, log-log: central best at h = ${central}, forward at ${forward}; current h = ${h}`,
  plotStep: 'step h',
  plotCentral: 'central',
  plotForward: 'forward',
  plotThis: 'this h',
  /** The null space. */
  nullLabel: 'Null space',
  objectiveMenu: 'Secondary objective',
  nullSlider: 'Move along the null space',
  objective: 'objective ',
  moveAlong: 'move along (I − J⁺J)∇h ',
  objectiveText: {
    rest: 'stay near the rest pose: h(θ) = ½‖θ‖²',
    limits: 'keep away from joint limits: h(θ) = 1/(2n) Σ ((θ − c)/range)²',
  },
  nullNoPose: 'No pose while the target is dragged.',
  noNullSpace: (n: string, task: string) =>
    `No null space: ${n} joints for a ${task}-row task, J has rank ${n} and J⁺J = I, so (I − J⁺J) = 0. ` +
    'Every joint motion moves the hand.',
  flat: (nullity: string) => `dim null(J) = ${nullity}, but this chain has no joint limits: h is 0 everywhere.`,
  nullSteps: (nullity: string, objective: string) =>
    `dim null(J) = n − rank J = ${nullity}. Each step Δθ = −α(I − J⁺J)∇h, then θ ← θ + J⁺(x̃ − f(θ)) ` +
    `puts the hand back; J is re-linearised every step. Objective: ${objective}.`,
  nullReadout: (k: string, steps: string, h: string, h0: string, drift: string, worst: string) =>
    `step ${k} of ${steps}: h = ${h} (from ${h0}); hand drift ‖f(θ) − x̃‖ = ${drift} m (worst so far ${worst} m)`,
};
