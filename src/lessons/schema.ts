/**
 * The one schema of a lesson file. Everything else is derived from it: the
 * TypeScript types (z.infer), the per-step authoring schema (every field optional,
 * null allowed, see partial.ts) and lessons/schema.json for editor completion
 * (json-schema.ts).
 *
 * Units at this edge: angles in degrees (a lesson author thinks in degrees, the
 * solvers in radians; the runner converts), lengths in metres.
 *
 * Messages written here start with a lowercase letter; errors.ts rewrites zod's own
 * (capitalised) messages into the same style.
 */
import * as z from 'zod';
import { MAX_COORDINATE } from '../kinematics/magnitudes';
import { MAX_LESSON_ITERATIONS } from './limits';

// No code generated with new Function: the page's Content-Security-Policy forbids eval, and zod's
// test for it would itself be reported as a violation. Checking a lesson takes microseconds either way.
z.config({ jitless: true });

/** A list of choices whose error names what was given and what is allowed. */
function oneOf<const T extends readonly [string, ...string[]]>(values: T, noun: string) {
  return z.enum(values, {
    error: (iss) => `unknown ${noun} ${JSON.stringify(iss.input)} (expected one of ${values.join(', ')})`,
  });
}

const finite = z
  .number({ error: (iss) => `expected a number, got ${describeInput(iss.input)}` })
  .refine(Number.isFinite, { message: 'expected a finite number' });

/**
 * A length, offset, target, position or DOF value: finite and within ±MAX_COORDINATE, so that
 * every sum and square of the kinematics stays finite (src/kinematics/magnitudes.ts).
 */
const coordinate = finite.refine((v) => Math.abs(v) <= MAX_COORDINATE, {
  message: `beyond ±${MAX_COORDINATE} (MAX_COORDINATE), the largest coordinate kinelab accepts`,
});

/** How an unexpected input reads in an error message. */
export function describeInput(input: unknown): string {
  if (input === undefined) return 'nothing';
  if (input === null) return 'null';
  if (Array.isArray(input)) return `a list of ${input.length}`;
  if (typeof input === 'object') return 'a mapping';
  if (typeof input === 'string') return JSON.stringify(input);
  return String(input);
}

export const Vec3Schema = z
  .tuple([coordinate, coordinate, coordinate], {
    error: (iss) => `expected [x, y, z], got ${describeInput(iss.input)}`,
  })
  .describe('A point or vector [x, y, z] in metres.');

/** A [min, max] pair; degrees for rotations, metres for translations. */
const RangeSchema = z.tuple([coordinate, coordinate], {
  error: (iss) => `expected [min, max], got ${describeInput(iss.input)}`,
});

export const SOLVER_KINDS = ['two-joint', 'ccd', 'gd', 'gn', 'lm'] as const;
export const TRACE_KINDS = ['solve', 'fk', 'fk-leaf-to-root', 'clip', 'race', 'batch'] as const;
/** The project's own characters (src/motion/humanoid.ts), at θ = 0 (the T-pose). */
export const BUILTIN_CHARACTERS = ['humanoid'] as const;
/** The project's own clips (src/motion/builtins.ts), written as BVH by src/bvh and read back. */
export const BUILTIN_CLIPS = ['walk', 'wave'] as const;
/** The shared axis of a race (src/analysis/race.ts). */
export const RACE_ALIGNMENTS = ['iteration', 'jacobian', 'function'] as const;
export const SOLVE_STATUSES = ['converged', 'stalled', 'diverged', 'max-iterations', 'unreachable'] as const;
export const OVERLAYS = [
  'frames',
  'hinge-axes',
  'limits',
  'ball-joints',
  'labels',
  'positions',
  'effector',
  'target',
  'grid',
  'workspace',
  'leaf-to-root',
  'ccd-vectors',
  'jacobian',
  'residual',
  'step',
  'ghost',
  'manipulability',
  'trust-region',
] as const;
export const PLOTS = ['error', 'lambda', 'rho', 'mu', 'alpha', 'step-size', 'fd-error'] as const;
export const FORMULAS = [
  'none',
  'fk-root-to-leaf',
  'fk-leaf-to-root',
  'rotations',
  'relative-rotation',
  'reachability',
  'two-joint',
  'ccd',
  'jacobian',
  'gd',
  'gn',
  'lm',
] as const;
export const CAMERA_PRESETS = ['front', 'top', 'side', 'iso'] as const;
export const LOCKABLE = ['scene', 'pose', 'target', 'solver', 'parameters', 'playback', 'camera'] as const;
export const SCENE_SPECIALS = ['target', 'effector', 'base', 'workspace', 'origin'] as const;

