/**
 * A fault in a lesson file, located by file and line, and named by field when a
 * field is at fault: `lessons/ccd.md:42: solver.kind: unknown solver "lmm" (…)`.
 */
export type Path = readonly (string | number)[];

export interface LessonIssue {
  readonly file: string;
  /** 1-based line in the lesson file. */
  readonly line: number;
  /** The field, as a path into the step's YAML (empty when the fault is not a field's). */
  readonly path: Path;
  readonly message: string;
}

/** `scene.chain.bones[1].limits`: dots between keys, brackets around indices. */
export function formatPath(path: Path): string {
  let out = '';
  for (const seg of path) {
    if (typeof seg === 'number') out += `[${seg}]`;
    else out += out.length === 0 ? seg : `.${seg}`;
  }
  return out;
}

// Characters that would break an issue over lines or reorder it on a terminal: C0 and C1 controls, DEL,
// the Unicode line and paragraph separators, and the bidirectional embeddings, overrides and isolates.
// eslint-disable-next-line no-control-regex -- control characters are what this escapes
const UNSAFE = /[\u0000-\u001f\u007f-\u009f\u2028\u2029\u202a-\u202e\u2066-\u2069]/g;
const ESCAPES: Record<string, string> = { '\n': '\\n', '\r': '\\r', '\t': '\\t' };

/** The text with every character that could break or reorder a line written as an escape (\n, \u202e). */
export function oneLine(text: string): string {
  return text.replace(UNSAFE, (c) => ESCAPES[c] ?? `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
}

/**
 * `file:line: field: message`, or `file:line: message` when no field is at fault; always one line,
 * whatever names from the lesson the message quotes.
 */
export function formatIssue(issue: LessonIssue): string {
  const field = formatPath(issue.path);
  return oneLine(`${issue.file}:${issue.line}: ${field ? `${field}: ` : ''}${issue.message}`);
}

/** The issues in file order (then line), each once. */
export function sortIssues(issues: readonly LessonIssue[]): LessonIssue[] {
  const seen = new Set<string>();
  const out: LessonIssue[] = [];
  for (const i of issues) {
    const key = formatIssue(i);
    if (seen.has(key)) continue;
    seen.add(key);
    out.push(i);
  }
  return out.sort((a, b) => (a.file === b.file ? a.line - b.line : a.file < b.file ? -1 : 1));
}

/** A list of names for an error message, shortened when it is long. */
export function listNames(names: readonly string[], max = 12): string {
  if (names.length === 0) return 'none';
  if (names.length <= max) return names.join(', ');
  return `${names.slice(0, max).join(', ')}, … (${names.length} in all)`;
}
