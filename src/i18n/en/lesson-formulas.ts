/** The lesson's formula panel in English: the captions and explanations over the formulas at the cursor. */
const s = (n: string) => (n === '1' ? '' : 's');

export const lessonFormulas = {
  rootToLeaf: 'Root to leaf: every joint from its parent',
  fkStartExplain:
    "The pose θ is given; forward kinematics computes every joint's orientation Q and position p from it, " +
    'starting at the root.',
  fkRoot: (j: string, name: string) => `Joint ${j}, ${name}: the root`,
  fkJoint: (j: string, name: string, k: string, parent: string) =>
    `Joint ${j}, ${name}; its parent is joint ${k}, ${parent}`,
  fkRootExplain: "The root's parent is the world: its orientation is its own rotation.",
  fkJointExplain:
    "The parent's orientation turns the bone into world axes; adding it to the parent's position places this " +
    'joint. Orientations compose parent on the left.',
  leafStart: (name: string) => `Leaf to root: the point x₀ in the frame of ${name}`,
  leafStartExplain:
    "Start with the point in its own joint's frame and move it up one frame per joint, towards the root.",
  leafStep: (j: string, name: string, into: string | null) =>
    `Joint ${j}, ${name}: into the frame of ${into ?? 'the world'}`,
  leafStepExplain:
    "Each step rotates the point by the joint's own rotation and adds the bone that leads to it: the point is " +
    "now in the parent's frame.",
  outsideReach: 'The target is outside the reach: unreachable.',
  insideHole: 'The target is inside the inner hole: unreachable.',
  inBand: 'The target is in the reachable band.',
  finiteDifferences: (mode: string, h: string) => `finite differences, ${mode}, h = ${h}`,
  autodiff: 'automatic differentiation',
  geometric: 'geometric',
  jacobianAt: (iteration: string, method: string) => `The Jacobian at the start of iteration ${iteration} (${method})`,
  geometricExplain:
    'Each column is how fast the effector moves per radian of one joint: for a hinge, the axis a crossed with ' +
    'the lever from the joint to the effector.',
  fdExplain: 'Finite differences: move one DOF by a small h, run FK again and divide the change of the effector by h.',
  adExplain: 'Automatic differentiation: FK run once on dual numbers gives each column exactly.',
  /** A race's shared axis counted in work: "after 3 iterations of work each", by the align measure. */
  raceAfter: (x: string, align: string) => {
    const unit = (
      { iteration: 'iteration', jacobian: 'Jacobian evaluation', function: 'function evaluation' } as Record<
        string,
        string
      >
    )[align];
    return `The race after ${x} ${unit ?? align}${s(x)} of work each`;
  },
  raceRanking: (ranking: string, align: string) => {
    const unit = (
      { iteration: 'iteration', jacobian: 'Jacobian evaluation', function: 'function evaluation' } as Record<
        string,
        string
      >
    )[align];
    return `Ranking: ${ranking} (the converged first, by ${unit ?? align}s to converge; the others by final error).`;
  },
  raceExplain:
    'Every method starts from the same pose on the same target; the cursor is the same amount of work for each.',
  batchStart: (count: string) => `A batch of ${count} random reachable targets`,
  batchAfter: (k: string, count: string) => `After ${k} of ${count} targets`,
  batchExplain:
    'Each method solves every target from the same start pose; the running success rate counts the converged ' +
    'solves so far.',
  clipExplain:
    'Each frame of the MOTION section is one pose θ: the character is drawn by forward kinematics of that row.',
  newtonExplain:
    "Newton's method minimises the quadratic model of F with its true Hessian; Gauss–Newton keeps only JᵀJ, " +
    'the part that needs first derivatives alone.',
  trustRegionExplain:
    'The trust-region form minimises the linear model inside the region ‖DΔθ‖ ≤ μ; its λ is the one whose ' +
    'damped step reaches the boundary. The gain ratio ρ then grows or shrinks μ.',
};