// ---- Scene ----------------------------------------------------------------------

export const BoneSchema = z.strictObject({
  name: z
    .string()
    .min(1)
    .optional()
    .describe('Name of the joint at the start of this bone (default joint0, joint1, …).'),
  length: coordinate
    .refine((v) => v >= 0, { message: 'a bone length cannot be negative' })
    .describe('Bone length l_i in metres.'),
  joint: oneOf(['hinge', 'ball', 'fixed'], 'joint type')
    .default('hinge')
    .describe('The joint at the start of this bone: hinge (one rotation), ball (three, in `order`) or fixed.'),
  axis: z
    .union([oneOf(['X', 'Y', 'Z'], 'axis'), Vec3Schema], {
      error: (iss) => `expected X, Y, Z or [x, y, z], got ${describeInput(iss.input)}`,
    })
    .optional()
    .describe("A hinge's axis in its own frame (default Z)."),
  order: oneOf(['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'], 'Euler order')
    .optional()
    .describe("A ball joint's Euler order, intrinsic, read left to right (default ZXY, as BVH)."),
  limits: z
    .union([RangeSchema, z.tuple([RangeSchema, RangeSchema, RangeSchema])], {
      error: () => 'expected [min, max] (hinge) or three [min, max] pairs (ball), in degrees',
    })
    .optional()
    .describe('Joint limits in degrees: [min, max] for a hinge, three pairs for a ball (in `order`).'),
  stretch: z
    .union([z.boolean(), RangeSchema], {
      error: (iss) => `expected true, false or [min, max] in metres, got ${describeInput(iss.input)}`,
    })
    .optional()
    .describe('A stretchable bone: adds a translation along the bone (limits in metres).'),
});

export const ChainSchema = z.strictObject({
  bones: z
    .array(BoneSchema)
    .min(1, { message: 'a chain needs at least one bone' })
    .describe('The bones from the root outwards; each starts at a joint.'),
  direction: oneOf(['X', 'Y'], 'bone direction').default('X').describe('Direction the bones point at rest.'),
  end: z.string().min(1).default('end').describe('Name of the joint at the tip (the default effector).'),
});

export const BvhSceneSchema = z.strictObject({
  file: z
    .string()
    .min(1)
    .optional()
    .describe(
      "Path of a *.bvh file in the lesson's folder or below it, relative to " +
        'the lesson file (no absolute path, no .., at most 16 MiB); or set builtin.',
    ),
  builtin: oneOf(BUILTIN_CLIPS, 'built-in clip')
    .optional()
    .describe(
      "One of the project's own clips, written as BVH by its writer and read back by its reader (instead of file).",
    ),
  frame: z.number().int().nonnegative().default(0).describe('The frame whose pose the step starts from.'),
});

export const SceneSchema = z.strictObject({
  chain: ChainSchema.optional().describe('A chain described inline.'),
  bvh: BvhSceneSchema.optional().describe('A BVH clip.'),
  character: oneOf(BUILTIN_CHARACTERS, 'character')
    .optional()
    .describe("One of the project's own characters, at θ = 0 (the T-pose)."),
});

// ---- Problem --------------------------------------------------------------------

export const EffectorSchema = z.strictObject({
  joint: z.string().min(1).describe('The joint that carries the effector.'),
  point: Vec3Schema.optional().describe("The effector point in that joint's frame (default its origin)."),
});

export const EffectorTargetSchema = z.strictObject({
  joint: z.string().min(1),
  point: Vec3Schema.optional(),
  target: Vec3Schema,
  weight: finite.refine((v) => v > 0, { message: 'a weight must be positive' }).optional(),
});

/** Degrees for rotation DOFs, metres for translations: a list in θ order, or DOF name → value. */
export const PoseSchema = z
  .union([z.array(coordinate), z.record(z.string(), coordinate)], {
    error: () => 'expected a list of DOF values or a mapping from DOF name to value',
  })
  .describe('The pose θ in degrees (rotations) and metres (translations): a list in DOF order, or DOF name → value.');

