/**
 * `kinelab solve FILE.bvh --effector NAME --target x,y,z …`: inverse kinematics on a
 * BVH character at one frame. The joints on the path from --base (default: the root)
 * to each effector turn; when the base is not an ancestor of an effector it stays
 * fixed in the world and the root follows (the lecture's leaf-to-root kinematics);
 * every other value of θ stays as the frame has it. Prints one JSON object.
 *
 * Units are the file's: targets and --tol are lengths in its unit, DOF values are
 * printed as the file stores them (degrees for rotations).
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { makeClip, clipSpecs, poseAtFrame, writeBvh, type BvhClip } from '../../bvh';
import { createProblem, ProblemError, type Problem } from '../../solvers/problem';
import { record, solve } from '../../solvers/run';
import { getSolver, SOLVER_KINDS, UnknownSolverError, type SolverEntry } from '../../solvers/registry';
import type { SolverState } from '../../solvers/solver';
import type { SolverKind } from '../../trace/trace';
import { parseChoice, parseFlags, parseNumber, parseVec3, stringFlag, type ParsedFlags } from '../args';
import type { Command, Io } from '../command';
import { InputError, UsageError } from '../errors';
import { readClipFile } from './fk';
import { JsonLines } from './solve-output';

const usage = `FILE.bvh --effector NAME --target x,y,z [--effector NAME --target x,y,z ...] [--base NAME]
      [--frame N] [--solver lm|gn|gd|ccd|two-joint] [--max-iter N] [--tol T] [--pole x,y,z]
      [--out solved.bvh] [--trace trace.json] [--targets FILE.csv]
Inverse kinematics at one frame of a BVH clip. The joints on the path from --base to each
effector turn (rotations only); other values stay as the frame has them. Prints one JSON object:
{"status", "iterations", "error", "effector": [x,y,z], "dofs": {"NAME.Zrotation": value, ...}}
(plus "effectors" with several effectors, "nearest" when the target is out of reach).
  --effector NAME     the joint (or End Site, named PARENT_end) to move; repeat with --target
                      for several effectors solved jointly (gd, gn, lm, ccd)
  --target x,y,z      where it should go, in world coordinates and the file's length unit
  --base NAME         the joint that stays put (default: the root). Not an ancestor of the
                      effector (e.g. a foot): it stays fixed in the world and the root follows
  --frame N           the frame to start from and to replace, counted from 0 (default 0)
  --solver KIND       lm (default), gn, gd, ccd or two-joint (needs --base = the effector's grandparent)
  --max-iter N        iteration limit (default: the solver's, 100; two-joint always takes 1)
  --tol T             converged when the distance to the target is below T, in file units (default 1e-6)
  --pole x,y,z        two-joint: a world direction for the elbow (default: where it points now)
  --out FILE.bvh      write the whole clip back with frame N replaced by the solved pose
  --trace FILE.json   write the recorded trace (every event of the solve) as JSON
  --targets FILE.csv  one x,y,z per line (blank lines and # comments skipped): solve each from
                      the same start pose, print one JSON line per target (one --effector, no --target)`;

interface Parsed {
  readonly file: string;
  readonly effectors: string[];
  readonly targets: [number, number, number][];
  readonly base?: string;
  readonly frame: number;
  readonly solver: SolverKind;
  readonly maxIter?: number;
  readonly tol?: number;
  readonly pole?: [number, number, number];
  readonly out?: string;
  readonly trace?: string;
  readonly targetsFile?: string;
}

const list = (flags: ParsedFlags, name: string): string[] => {
  const v = flags.values[name];
  if (v === undefined) return [];
  return (Array.isArray(v) ? v : [v]).map(String);
};

function parse(args: string[]): Parsed {
  const flags = parseFlags(args, {
    effector: { type: 'string', multiple: true }, target: { type: 'string', multiple: true },
    base: { type: 'string' }, frame: { type: 'string' }, solver: { type: 'string' },
    'max-iter': { type: 'string' }, tol: { type: 'string' }, pole: { type: 'string' },
    out: { type: 'string' }, trace: { type: 'string' }, targets: { type: 'string' },
  }, ['FILE.bvh']);
  const effectors = list(flags, 'effector');
  const targetTexts = list(flags, 'target');
  const targetsFile = stringFlag(flags, 'targets');
  if (effectors.length === 0) throw new UsageError('--effector NAME is required');
  if (targetsFile !== undefined) {
    if (effectors.length !== 1) throw new UsageError('--targets solves one effector: give exactly one --effector');
    if (targetTexts.length > 0) throw new UsageError('--targets takes the targets from the file: leave out --target');
    if (stringFlag(flags, 'out') !== undefined) throw new UsageError('--out writes one solved frame; it cannot be used with --targets');
    if (stringFlag(flags, 'trace') !== undefined) throw new UsageError('--trace records one solve; it cannot be used with --targets');
  } else if (targetTexts.length !== effectors.length) {
    throw new UsageError(`each --effector needs its --target: got ${effectors.length} --effector and ${targetTexts.length} --target`);
  }
  const solverText = stringFlag(flags, 'solver', 'lm');
  const solver = parseChoice('--solver', solverText, SOLVER_KINDS);
  const poleText = stringFlag(flags, 'pole');
  if (poleText !== undefined && solver !== 'two-joint') throw new UsageError('--pole is for --solver two-joint');
  const maxIterText = stringFlag(flags, 'max-iter');
  const tolText = stringFlag(flags, 'tol');
  return {
    file: flags.positionals[0],
    effectors,
    targets: targetTexts.map((t, i) => parseVec3(effectors.length > 1 ? `--target ${i + 1}` : '--target', t)),
    base: stringFlag(flags, 'base'),
    frame: parseNumber('--frame', stringFlag(flags, 'frame', '0'), { integer: true, min: 0 }),
    solver,
    maxIter: maxIterText === undefined ? undefined : parseNumber('--max-iter', maxIterText, { integer: true, min: 0 }),
    tol: tolText === undefined ? undefined : parseNumber('--tol', tolText, { min: 0 }),
    pole: poleText === undefined ? undefined : parseVec3('--pole', poleText),
    out: stringFlag(flags, 'out'),
    trace: stringFlag(flags, 'trace'),
    targetsFile,
  };
}

/**
 * One x,y,z row the quick way: two commas, three fields that Number() reads as finite
 * and non-zero (a blank field reads as 0, so 0 takes the careful path), nothing else
 * on the line. Returns null when the row needs the careful reading in readTargetsCsv.
 */
