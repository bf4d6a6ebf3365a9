/**
 * `kinelab solve --trace FILE.json`: the solve, run with an event sink that writes
 * each event to the file as the solver reports it, so memory stays bounded however
 * many iterations the solve takes (a 2,000,000-iteration trace is gigabytes of JSON).
 * The file is the same JSON as JSON.stringify(record(…)) (solvers/run.ts): the Trace
 * with its keys in the same order, events streamed between "events":[ and ], and the
 * status and iteration count, known only at the end, after them.
 */
import { closeSync, openSync, writeSync } from 'node:fs';
import { runRecorded, traceHead } from '../../solvers/run';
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
  solver: Solver<any, S>,
  problem: Problem,
  options: Record<string, unknown>,
  state: S,
  file: string,
): void {
  const fd = openSync(file, 'w');
  try {
    const out = new FileText(fd);
    const head = JSON.stringify(traceHead(solver, problem, options));
    out.write(`${head.slice(0, -1)},"events":[`);
    let first = true;
    const sink: EventSink = (e) => {
      out.write(first ? JSON.stringify(e) : `,${JSON.stringify(e)}`);
      first = false;
    };
    const s = state;
    runRecorded(solver, s, sink, options);
    out.write(`],"status":${JSON.stringify(s.status)},"iterations":${s.iteration}}`);
    out.flush();
  } finally {
    closeSync(fd);
  }
}