const SolverOptionValue = z.union([z.number(), z.string(), z.boolean()]);

export const SolverSchema = z
  .strictObject({
    kind: oneOf(SOLVER_KINDS, 'solver').describe('The IK method.'),
    maxIterations: z
      .number()
      .int()
      .positive()
      .max(MAX_LESSON_ITERATIONS, {
        message: `at most ${MAX_LESSON_ITERATIONS} iterations in a lesson (MAX_LESSON_ITERATIONS: every event is kept in memory)`,
      })
      .optional(),
    tolerance: finite.refine((v) => v > 0, { message: 'the tolerance must be positive' }).optional(),
  })
  .catchall(SolverOptionValue)
  .describe("The solver and its options (the solver's own option names, e.g. lambda0).");

// ---- Playback and view ----------------------------------------------------------

export const RunSchema = z.strictObject({
  trace: oneOf(TRACE_KINDS, 'trace')
    .default('solve')
    .describe(
      'What this step plays: the solver on the problem (solve), root-to-leaf FK (fk), leaf-to-root FK, the frames of a BVH clip (clip), several solvers on one target (race) or on many random targets (batch).',
    ),
  granularity: z
    .string()
    .min(1)
    .default('iteration')
    .describe('The unit of `count`: iteration, event, or an event type such as ccd-joint or lm-trial.'),
  count: z
    .union([z.number().int().nonnegative(), z.literal('end')], {
      error: (iss) => `expected a whole number ≥ 0 or "end", got ${describeInput(iss.input)}`,
    })
    .default('end')
    .describe('Where the cursor stands: this many units from the start of the trace, or the end.'),
  joint: z
    .string()
    .min(1)
    .optional()
    .describe('fk-leaf-to-root: the joint whose frame x₀ is in (default the effector).'),
  point: Vec3Schema.optional().describe('fk-leaf-to-root: the point x₀ in that frame (default the effector point).'),
  relativeTo: z.string().min(1).optional().describe('fk: also report R_i^j = Q_jᵀ Q_i relative to this joint.'),
});

/** A race contestant: a solver with its options, and a name for its values (default the kind). */
export const ContestantSchema = SolverSchema.extend({
  name: z
    .string()
    .regex(/^[a-z][a-z0-9_]*$/, {
      message: 'a contestant name is lowercase letters, digits and _, starting with a letter',
    })
    .optional()
    .describe('The name its values go by, e.g. lm.error (default the kind, two-joint as two_joint).'),
}).describe('A contestant: the solver, its options, and optionally a name.');

export const RaceSchema = z.strictObject({
  solvers: z
    .array(ContestantSchema)
    .min(1, { message: 'a race needs at least one solver' })
    .describe('The contestants, each from the same start pose on the same problem.'),
  align: oneOf(RACE_ALIGNMENTS, 'race alignment')
    .default('iteration')
    .describe("The shared axis: each solver's own iterations, Jacobian evaluations or function evaluations."),
  targets: z
    .number()
    .int()
    .min(1)
    .max(5000)
    .default(200)
    .describe('batch: how many random reachable targets (f(θ) of uniform random poses within the limits).'),
  seed: z.number().int().nonnegative().default(1).describe('batch: the seed of the target generator.'),
});

export const CameraSchema = z.strictObject({
  preset: oneOf(CAMERA_PRESETS, 'camera preset').optional(),
  position: Vec3Schema.optional(),
  lookAt: Vec3Schema.optional(),
  zoom: finite.refine((v) => v > 0, { message: 'zoom must be positive' }).optional(),
});

export const ThetaSpaceSchema = z.union(
  [
    z.boolean(),
    z.strictObject({
      dofs: z.tuple([z.string().min(1), z.string().min(1)]).describe('The two DOFs (names) spanning the panel.'),
    }),
  ],
  { error: () => 'expected true, false or { dofs: [name, name] }' },
);

export const ViewSchema = z.strictObject({
  overlays: z.array(oneOf(OVERLAYS, 'overlay')).default(['frames', 'effector', 'target', 'grid']),
  plots: z.array(oneOf(PLOTS, 'plot')).default([]),
  formula: oneOf(FORMULAS, 'formula').default('none'),
  camera: CameraSchema.default({ preset: 'front' }),
  thetaSpace: ThetaSpaceSchema.default(false),
});