function quickRow(text: string, start: number, end: number): [number, number, number] | null {
  const c1 = text.indexOf(',', start);
  if (c1 < 0 || c1 >= end) return null;
  const c2 = text.indexOf(',', c1 + 1);
  if (c2 < 0 || c2 >= end) return null;
  const c3 = text.indexOf(',', c2 + 1);
  if (c3 >= 0 && c3 < end) return null;
  const first = text.charCodeAt(start);
  if (first === 35 || first === 0xfeff) return null; // '#', a BOM
  const x = Number(text.slice(start, c1)), y = Number(text.slice(c1 + 1, c2)), z = Number(text.slice(c2 + 1, end));
  // Number() accepts what the careful path accepts except that it reads a blank field as 0.
  if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) || x === 0 || y === 0 || z === 0) return null;
  return [x, y, z];
}

/** Reads --targets: one x,y,z per line; a bad line is an InputError at FILE:LINE:COLUMN. */
export function readTargetsCsv(file: string, text: string): [number, number, number][] {
  const out: [number, number, number][] = [];
  let line = 0;
  for (let start = 0; start <= text.length;) {
    let end = text.indexOf('\n', start);
    if (end < 0) end = text.length;
    line++;
    const quick = quickRow(text, start, end);
    if (quick) { out.push(quick); start = end + 1; continue; }
    let row = text.slice(start, end);
    start = end + 1;
    if (row.endsWith('\r')) row = row.slice(0, -1);
    if (line === 1 && row.charCodeAt(0) === 0xfeff) row = row.slice(1);
    const trimmed = row.trim();
    if (trimmed === '' || trimmed.startsWith('#')) continue;
    const parts = row.split(',');
    if (parts.length !== 3) throw new InputError(`expected three numbers x,y,z, found ${parts.length} field${parts.length === 1 ? '' : 's'}`, file, line, 1);
    const v: number[] = [];
    let column = 1;
    for (const p of parts) {
      const x = p.trim() === '' ? Number.NaN : Number(p);
      if (!Number.isFinite(x)) throw new InputError(`"${p.trim()}" is not a finite number`, file, line, column + (p.length - p.trimStart().length));
      v.push(x);
      column += p.length + 1;
    }
    out.push([v[0], v[1], v[2]]);
  }
  if (out.length === 0) throw new InputError('no targets (expected one x,y,z per line)', file);
  return out;
}

function jointIndex(clip: BvhClip, name: string, flag: string): number {
  const k = clip.skeleton.joints.findIndex((j) => j.name === name);
  if (k >= 0) return k;
  const names = clip.skeleton.joints.map((j) => j.name);
  const near = names.filter((n) => n.toLowerCase().includes(name.toLowerCase())).slice(0, 5);
  throw new UsageError(`${flag}: no joint named "${name}"${near.length ? ` (did you mean ${near.map((n) => `"${n}"`).join(', ')}?)` : ''}`);
}

