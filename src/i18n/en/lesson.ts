/** The lesson area's words in English: the lesson page, its list, its status line, legend and predict panel. */
import { lessonFormulas } from './lesson-formulas';

const s = (n: string) => (n === '1' ? '' : 's');

export const lesson = {
  formulas: lessonFormulas,
  // ---- the list and the pages that are not a lesson ----
  heading: 'Lessons',
  lead:
    'The lecture as walkthroughs: each lesson steps through one topic with the formulas and their numbers. ' +
    '→ moves to the next step; P in a lesson opens the presenter window.',
  listLabel: 'Lessons',
  stepCount: (n: string) => `${n} step${s(n)}`,
  cannotReadShort: 'This lesson cannot be read.',
  andMore: (n: string) => ` (and ${n} more)`,
  moreFaults: (n: string) => `… and ${n} more`,
  thumbnailLabel: (title: string) => `${title}: the first step's figure`,
  noSuchLessonTitle: 'No such lesson · Kinelab',
  noLesson: (id: string) => `No lesson "${id}"`,
  theLessonsAre: (ids: string) => `The lessons are: ${ids}.`,
  cannotRead: (file: string) => `The lesson ${file} cannot be read`,
  fileTitle: (file: string) => `${file} · Kinelab`,
  presenterTitle: (title: string) => `Presenter: ${title} · Kinelab`,
  lessonTitle: (title: string) => `${title} · Kinelab`,
  otherLessonsWork: 'The other lessons still work:',
  allLessons: 'all lessons',
  home: 'home',
  linkProblem: (problem: string) => `Link: ${problem}`,
  // ---- the header ----
  stepMenu: 'Step',
  stepsNav: 'Steps',
  stepFallback: (n: string) => `Step ${n}`,
  stepWord: 'step',
  back: '← Back',
  backTitle: 'Previous step (← or PageUp)',
  next: 'Next →',
  nextTitle: 'Next step (→ or PageDown)',
  present: 'Present',
  leavePresent: 'Leave presenter mode',
  presentTitle: 'Presenter mode: large type for a projector (F fullscreen, P presenter window, B blank)',
  presenterWindow: 'Presenter window',
  presenterWindowTitle: 'Open the presenter window with the notes, the next step and a timer (P)',
  handout: 'Handout',
  handoutTitle: 'The whole lesson on one page to print: every step with its formula and a still',
  openInKinelab: 'Open in Kinelab ↗',
  // ---- the text column ----
  showFormula: 'Show the formula (M)',
  backToText: '← Back to the text (M)',
  formulaHeading: 'The formula at the cursor',
  keys:
    'Keys: → / ← next and previous step · Shift+→ / Shift+← step the trace' +
    ' · space play · Home / End · P presenter window · F fullscreen',
  // ---- the figures ----
  solverMenu: 'Solver for this step',
  stageLabel: '3D view of the step',
  thetaLabel: 'θ-space: the error landscape over two joint angles',
  plotsLabel: 'Plots of the trace',
  racePlotLabel: 'Error of every method',
  /** What a race's shared axis counts, by its align measure. */
  measureNames: {
    iteration: 'iterations',
    jacobian: 'Jacobian evaluations',
    function: 'function evaluations',
  } as Readonly<Record<string, string>>,
  raceTitle: (measure: string) => `error ‖r‖ of every method against ${measure} (log scale)`,
  thetaStartPose:
    "In a lesson the start pose is the step's own: open the θ-space view (#/theta-space) to start from anywhere.",
  notComputed: 'not computed yet',
  target: 'target x̃',
  // ---- a step ----
  noSuchStep: 'No such step',
  loadingMotion: 'loading the motion…',
  cannotRun: 'This step cannot be run: see the message beside it.',
  announceStep: (n: string, count: string, title: string, where: string) => `Step ${n} of ${count}: ${title}. ${where}`,
  stepBehindBroken: (ref: string) => `Step ${ref} cannot be shown: a step before it is broken.`,
  stepRange: (count: string, ids: string) => `1–${count}${ids ? ` or ${ids}` : ''}`,
  noStep: (ref: string, id: string, count: string, which: string) =>
    `No step "${ref}" in ${id}: it has ${count} steps (${which}).`,
  fileFaults: 'The lesson file has faults; steps after this one may be missing:',
  // ---- the status line over the figure ----
  status: {
    startPose: 'the start pose θ₀',
    poseAfter: (n: string) => `the pose after iteration ${n}`,
    jacobianAt: (where: string) => `Jacobian J at ${where}`,
    error: (e: string) => `error ${e}`,
    iteration: (n: string) => `iteration ${n}`,
    clip: 'BVH clip',
    race: (names: string) => `race of ${names}`,
    /** Between the racing methods' names. */
    separator: ', ',
    /** A racing method's name in the line, by kind (English: the trace's own name). */
    racer: {} as Readonly<Record<string, string>>,
    batch: 'batch',
    nullSpace: 'null-space motion',
    drift: (m: string) => `drift ${m} m`,
    stepOf: (k: string, n: string) => `step ${k} of ${n}`,
    fkRootToLeaf: 'FK root to leaf',
    fkLeafToRoot: 'FK leaf to root',
    start: 'start',
    /** The joint FK stands on, by its name. */
    joint: (name: string) => `joint ${name}`,
  },
  // ---- the playback bar's position ----
  positions: {
    noTrace: 'no trace',
    frame: (frame: string, last: string, count: string) => `frame ${frame} of 0–${last} (${count} frames)`,
    race: (x: string, n: string, measure: string) => `${x} of ${n} ${measure}s`,
    start: 'start',
    target: (k: string, n: string) => `target ${k} of ${n}`,
    step: (k: string, n: string) => `step ${k} of ${n}`,
    fkStart: (n: string) => `start · ${n} joints to go`,
    fkJoint: (k: string, n: string, joint: string, name: string) => `${k}/${n}: joint ${joint}, ${name}`,
    iteration: (n: string) => `iteration ${n}`,
    measures: { iteration: 'iteration', jacobian: 'Jacobian evaluation', function: 'function evaluation' } as Readonly<
      Record<string, string>
    >,
  },
  // ---- the legend ----
  legend: {
    target: 'target x̃',
    effector: 'effector',
    effectorStart: 'effector (start pose)',
    everyConverged: 'target: every method converged',
    missedBy: (method: string) => `missed by ${method} only`,
    missedBySeveral: 'missed by several',
    residual: 'residual r',
    columns: 'columns of J',
    paleArm: 'pale arm: before this turn',
    ghost: 'ghost: the other end of the step Δθ',
    e: 'e: joint → effector',
    t: 't: joint → target',
    az: 'a_z: a ball joint’s axes (pale: its parent frame Qᵢ₋₁)',
    frameAxes: 'z axes of each frame',
    reachable: 'reachable',
    unreachable: 'unreachable',
    xInFrames: 'x in each frame',
    axis: 'l₀ₓ axis',
    swivel: 'swivel circle',
    pole: 'pole h',
    reachBoundary: 'reach boundary',
    lever: 'lever r',
    trustRegion: 'trust region ‖DΔθ‖ ≤ μ',
    modelMove: 'J Δθ: the model’s move',
  },
  // ---- predict before you see ----
  predict: {
    label: 'Predict before you see',
    toggle: 'Predict',
    toggleTitle: "Predict: ask each step's question before it reveals itself, as a show of hands (on or off)",
    answerFirst: 'Answer the question to see what happens.',
    form: 'Predict',
    yours: 'Your prediction',
    reveal: 'Reveal',
    yourAnswer: 'Your answer',
    clickPoint: 'Click the point in the scene, or type its coordinates.',
    answer: 'Answer',
    right: 'Right. ',
    notQuite: 'Not quite. ',
    theAnswer: 'The answer: ',
    /** What follows "The answer: ". */
    answerRest: (truth: string, why: string) => `${truth}. ${why}`,
    /** Between the right choices when more than one is right. */
    or: ' or ',
  },
};