export const HighlightSchema = z.strictObject({
  terms: z
    .array(z.string().min(1))
    .optional()
    .describe('Terms of the formula, as the formula panel names them (e.g. Q_{i-1}).'),
  objects: z
    .array(z.string().min(1))
    .optional()
    .describe('Joints by name, or target, effector, base, workspace, origin.'),
  series: z.array(oneOf(PLOTS, 'plot series')).optional(),
});

// ---- Expectations ---------------------------------------------------------------

/** The name of another value at the cursor, e.g. xRootToLeaf or theta[1]. */
const ValueName = z.string().regex(/^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*|\[\d+\])*$/, {
  message: 'expected a number or a value name such as theta[1]',
});
const BoundSchema = z.union([finite, ValueName], { error: () => 'expected a number or a value name such as theta[1]' });

export const ComparatorSchema = z.union(
  [
    finite,
    z.boolean(),
    z.string(),
    z.null(),
    z.array(finite),
    z.array(z.union([z.string(), z.null()])),
    z.strictObject({
      below: BoundSchema.optional(),
      above: BoundSchema.optional(),
      atMost: BoundSchema.optional(),
      atLeast: BoundSchema.optional(),
      near: z.union([finite, z.array(finite), ValueName]).optional(),
      tol: finite.refine((v) => v >= 0, { message: 'tol cannot be negative' }).optional(),
      equals: z.union([finite, z.boolean(), z.string()]).optional(),
    }),
  ],
  {
    error: () =>
      'expected a value, null, a list of numbers or of names, or { below, above, atMost, atLeast, near, tol, equals }',
  },
);

const CountRange = z.union(
  [
    z.number().int().nonnegative(),
    z.strictObject({
      min: z.number().int().nonnegative().optional(),
      max: z.number().int().nonnegative().optional(),
    }),
  ],
  { error: () => 'expected a whole number or { min, max }' },
);

export const ExpectSchema = z.strictObject({
  status: z
    .union([oneOf(SOLVE_STATUSES, 'status'), z.array(oneOf(SOLVE_STATUSES, 'status'))])
    .optional()
    .describe('How the whole solve ended (one status or a list of allowed ones).'),
  iterations: CountRange.optional().describe('Iterations of the whole solve.'),
  events: CountRange.optional().describe('Events in the whole trace.'),
  event: z.string().min(1).optional().describe('The type of the event at the cursor, e.g. lm-trial.'),
  error: ComparatorSchema.optional().describe('The error ‖f(θ) − x̃‖ at the cursor.'),
  at: z
    .record(z.string(), ComparatorSchema)
    .optional()
    .describe('Values at the cursor by name, e.g. rho, accepted, theta[1], p[2], Q.'),
  shrinks: z
    .array(z.string().min(1))
    .optional()
    .describe('Values smaller at the cursor than at the previous event that has them.'),
  grows: z
    .array(z.string().min(1))
    .optional()
    .describe('Values larger at the cursor than at the previous event that has them.'),
  nonIncreasing: z
    .array(
      z.union(
        [
          z.string().min(1),
          z.strictObject({
            value: z.string().min(1).describe('The value, e.g. error or lm.error.'),
            over: oneOf(['cursor', 'solve'], 'span')
              .default('cursor')
              .describe('cursor: from the start to the cursor; solve: the whole trace, whatever the cursor.'),
          }),
        ],
        { error: () => 'expected a value name or { value, over: cursor | solve }' },
      ),
    )
    .optional()
    .describe(
      'Values that never rise: a name (from the start to the cursor) or { value, over: solve } ' + '(the whole trace).',
    ),
  stepNorm: ComparatorSchema.optional().describe(
    '‖Δθ‖ of the step at the cursor: its dTheta (the step the method computed), ' +
      'else θ minus θ at the event before.',
  ),
  maxStepNorm: ComparatorSchema.optional().describe('The largest ‖Δθ‖ of the steps from the start to the cursor.'),
  oscillation: z
    .strictObject({
      value: z.string().min(1).describe('A number or list of numbers at the events, e.g. error, dTheta[0], theta.'),
      of: oneOf(['value', 'change'], 'oscillation basis')
        .default('value')
        .describe('value: sign changes of the value itself; change: of its successive differences.'),
      atLeast: z.number().int().nonnegative().optional(),
      atMost: z.number().int().nonnegative().optional(),
    })
    .optional()
    .describe('Sign changes between successive iterations (for a list: successive ones with a negative dot product).'),
  finishOrder: z
    .array(z.union([z.string().min(1), z.array(z.string().min(1)).min(1)]), {
      error: () => 'expected a list of contestant names (a list of names inside it is a group, in any order)',
    })
    .min(2, { message: 'an order needs at least two contestants' })
    .optional()
    .describe(
      'Race or batch: the contestants in the order they finish, each strictly before the next; ' +
        'a nested list is a group.',
    ),
});

