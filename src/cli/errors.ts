/**
 * The CLI's kinds of failure. A UsageError is a mistake in the command line (exit 2,
 * names the flag); an InputError is a problem in an input file (exit 1, printed as
 * FILE:LINE:COLUMN: message); a RunError is work that failed on the way (a solver
 * thread that died; exit 1, printed after the command's name). None prints a stack trace.
 */
export class UsageError extends Error {
  override name = 'UsageError';
  readonly exitCode = 2;
}

export class InputError extends Error {
  override name = 'InputError';
  constructor(
    message: string,
    readonly file: string,
    readonly line?: number,
    readonly column?: number,
  ) {
    super(message);
  }
  /** "file:line:column: message", leaving out what is not known. */
  format(): string {
    const where = [this.file, this.line, this.column].filter((x) => x !== undefined).join(':');
    return `${where}: ${this.message}`;
  }
}

export class RunError extends Error {
  override name = 'RunError';
  readonly exitCode = 1;
}
