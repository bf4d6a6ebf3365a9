/**
 * `kinelab`: the command line. Every subcommand lives in its own module under
 * commands/ and is listed here; --help prints them all with their flags.
 */
import type { Command, Io } from './command';
import { InputError, RunError, UsageError } from './errors';
import { commands } from './commands';
import { fsReason, isFsError } from './fs-errors';
import { MAX_INPUT_TEXT } from './input-file';

let processIo: Io | undefined;

/**
 * The process's own streams, for main() called without an Io (bin/kinelab.mjs). Made at
 * that call, not at import, so that importing main (the tests, which pass their own Io)
 * installs no process handler.
 */
function stdio(): Io {
  if (processIo) return processIo;
  // `kinelab fk walk.bvh | head` closes the pipe early: that is the reader's choice, not an
  // error, so stop quietly instead of dying with an unhandled EPIPE.
  process.stdout.on('error', (err: NodeJS.ErrnoException) => {
    if (err.code === 'EPIPE') process.exit(process.exitCode ?? 0);
    // Any other failure of stdout (a full disk, `> /dev/full`): one line, exit 1.
    process.stderr.write(`kinelab: cannot write the output: ${fsReason(err)}\n`);
    process.exit(1);
  });
  processIo = {
    stdout: (text) => process.stdout.write(text),
    // The buffer is handed over (Io.stdoutBytes), so the stream may keep it until written.
    stdoutBytes: (bytes) => process.stdout.write(bytes),
    stderr: (text) => process.stderr.write(text),
  };
  return processIo;
}

export function helpText(): string {
  const lines = [
    'kinelab: forward and inverse kinematics from the command line (GAMES-105, lecture 3).',
    '',
    'Usage: kinelab <command> [options]',
    '',
    'Commands:',
  ];
  for (const c of commands)
    lines.push('', `  ${c.path.join(' ')}  ${c.summary}`, ...c.usage.split('\n').map((l) => `    ${l}`));
  lines.push('', `Input files (FILE.bvh, --targets): a regular file or a pipe, at most ${MAX_INPUT_TEXT}.`);
  lines.push(
    '',
    'Exit codes: 0 success, 1 a problem in an input file (FILE:LINE:COLUMN: message), 2 a usage error.',
    '',
  );
  return lines.join('\n');
}

function findCommand(args: string[]): [Command, string[]] | undefined {
  let best: [Command, string[]] | undefined;
  for (const c of commands) {
    if (c.path.every((w, i) => args[i] === w) && (!best || c.path.length > best[0].path.length))
      best = [c, args.slice(c.path.length)];
  }
  return best;
}

/** Runs `kinelab ARGS…` and returns the exit code; without `io`, on the process's stdout and stderr. */
export async function main(args: string[], io: Io = stdio()): Promise<number> {
  if (args.length === 0 || args[0] === '--help' || args[0] === '-h' || args[0] === 'help') {
    io.stdout(helpText());
    return args.length === 0 ? 2 : 0;
  }
  if (args[0] === '--version') {
    io.stdout('kinelab 0.1.0\n');
    return 0;
  }
  const found = findCommand(args);
  if (!found) {
    io.stderr(`kinelab: unknown command "${args.join(' ')}"; run kinelab --help for the list\n`);
    return 2;
  }
  const [command, rest] = found;
  if (rest.includes('--help') || rest.includes('-h')) {
    io.stdout(`Usage: kinelab ${command.path.join(' ')} ${command.usage}\n`);
    return 0;
  }
  try {
    return await command.run(rest, io);
  } catch (err) {
    // Both are printed after the command's name; each kind has its own exit code (errors.ts).
    if (err instanceof UsageError || err instanceof RunError) {
      io.stderr(`kinelab ${command.path.join(' ')}: ${err.message}\n`);
      return err.exitCode;
    }
    if (err instanceof InputError) {
      io.stderr(`${err.format()}\n`);
      return 1;
    }
    // A file-system error no command turned into its own message: still one line, naming the file.
    if (isFsError(err)) {
      io.stderr(`${err.path ?? `kinelab ${command.path.join(' ')}`}: ${fsReason(err)}\n`);
      return 1;
    }
    io.stderr(`kinelab: internal error: ${(err as Error)?.message ?? String(err)}\n`);
    return 1;
  }
}