// ---- A step and the lesson ------------------------------------------------------

/** The keys a step inherits from the previous one. */
export const StateSchema = z.strictObject({
  scene: SceneSchema.optional(),
  pose: PoseSchema.optional(),
  target: Vec3Schema.optional().describe('The target x̃ of the single effector.'),
  effector: EffectorSchema.optional().describe("The single effector (default the chain's end joint)."),
  effectors: z
    .array(EffectorTargetSchema)
    .min(1)
    .optional()
    .describe('Several effectors with a target each (instead of target).'),
  base: z
    .string()
    .min(1)
    .optional()
    .describe('The base joint: the moving joints are the path from it to the effector.'),
  solver: SolverSchema.optional(),
  race: RaceSchema.optional().describe('The contestants of a race or batch step (run.trace: race or batch).'),
  run: RunSchema.default({ trace: 'solve', granularity: 'iteration', count: 'end' }),
  view: ViewSchema.default({
    overlays: ['frames', 'effector', 'target', 'grid'],
    plots: [],
    formula: 'none',
    camera: { preset: 'front' },
    thetaSpace: false,
  }),
  lock: z.array(oneOf(LOCKABLE, 'control')).default([]).describe('Controls a student cannot change in this step.'),
});

/** The keys that belong to one step only and are not inherited. */
export const StepOwnSchema = z.strictObject({
  id: z
    .string()
    .regex(/^[a-z][a-z0-9-]*$/, {
      message: 'a step id is lowercase letters, digits and hyphens, starting with a letter',
    })
    .optional()
    .describe('A stable name for links (#/lesson/<lesson>/<id>).'),
  title: z.string().min(1).optional(),
  notes: z.string().optional().describe('Presenter notes.'),
  highlight: HighlightSchema.optional(),
  expect: ExpectSchema.optional(),
});

export const INHERITED_KEYS = Object.keys(StateSchema.shape) as (keyof typeof StateSchema.shape)[];
export const STEP_OWN_KEYS = Object.keys(StepOwnSchema.shape) as (keyof typeof StepOwnSchema.shape)[];

export const LessonMetaSchema = z.strictObject({
  id: z.string().regex(/^[a-z][a-z0-9-]*$/, {
    message: 'a lesson id is lowercase letters, digits and hyphens, starting with a letter',
  }),
  title: z.string().min(1),
  summary: z.string().min(1).describe('One line for the home page.'),
  order: z.number().int().nonnegative().describe('Position in the lesson list.'),
  thumbnail: z.string().min(1).optional().describe('Image path relative to the lesson file.'),
  lecture: z.string().optional().describe('Where this is in the lecture, e.g. "GAMES-105 lecture 3, FK".'),
  tags: z.array(z.string()).optional(),
});

export type Bone = z.output<typeof BoneSchema>;
export type Chain = z.output<typeof ChainSchema>;
export type Scene = z.output<typeof SceneSchema>;
export type Pose = z.output<typeof PoseSchema>;
export type SolverSpec = z.output<typeof SolverSchema>;
export type RunSpec = z.output<typeof RunSchema>;
export type RaceSpec = z.output<typeof RaceSchema>;
export type Contestant = z.output<typeof ContestantSchema>;
export type ViewSpec = z.output<typeof ViewSchema>;
export type Highlight = z.output<typeof HighlightSchema>;
export type Comparator = z.output<typeof ComparatorSchema>;
export type Expect = z.output<typeof ExpectSchema>;
/** A step's complete, resolved state (inherited keys with defaults applied). */
export type StepState = z.output<typeof StateSchema>;
export type StepOwn = z.output<typeof StepOwnSchema>;
export type LessonMeta = z.output<typeof LessonMetaSchema>;
