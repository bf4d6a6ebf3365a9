/** The motion view's IK words in English: the Character IK panel, the drag's status, the clip targets. */
export const motionIk = {
  heading: 'Character IK',
  intro:
    'Pause, click a joint (or pick one here), then drag the handle, or focus the 3D view and ' +
    'press A/D, S/W, Q/E to move it along x, y, z. ' +
    'Pinned joints hold still; the edit goes into the undo history.',
  effector: 'Effector',
  effectorLabel: 'End effector',
  base: 'Base',
  solver: 'Solver',
  pins: 'Pins',
  none: '(none)',
  handsAndFeet: 'Hands and feet',
  otherJoints: 'Other joints',
  auto: 'auto',
  autoBase: (joint: string) => `auto (${joint})`,
  autoPlanted: (joint: string) => `auto (${joint}, planted)`,
  chooseEffector: 'Choose an effector to drag.',
  dragWhat: (effector: string, base: string) => `Drag ${effector}; the path from ${base} moves.`,
  rangeHeading: 'Apply the edit to frames',
  from: 'from',
  to: 'to',
  fade: 'fade',
  blend: 'blend',
  blendModes: { offset: 'as an offset (the motion plays on)', pose: 'as the pose (hold it)' },
  /** The blend mode's short name, in the status line after a range edit. */
  modeNames: { offset: 'offset', pose: 'pose' },
  applyRange: 'Apply last edit to range',
  /** A solve's status word, by SolveStatus. */
  statuses: {
    running: 'solving',
    converged: 'converged',
    stalled: 'stalled',
    diverged: 'diverged',
    'max-iterations': 'max-iterations',
    unreachable: 'unreachable',
  } as Readonly<Record<string, string>>,
  dragStatus: (status: string, iterations: string, error: string, pins: string, took: string) =>
    `${status} in ${iterations} iterations · error ${error}${pins}${took}`,
  pinsWithin: (error: string) => ` · pins within ${error}`,
  took: (ms: string) => ` · ${ms} ms`,
  solverFailed: (solver: string, message: string) => `${solver}: ${message}`,
  theSolver: 'The solver',
  nudged: (joint: string, at: string, error: string) => `${joint} target (${at}) · error ${error} m`,
  editLabel: (joint: string, frame: string) => `IK on ${joint}, frame ${frame}`,
  keysEditLabel: (joint: string, frame: string) => `IK on ${joint}, frame ${frame} (keys)`,
  rangeEditLabel: (label: string, first: string, last: string) => `${label} → frames ${first}–${last}`,
  dragFirst: 'Drag an effector first: the range takes the last edited frame.',
  notFrameEdit: 'The last edit is no longer the frame edit; drag again.',
  applied: (first: string, last: string, mode: string, fade: string) =>
    `Applied to frames ${first}–${last} (${mode}, fade ${fade}).`,
  keysNeedEffector: 'Choose an effector first: the keys move its IK handle.',
  clip: {
    heading: 'Targets over the whole clip',
    custom: 'Custom: the effector above',
    customText: 'Each axis: fixed in the world, relative to the root, or where the clip has it, plus the value.',
    presetOption: (title: string) => `GAMES-105: ${title}`,
    presetLabel: 'Clip target preset',
    preset: 'Preset',
    /** A GAMES-105 preset's title and description, by its id (the English ones are the presets' own). */
    presetWords: (id: string, title: string, description: string) => ({ title, description }),
    axisModes: { world: 'world', root: 'root +', clip: 'clip +' },
    axis: (a: string) => `${a} axis`,
    value: (a: string) => `${a} value`,
    live: ' solve live while playing',
    solveClip: 'Solve whole clip',
    solveTPose: 'Solve on the T-pose',
    onTPose:
      'As in the lab, it is solved on the T-pose (θ = 0) and opens as a one-frame clip; this clip stays as it is.',
    everyFrame: 'Solved on every frame, the target following the root.',
    liveFrame: (frame: string, error: string, iterations: string, status: string) =>
      `frame ${frame}: error ${error} m, ${iterations} iterations (${status})`,
    chooseEffector: 'choose an effector in Character IK first',
    solving: 'Solving each frame as it plays (not saved: “Solve whole clip” makes it an edit).',
    tPoseName: (clip: string, preset: string) => `${clip} · T-pose, ${preset}`,
    backTo: (clip: string) => `Back to ${clip}`,
    backed: (clip: string) => `Back to ${clip}: its frames as they were; the undo history starts afresh.`,
    editLabel: (preset: string) => `Clip target (${preset})`,
    customName: 'custom',
    solved: (what: string, frames: string, ms: string, iterations: string, worst: string) =>
      `${what}solved ${frames} frames in ${ms} ms (${iterations} iterations), worst error ${worst} m.`,
    solvedWhat: (title: string) => `${title}: `,
    /** One effector of a pose task and where it went. */
    movedTo: (joint: string, at: string) => `${joint} to ${at}`,
    and: ' and ',
    poseTask: (fixed: string, moved: string, error: string, iterations: string, status: string) =>
      `On the T-pose, ${fixed} fixed: moved ${moved}; error ${error} m after ${iterations} iterations (${status}).`,
  },
};
