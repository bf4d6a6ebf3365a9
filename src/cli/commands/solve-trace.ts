/**
 * `kinelab solve --trace FILE.json`: the solve, run with an event sink that writes
 * each event to the file as the solver reports it, so memory stays bounded however
 * many iterations the solve takes (a 2,000,000-iteration trace is gigabytes of JSON).
 * The file is the same JSON as JSON.stringify(record(…)) (solvers/run.ts): the Trace
 * with its keys in the same order, events streamed between "events":[ and ], and the
 * status and iteration count, known only at the end, after them.
 */
import { closeSync, openSync, writeSync } from 'node:fs';
import { snapshot } from '../../solvers/run';
import type { Problem } from '../../solvers/problem';
import type { EventSink, Solver, SolverState } from '../../solvers/solver';

/** Text gathered into pieces of about CHUNK characters before each write. */
const CHUNK = 1 << 20;

/** Appends text to a file in large synchronous writes. */
class FileText {
  private parts: string[] = [];
  private size = 0;
  constructor(private readonly fd: number) {}
  write(text: string): void {
    this.parts.push(text);
    this.size += text.length;
    if (this.size >= CHUNK) this.flush();
  }
  flush(): void {
    if (this.parts.length > 0) writeSync(this.fd, this.parts.join(''));
    this.parts = [];
    this.size = 0;
  }
}

/**
 * Steps `state` (fresh from solver.init with `options`) to its end as solve() does,
 * writing the trace record() would make to `file` as it goes. Leaves the result in `state`.
 */
export function solveTraced<S extends SolverState>(
  // The registry holds solvers of different option types; the caller passes each its own options.
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  solver: Solver<any, S>, problem: Problem, options: Record<string, unknown>, state: S, file: string,
): void {
  const fd = openSync(file, 'w');
  try {
    const out = new FileText(fd);
    const head = JSON.stringify({
      version: 1,
      solver: solver.kind,
      options: { ...solver.defaults(options) },
      dofNames: Array.from(problem.dofs, (k) => problem.skeleton.dofs[k].name),
      effectorNames: problem.effectors.map((e) => e.name),
      targets: problem.effectors.map((e) => [e.target[0], e.target[1], e.target[2]]),
    });
    out.write(`${head.slice(0, -1)},"events":[`);
    let first = true;
    const sink: EventSink = (e) => {
      out.write(first ? JSON.stringify(e) : `,${JSON.stringify(e)}`);
      first = false;
    };
    const s = state;
    sink(snapshot(s, 'start', { endsIteration: true }));
    const limit = (solver.defaults(options).maxIterations ?? 100) + 1;
    for (let k = 0; s.status === 'running' && k <= limit; k++) solver.step(s, sink);
    if (s.status === 'running') s.status = 'max-iterations';
    const why = s as SolverState & { reason?: unknown; nearest?: unknown };
    const end: Record<string, unknown> & { endsIteration: boolean } = { endsIteration: true, status: s.status };
    if (typeof why.reason === 'string' && why.reason) end.reason = why.reason;
    if (why.nearest !== undefined && why.nearest !== null) {
      end.nearest = Array.isArray(why.nearest) ? why.nearest : Array.from(why.nearest as ArrayLike<number>);
    }
    sink(snapshot(s, 'end', end));
    out.write(`],"status":${JSON.stringify(s.status)},"iterations":${s.iteration}}`);
    out.flush();
  } finally {
    closeSync(fd);
  }
}