function buildProblem(clip: BvhClip, p: Parsed, targets: [number, number, number][]): Problem {
  const { skeleton } = clip;
  const eff = p.effectors.map((name) => jointIndex(clip, name, '--effector'));
  const base = p.base === undefined ? undefined : jointIndex(clip, p.base, '--base');
  for (const e of eff) {
    if (base === e) throw new UsageError(`--base "${p.base}" is the effector itself; nothing could move it`);
  }
  if (new Set(eff).size !== eff.length) throw new UsageError('--effector: the same joint is given twice');
  if (p.solver === 'two-joint') {
    const e = eff[0];
    const parent = skeleton.parents[e];
    const grand = parent >= 0 ? skeleton.parents[parent] : -1;
    if (eff.length > 1) throw new UsageError('--solver two-joint solves one effector');
    if (grand < 0) throw new UsageError(`--solver two-joint needs an effector with a grandparent; "${skeleton.joints[e].name}" has none`);
    if (base !== grand) {
      throw new UsageError(`--solver two-joint needs --base to be the effector's grandparent: --base ${skeleton.joints[grand].name} (its parent ${skeleton.joints[parent].name} is the middle joint)`);
    }
  }
  try {
    return createProblem({ skeleton, base, effectors: eff.map((joint, i) => ({ joint, target: targets[i] })) });
  } catch (err) {
    if (err instanceof ProblemError) throw new UsageError(err.message);
    throw err;
  }
}

/** The θ entries the solve may change: the moving DOFs, and the root's when the base is pinned. */
function changedDofs(problem: Problem): number[] {
  const set = new Set<number>(problem.dofs);
  if (problem.pinnedBase) for (const d of problem.skeleton.joints[problem.root].dofs) set.add(d.index);
  return [...set].sort((a, b) => a - b);
}

/**
 * Writes one result as a JSON object on one line, as bytes into a JsonLines buffer
 * (--targets prints tens of thousands): keys are encoded once, numbers are printed
 * without a string each (solve-output.ts), and the text goes out in 1 MB chunks.
 */
class ResultWriter {
  private readonly dofKeys: Uint8Array[];
  private readonly dofScale: Float64Array;
  private readonly effKeys: Uint8Array[];
  /** The frame's own value of each DOF in file units, printed as-is when the solve left it alone. */
  private readonly fileValue: Float64Array;
  private readonly ascii: boolean;
  constructor(clip: BvhClip, frame: number, private readonly problem: Problem, private readonly dofs: number[], private readonly theta0: Float64Array) {
    const { skeleton } = clip;
    const byDof = new Float64Array(skeleton.dofCount);
    for (let c = 0; c < clip.channelCount; c++) byDof[clip.channelToDof[c]] = clip.motion[frame * clip.channelCount + c];
    this.fileValue = Float64Array.from(dofs, (k) => byDof[k]);
    // ,"NAME": and ,"NAME": for the effectors, as UTF-8 once.
    const names = dofs.map((k) => JSON.stringify(skeleton.dofs[k].name));
    this.dofKeys = names.map((name, i) => JsonLines.utf8(`${i ? ',' : ''}${name}:`));
    const effNames = problem.effectors.map((e) => JSON.stringify(e.name));
    this.effKeys = effNames.map((name, i) => JsonLines.utf8(`${i ? ',' : ''}${name}:`));
    this.ascii = [...names, ...effNames].every((t) => /^[\x20-\x7e]*$/.test(t));
    // File units: degrees for rotations (θ is in radians), the file's length for translations.
    this.dofScale = Float64Array.from(dofs, (k) => (skeleton.dofKind[k] === 0 ? 180 / Math.PI : 1));
  }

  write(s: SolverState, out: JsonLines): void {
    if (!this.ascii) out.notAscii();
    out.text('{"status":"'); out.text(s.status);
    out.text('","iterations":'); out.int(s.iteration);
    out.text(',"error":'); out.number(s.error);
    out.text(',"effector":'); vec(out, s.f, 0);
    if (this.problem.effectors.length > 1) {
      out.text(',"effectors":{');
      for (let i = 0; i < this.effKeys.length; i++) { out.bytes(this.effKeys[i]); vec(out, s.f, 3 * i); }
      out.byte(125);
    }
    const nearest = (s as SolverState & { nearest?: unknown }).nearest;
    if (s.status === 'unreachable' && Array.isArray(nearest)) {
      const first = (Array.isArray(nearest[0]) ? nearest[0] : nearest) as number[];
      out.text(',"nearest":'); vec(out, first, 0);
    }
    out.text(',"dofs":{');
    const { theta } = s;
    for (let i = 0; i < this.dofs.length; i++) {
      const k = this.dofs[i];
      out.bytes(this.dofKeys[i]);
      out.number(theta[k] === this.theta0[k] ? this.fileValue[i] : theta[k] * this.dofScale[i]);
    }
    out.text('}}');
    out.endLine();
  }
}

