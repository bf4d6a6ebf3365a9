/**
 * Bounds on one YAML block of a lesson, checked where the yaml package would otherwise
 * recurse or multiply: nesting deeper than MAX_YAML_DEPTH (found on the concrete syntax
 * tree, which the yaml package builds without recursion, before the document is
 * composed), and aliases that expand to more than MAX_YAML_VALUES values or refer to a
 * value that contains them (found on the composed document before it becomes data).
 * Each fault comes back with the offset in the block where it is.
 */
import { isAlias, isCollection, isPair, Parser, visit, type Alias, type Document, type Node } from 'yaml';
import type { CST } from 'yaml';

/** Collections inside collections: real lessons use at most six levels. */
export const MAX_YAML_DEPTH = 64;

/** Values in one block once every alias is expanded (real lesson blocks have at most a few hundred). */
export const MAX_YAML_VALUES = 10_000;

export interface YamlLimitFault {
  /** Offset in the block's text. */
  readonly offset: number;
  readonly message: string;
}

/** The first collection nested deeper than MAX_YAML_DEPTH, walked without recursion. */
export function tooDeep(text: string): YamlLimitFault | undefined {
  const stack: { token: CST.Token; depth: number }[] = [];
  for (const token of new Parser().parse(text)) stack.push({ token, depth: 0 });
  while (stack.length > 0) {
    const { token, depth } = stack.pop()!;
    if (token.type === 'document') {
      if (token.value) stack.push({ token: token.value, depth });
      continue;
    }
    if (token.type !== 'block-map' && token.type !== 'block-seq' && token.type !== 'flow-collection') continue;
    if (depth + 1 > MAX_YAML_DEPTH) {
      const message = `nested more than ${MAX_YAML_DEPTH} levels deep (the limit for a lesson)`;
      return { offset: token.offset, message };
    }
    for (const item of token.items as CST.CollectionItem[]) {
      if (item.key) stack.push({ token: item.key, depth: depth + 1 });
      if (item.value) stack.push({ token: item.value, depth: depth + 1 });
    }
  }
  return undefined;
}

class Fault extends Error {
  constructor(
    readonly offset: number,
    message: string,
  ) {
    super(message);
  }
}

/**
 * Aliases that expand past MAX_YAML_VALUES (a "billion laughs" bomb) or into a cycle,
 * at the alias that passes the limit. Needs nesting already bounded by tooDeep.
 */
export function aliasFault(doc: Document): YamlLimitFault | undefined {
  // An alias names the last node with its anchor before it (the YAML rule), so one pass in document order finds it.
  const anchors = new Map<string, Node>();
  const targets = new Map<Alias, Node | undefined>();
  visit(doc, {
    Node: (_key, node) => {
      if (isAlias(node)) targets.set(node, anchors.get(node.source));
      else if (node.anchor) anchors.set(node.anchor, node);
    },
  });
  if (targets.size === 0) return undefined;
  const sizes = new Map<Node, number>();
  const open = new Set<Node>();
  const size = (node: unknown): number => {
    if (isAlias(node)) {
      const target = targets.get(node);
      if (target === undefined) return 1;
      if (open.has(target)) {
        throw new Fault(node.range?.[0] ?? 0, `alias *${node.source} is inside the value it names (a cycle)`);
      }
      return size(target);
    }
    if (!isCollection(node)) return 1;
    const known = sizes.get(node);
    if (known !== undefined) return known;
    open.add(node);
    let n = 1;
    for (const item of node.items) {
      n += isPair(item) ? size(item.key) + size(item.value) : size(item);
      if (n > MAX_YAML_VALUES) {
        const at = isPair(item) ? (item.value as Node | null)?.range?.[0] : (item as Node).range?.[0];
        throw new Fault(
          at ?? node.range?.[0] ?? 0,
          'with its aliases expanded this block has more than ' +
            `${MAX_YAML_VALUES} values (the limit for a lesson block; an alias bomb?): write the values out instead`,
        );
      }
    }
    open.delete(node);
    sizes.set(node, n);
    return n;
  };
  try {
    size(doc.contents);
  } catch (err) {
    if (err instanceof Fault) return { offset: err.offset, message: err.message };
    throw err;
  }
  return undefined;
}
