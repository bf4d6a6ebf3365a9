/** The explanations' words in English: the formula panel's captions and hints, live values that are words. */
import { analysis } from './analysis';
import { explainTex } from './explain-tex';

const s = (n: string) => (n === '1' ? '' : 's');

export const explain = {
  /** Words inside the formula panels' TeX. */
  tex: explainTex,
  rendererFailed: (message: string) => `The formula renderer could not load: ${message}`,
  /** A solver's reason for ending, as the solver wrote it (it is shared with the CLI). */
  reason: (text: string) => text,
  yes: 'yes',
  no: 'no',
  /** A solve's status by SolveStatus (the value stays in links and the CLI). */
  status: analysis.statuses as Readonly<Record<string, string>>,
  /** The methods' names by SolverKind, in menus, titles and live values. */
  methods: analysis.methods as Readonly<Record<string, string>>,
  /** The same in a sentence ("the gradient descent solve"). */
  methodsInText: {
    'two-joint': 'two-joint',
    ccd: 'CCD',
    gd: 'gradient descent',
    gn: 'Gauss–Newton',
    lm: 'Levenberg–Marquardt',
  } as Readonly<Record<string, string>>,
  /** What a finer-than-iteration event is called, by SolverKind. */
  eventNames: {
    ccd: 'joint',
    lm: 'trial',
    gd: 'evaluation',
    gn: 'evaluation',
    'two-joint': 'phase',
  } as Readonly<Record<string, string>>,
  event: 'event',
  /** The lessons' joint names in running words; any other name (a BVH file's) is shown as it is. */
  joints: {} as Readonly<Record<string, string>>,
  /**
   * Live values that are words ({{ status }}, {{ ranking[0] }}, {{ name }}), by value: English shows
   * them as the trace holds them.
   */
  liveWords: {} as Readonly<Record<string, string>>,
  /** "joint3" of a chain built without names. */
  numberedJoint: (n: string) => `joint${n}`,
  startPose: 'start pose θ₀',
  end: 'end',
  joint: (j: string) => `joint ${j}`,
  trial: (accepted: boolean) => `trial ${accepted ? 'accepted' : 'rejected'}`,
  lineSearch: (alpha: string) => `line search α = ${alpha}`,
  phase: (phase: string) => `phase: ${phase}`,
  /** The two-joint solver's phases (TwoJointPhase), as rows and labels name them. */
  phases: { align: 'align', bend: 'bend', twist: 'twist' } as Readonly<Record<string, string>>,
  /** CCD's order, as its explanation names it. */
  orders: { 'leaf-to-root': 'leaf-to-root', 'root-to-leaf': 'root-to-leaf' } as Readonly<Record<string, string>>,
  /** An event without a label of its own, by its type. */
  eventTypes: { 'gd-iteration': 'gd iteration', 'gn-iteration': 'gn iteration' } as Readonly<Record<string, string>>,
  iterations: (n: string) => `${n} iteration${s(n)}`,
  startExplain: (method: string, event: string) =>
    `The start pose θ₀. The ${method} solve begins here; step forward (→) to see its first ${event}.`,
  startRow: 'Start pose θ₀',
  endExplain: (status: string, reason: string, iterations: string) =>
    `The solve ended: ${status}${reason ? ` (${reason})` : ''}, after ${iterations}.`,
  endRow: (status: string, iterations: string) => `Result: ${status} after ${iterations}`,
  ccdExplain: (order: string, joint: string) =>
    `CCD turns one joint at a time (${order}): joint ${joint} rotates about its axis a so that the vector to the ` +
    'effector e points at the vector to the target t.',
  ccdRow: (iteration: string, joint: string, clamped: boolean) =>
    `Iteration ${iteration}, joint ${joint}${clamped ? ' (clamped at its limit)' : ''}`,
  twoJointRow: (phase: string, joint: string) => `Two-joint IK, phase ${phase}: joint ${joint}`,
  twoJointBend:
    'Step 1: bend the middle joint so that the distance from the base to the effector equals the distance to ' +
    'the target (the law of cosines).',
  twoJointAlign: 'Step 2: turn the base joint so that the line from the base to the effector points at the target.',
  twoJointTwist:
    'Step 3: twist about the base-to-target line to place the elbow toward the pole; the effector does not move.',
  lineSearchExplain:
    'Line search: try the step length α along −g, and keep it only if F falls enough (the Armijo condition); ' +
    'otherwise shrink α and try again.',
  lineSearchRow: (iteration: string, evaluation: string, accepted: boolean) =>
    `Iteration ${iteration}, evaluation ${evaluation}: ${accepted ? 'accepted' : 'rejected'}`,
  iterationRow: (iteration: string, label: string) => `Iteration ${iteration}: ${label}`,
  gdExplain:
    'Gradient descent steps against the gradient g = Jᵀr of F = ½‖r‖², scaled by α: cheap, but slow and ' +
    'zig-zagging in narrow valleys.',
  gnRightExplain:
    'Gauss–Newton with more DOFs than residuals: the right pseudoinverse gives the smallest step that zeroes the ' +
    'linearised residual. Near a singular J it blows up.',
  gnLeftExplain:
    'Gauss–Newton solves the linearised problem exactly with the left pseudoinverse. Near a singular J the step ' +
    'blows up.',
  lmExplain:
    'Levenberg–Marquardt damps the Gauss–Newton step by λ. A trial is accepted when the gain ratio ρ (actual over ' +
    'predicted decrease of F) is large enough; λ then shrinks, otherwise it grows and the trial is repeated.',
  conditioningRow: 'Conditioning of J at the pose shown',
  jZero: 'J is zero here: no joint moves the effector.',
  jLostRank:
    'J has lost rank: the effector cannot move along the ellipsoid’s flat axis at all, so (JᵀJ)⁻¹ does not ' +
    'exist. Gauss–Newton’s step is undefined here; LM’s λ keeps it finite.',
  nearlySingular: (step: string) =>
    'Nearly singular (the arm is close to stretched or folded): a residual along the ellipsoid’s short axis ' +
    `needs a joint step 1/σ_min ≈ ${step} rad per metre. Gauss–Newton takes it and overshoots; LM’s damping λ caps it.`,
  wellConditioned: (gnSafe: boolean) =>
    'Well conditioned: the effector moves about equally easily in every direction' +
    `${gnSafe ? ', so the Gauss–Newton step is safe here' : ''}.`,
  fkJointRow: (i: string, name: string, parent: string | null, parentName: string) =>
    `Joint ${i} (${name})${parent !== null ? `, parent ${parent} (${parentName})` : ', the root'}`,
  sliderChanged: (dof: string, i: string) =>
    `The slider changed ${dof}: only R_${i} changed, and with it Q and p of this joint and all below it.`,
  pickJoint: 'Move a slider (or click a row of the table) to pick a joint.',
  ballJointRow: (name: string, product: string) => `Ball joint ${name}: R = ${product}, its axes in the world`,
  trustRegionRow: (iteration: string, accepted: boolean) =>
    `Iteration ${iteration}: trial ${accepted ? 'accepted' : 'rejected'} (trust-region form)`,
  newtonRow: "Newton's method on F(θ) = ½‖r‖², at the pose shown",
  newtonMin1: 'Here ∇²F > 0: Newton’s model has a minimum.',
  newtonNoMin1: 'Here ∇²F ≤ 0: Newton’s model has no minimum.',
  newtonLarge: 'JᵀJ is positive semi-definite for every pose; ∇²F need not be.',
  newtonIndefinite: (det: string) =>
    `Here ∇²F is indefinite (det = ${det} < 0): Newton’s model has a saddle, not a minimum, ` +
    'while JᵀJ is positive semi-definite at every pose.',
  newtonDefinite: 'Here ∇²F is positive definite: Newton’s model has a minimum, as does JᵀJ’s.',
  newtonNotDefinite: (det: string) =>
    `Here ∇²F is not positive definite (det = ${det}): Newton’s model has no minimum.`,
  gaussNewtonDrops: (error: string) =>
    'Gauss–Newton drops Σ r_k ∇²r_k: it needs no second derivatives, JᵀJ is never indefinite, and the ' +
    `dropped term shrinks with the residual (‖r‖ = ${error} here) and vanishes at an exact solution.`,
};
