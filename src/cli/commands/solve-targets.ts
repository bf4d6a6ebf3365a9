/**
 * `kinelab solve --targets FILE.csv`: the targets file (one x,y,z per line, read in
 * full and checked before any solving) and the loop that solves each target from the
 * same start pose and writes its JSON line. The loop is the same in the main thread
 * (--threads 1) and in each worker (solve-worker.ts), so the lines are the same bytes
 * whichever thread solves a target.
 */
import { solve } from '../../solvers/run';
import type { SolverState } from '../../solvers/solver';
import { coordinateProblem } from '../../bvh/limits';
import { isCoordinate } from '../../kinematics/magnitudes';
import { InputError } from '../errors';
import { JsonLines } from './solve-output';
import { initState, type SolveSetup } from './solve-setup';

/** The row just read (module scope: no array per row). */
const ROW = new Float64Array(3);

/**
 * One x,y,z row the quick way: two commas, three fields that Number() reads as finite
 * and non-zero (a blank field reads as 0, so 0 takes the careful path), nothing else
 * on the line, into ROW. Returns false when the row needs the careful reading in readTargets.
 */
function quickRow(text: string, start: number, end: number): boolean {
  const c1 = text.indexOf(',', start);
  if (c1 < 0 || c1 >= end) return false;
  const c2 = text.indexOf(',', c1 + 1);
  if (c2 < 0 || c2 >= end) return false;
  const c3 = text.indexOf(',', c2 + 1);
  if (c3 >= 0 && c3 < end) return false;
  const first = text.charCodeAt(start);
  if (first === 35 || first === 0xfeff) return false; // '#', a BOM
  const x = Number(text.slice(start, c1)),
    y = Number(text.slice(c1 + 1, c2)),
    z = Number(text.slice(c2 + 1, end));
  // Number() accepts what the careful path accepts except that it reads a blank field as 0.
  if (!(isCoordinate(x) && isCoordinate(y) && isCoordinate(z)) || x === 0 || y === 0 || z === 0) return false;
  ROW[0] = x;
  ROW[1] = y;
  ROW[2] = z;
  return true;
}

/** Reads --targets: one x,y,z per line; a bad line is an InputError at FILE:LINE:COLUMN. */
export function readTargetsCsv(file: string, text: string): [number, number, number][] {
  const xyz = readTargets(file, text);
  const out: [number, number, number][] = [];
  for (let i = 0; i < xyz.length; i += 3) out.push([xyz[i], xyz[i + 1], xyz[i + 2]]);
  return out;
}

/**
 * readTargetsCsv's targets as one array, x y z of each in turn (what goes to the solver
 * threads). Each line holds at most one target, so 3 · countLines numbers always suffice
 * (the caller may pass the count it already took).
 */
export function readTargets(file: string, text: string, lines = countLines(text)): Float64Array {
  const xyz = new Float64Array(3 * lines);
  let n = 0;
  const push = (x: number, y: number, z: number): void => {
    xyz[n] = x;
    xyz[n + 1] = y;
    xyz[n + 2] = z;
    n += 3;
  };
  let line = 0;
  for (let start = 0; start <= text.length;) {
    let end = text.indexOf('\n', start);
    if (end < 0) end = text.length;
    line++;
    if (quickRow(text, start, end)) {
      push(ROW[0], ROW[1], ROW[2]);
      start = end + 1;
      continue;
    }
    let row = text.slice(start, end);
    start = end + 1;
    if (row.endsWith('\r')) row = row.slice(0, -1);
    if (line === 1 && row.charCodeAt(0) === 0xfeff) row = row.slice(1);
    const trimmed = row.trim();
    if (trimmed === '' || trimmed.startsWith('#')) continue;
    const parts = row.split(',');
    if (parts.length !== 3)
      throw new InputError(
        `expected three numbers x,y,z, found ${parts.length} field${parts.length === 1 ? '' : 's'}`,
        file,
        line,
        1,
      );
    let column = 1;
    for (let k = 0; k < 3; k++) {
      const p = parts[k];
      const x = p.trim() === '' ? Number.NaN : Number(p);
      const at = column + (p.length - p.trimStart().length);
      if (!Number.isFinite(x)) throw new InputError(`"${p.trim()}" is not a finite number`, file, line, at);
      if (!isCoordinate(x)) throw new InputError(coordinateProblem(`"${p.trim()}"`), file, line, at);
      ROW[k] = x;
      column += p.length + 1;
    }
    push(ROW[0], ROW[1], ROW[2]);
  }
  if (n === 0) throw new InputError('no targets (expected one x,y,z per line)', file);
  // Sized from the line count: exact unless blank lines or comments were skipped.
  return n === xyz.length ? xyz : xyz.subarray(0, n);
}

/** The number of lines of `text`: at least the number of targets it holds, known before reading them. */
export function countLines(text: string): number {
  let n = 1;
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) n++;
  return n;
}

/**
 * The size of a chunk's JsonLines buffers: most chunks' lines fit in one (a chunk has at
 * most 4000 targets of about 1.3 kB on a 10-bone chain), so a reply is one buffer.
 */
const CHUNK_BYTES = 2 << 20;

/**
 * Solves targets one after another with one solver state: each from θ₀ (reset() starts
 * the state again without allocating), each written as one JSON line.
 */
export class TargetRunner {
  private state: SolverState | undefined;
  private readonly target: [number, number, number];
  /** solveChunk's buffer, made at its first call, and the buffers it has handed over so far. */
  private chunkOut: JsonLines | undefined;
  private parts: Uint8Array[] = [];

  /** `state`: one init already made for this setup (the usage checks make one), used for the first target. */
  constructor(
    private readonly setup: SolveSetup,
    state?: SolverState,
  ) {
    // The problem's own target, changed in place for each solve.
    this.target = setup.problem.effectors[0].target;
    this.state = state;
  }

  /** Solves targets [from, to) of `xyz` (x, y, z of each in turn) and writes a line for each. */
  run(xyz: Float64Array, from: number, to: number, out: JsonLines): void {
    const { entry, problem, theta0, options, writer } = this.setup;
    const target = this.target;
    for (let i = from; i < to; i++) {
      target[0] = xyz[3 * i];
      target[1] = xyz[3 * i + 1];
      target[2] = xyz[3 * i + 2];
      // The first solve starts from init's fresh state, every later one from a reset to θ₀.
      if (this.state) entry.reset(this.state, theta0);
      else this.state = initState(this.setup);
      solve(entry.solver, problem, theta0, options, this.state);
      writer.write(this.state, out);
    }
  }

  /**
   * Solves targets [from, to) of `xyz` and returns their lines as bytes, in buffers the
   * caller owns from then on (each its own ArrayBuffer, so a worker can transfer them).
   * A chunk of --threads: the main thread and every worker solve theirs with this, so a
   * target's line is the same bytes whichever thread solved it.
   */
  solveChunk(xyz: Float64Array, from: number, to: number): Uint8Array[] {
    this.chunkOut ??= JsonLines.toBytes((bytes) => this.parts.push(bytes), CHUNK_BYTES);
    this.run(xyz, from, to, this.chunkOut);
    this.chunkOut.flush();
    const parts = this.parts;
    this.parts = [];
    return parts;
  }
}
