/**
 * One YAML block of a lesson (the front matter or a step's state), parsed with the
 * yaml package's source positions so that a field's path maps back to its line.
 */
import { isMap, isPair, isScalar, isSeq, LineCounter, parseDocument, type Document, type Node } from 'yaml';
import type { Block } from './source';
import { aliasFault, MAX_YAML_VALUES, tooDeep } from './yaml-limits';
import type { LessonIssue, Path } from './issues';

export interface YamlBlock {
  readonly value: unknown;
  /** The line of the field at `path`, or of its deepest ancestor present in the block. */
  lineOf(path: Path): number;
  /** Whether the block writes a value (or null) at this exact path. */
  has(path: Path): boolean;
  /** The block's first line in the file. */
  readonly line: number;
}

export function parseYamlBlock(block: Block, file: string, issues: LessonIssue[]): YamlBlock | undefined {
  const deep = tooDeep(block.text);
  if (deep) {
    const line = block.line + (block.text.slice(0, deep.offset).match(/\n/g)?.length ?? 0);
    issues.push({ file, line, path: [], message: `YAML: ${deep.message}` });
    return undefined;
  }
  const lineCounter = new LineCounter();
  const doc = parseDocument(block.text, { lineCounter, prettyErrors: false, uniqueKeys: true });
  const toFileLine = (offset: number) => block.line + lineCounter.linePos(offset).line - 1;
  // Only the first syntax error: the ones after it are nearly always its echoes.
  const first = doc.errors[0];
  if (first) {
    issues.push({
      file,
      line: toFileLine(first.pos[0]),
      path: [],
      message: `YAML: ${yamlMessage(first.message)}${hint(first.message)}`,
    });
    return undefined;
  }
  const aliases = aliasFault(doc);
  if (aliases) {
    issues.push({ file, line: toFileLine(aliases.offset), path: [], message: `YAML: ${aliases.message}` });
    return undefined;
  }
  let value: unknown;
  try {
    value = doc.toJS({ maxAliasCount: MAX_YAML_VALUES }) as unknown;
  } catch (err) {
    // aliasFault has bounded what toJS multiplies; this keeps any other refusal of the yaml package located.
    issues.push({ file, line: block.line, path: [], message: `YAML: ${(err as Error).message}` });
    return undefined;
  }
  return {
    value: value ?? {},
    line: block.line,
    lineOf: (path) => toFileLine(offsetOf(doc, path)),
    has: (path) => find(doc, path).complete,
  };
}

/** What usually causes the yaml package's less obvious messages in a lesson. */
function hint(message: string): string {
  if (/Nested mappings are not allowed in compact mappings/.test(message)) return ' (quote a value that contains ": ")';
  if (/flow sequence items|flow-map-start|flow collection/i.test(message))
    return " (quote an item that contains {, }, [, ] or a comma, e.g. 'l_{02}')";
  return '';
}

/** The first line of yaml's message, without its own position suffix. */
function yamlMessage(message: string): string {
  return message
    .split('\n')[0]
    .replace(/ at line \d+, column \d+:?$/, '')
    .trim();
}

interface Found {
  node: Node | null;
  keyOffset: number | undefined;
  complete: boolean;
}

function find(doc: Document, path: Path): Found {
  let node = doc.contents as Node | null;
  let keyOffset: number | undefined = node?.range?.[0];
  let complete = true;
  for (const seg of path) {
    if (isMap(node)) {
      const pair = node.items.find((p) => isPair(p) && isScalar(p.key) && String(p.key.value) === String(seg));
      if (!pair) {
        complete = false;
        break;
      }
      keyOffset = (pair.key as Node).range?.[0] ?? keyOffset;
      node = (pair.value as Node | null) ?? null;
      if (node === null) {
        keyOffset = (pair.key as Node).range?.[0] ?? keyOffset;
      }
    } else if (isSeq(node) && typeof seg === 'number' && seg < node.items.length) {
      node = node.items[seg] as Node;
      keyOffset = node?.range?.[0] ?? keyOffset;
    } else {
      complete = false;
      break;
    }
  }
  return { node, keyOffset, complete };
}

function offsetOf(doc: Document, path: Path): number {
  const f = find(doc, path);
  return f.keyOffset ?? 0;
}
