/** The shape every subcommand has, so that main.ts can list and dispatch them. */
export interface Io {
  readonly stdout: (text: string) => void;
  readonly stderr: (text: string) => void;
  /**
   * Bytes for stdout, when the Io can take them without a string in between (large
   * outputs such as `solve --targets`). The callee owns `bytes` from then on: the
   * caller never writes into it again. Absent: output goes through stdout(text).
   */
  readonly stdoutBytes?: (bytes: Uint8Array) => void;
}

export interface Command {
  /** Words that select it, e.g. ['bvh', 'info']. */
  readonly path: readonly string[];
  /** One line for --help. */
  readonly summary: string;
  /** The synopsis and flags, shown by `kinelab --help` and `kinelab <command> --help`. */
  readonly usage: string;
  /** Returns the exit code. Throws UsageError, InputError or RunError for failures (main.ts prints them). */
  run(args: string[], io: Io): Promise<number> | number;
}