/** [x,y,z] of a[o…o+2]. */
function vec(out: JsonLines, a: ArrayLike<number>, o: number): void {
  out.byte(91); out.number(a[o]); out.byte(44); out.number(a[o + 1]); out.byte(44); out.number(a[o + 2]); out.byte(93);
}

/**
 * The clip with frame N's values replaced by θ for the DOFs the solve changed. Every
 * other value is the file's own number, untouched (not sent through radians and back).
 */
export function clipWithFrame(clip: BvhClip, frame: number, theta: ArrayLike<number>, theta0: ArrayLike<number>, dofs: readonly number[]): BvhClip {
  const motion = Float64Array.from(clip.motion);
  const changed = new Uint8Array(clip.skeleton.dofCount);
  for (const k of dofs) if (theta[k] !== theta0[k]) changed[k] = 1;
  const C = clip.channelCount;
  for (let c = 0; c < C; c++) {
    const k = clip.channelToDof[c];
    if (changed[k]) motion[frame * C + c] = theta[k] / clip.channelScale[c];
  }
  return makeClip(clipSpecs(clip), motion, clip.frameCount, clip.frameTime);
}

function solverOptions(entry: SolverEntry, p: Parsed): Record<string, unknown> {
  const o: Record<string, unknown> = {};
  if (p.maxIter !== undefined && entry.kind !== 'two-joint') o.maxIterations = p.maxIter;
  if (p.tol !== undefined) o.tolerance = p.tol;
  if (p.pole) o.pole = p.pole;
  return o;
}

/** Runs init (which checks the problem and the options) and turns its refusals into usage errors. */
function initState(entry: SolverEntry, problem: Problem, theta0: Float64Array, options: Record<string, unknown>): SolverState {
  try {
    return entry.solver.init(problem, theta0, options);
  } catch (err) {
    if (err instanceof ProblemError || err instanceof RangeError || err instanceof UnknownSolverError) throw new UsageError(`--solver ${entry.kind}: ${err.message}`);
    throw err;
  }
}

export const solveCommand: Command = {
  path: ['solve'],
  summary: 'inverse kinematics at one frame of a BVH clip (lm, gn, gd, ccd, two-joint), as JSON',
  usage,
  run(args: string[], io: Io): number {
    const p = parse(args);
    const clip = readClipFile(p.file);
    if (clip.frameCount === 0) throw new InputError('the clip has no frames to solve', p.file);
    if (p.frame >= clip.frameCount) {
      throw new UsageError(`--frame ${p.frame}: the clip has ${clip.frameCount} frame${clip.frameCount === 1 ? '' : 's'}, 0 to ${clip.frameCount - 1}`);
    }
    const targetList = p.targetsFile !== undefined ? readTargetsCsv(p.targetsFile, readFileSync(p.targetsFile, 'utf8')) : p.targets;
    const problem = buildProblem(clip, p, p.targetsFile !== undefined ? [targetList[0]] : targetList);
    const entry = getSolver(p.solver);
    const options = solverOptions(entry, p);
    const theta0 = poseAtFrame(clip, p.frame);
    const dofs = changedDofs(problem);
    const writer = new ResultWriter(clip, p.frame, problem, dofs, theta0);

    if (p.targetsFile !== undefined) {
      // One state for every target: reset() starts it again from θ₀ without allocating.
      const state = initState(entry, problem, theta0, options);
      const out = JsonLines.forIo(io);
      for (let i = 0; i < targetList.length; i++) {
        problem.effectors[0].target = targetList[i];
        if (i > 0) entry.reset(state, theta0);
        solve(entry.solver, problem, theta0, options, state);
        writer.write(state, out);
      }
      out.flush();
      return 0;
    }

    const state = initState(entry, problem, theta0, options);
    if (p.trace !== undefined) {
      const trace = record(entry.solver, problem, theta0, options);
      writeFileSync(p.trace, JSON.stringify(trace));
    }
    solve(entry.solver, problem, theta0, options, state);
    const out = JsonLines.forIo(io);
    writer.write(state, out);
    out.flush();
    if (p.out !== undefined) writeFileSync(p.out, writeBvh(clipWithFrame(clip, p.frame, state.theta, theta0, dofs)));
    return 0;
  },
};
