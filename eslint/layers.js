// The layering of src/ (docs/ARCHITECTURE.md), as an ESLint rule. Each import is resolved
// to the folder it lands in, so the check reads paths rather than the words in a specifier.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';

/** Lowest first: a layer imports only from itself and the layers before it. */
export const LAYERS = [
  'kinematics', 'trace', 'bvh', 'solvers', 'analysis', 'motion', 'lessons', 'explain', 'scene', 'ui', 'views', 'app',
];
/** Side entry points: they take what they need from the layers below `scene`. */
const SIDE = new Set(['cli', 'workers']);
const SCENE = LAYERS.indexOf('scene');

/** The layer of a path inside src/ ("views/race/x.ts" → views, route race), or null outside src/. */
function placeOf(srcRelative) {
  const parts = srcRelative.split(sep).join('/').split('/');
  if (parts[0] === '..' || parts.length === 0) return null;
  // src/main.ts is the page's entry (the shell); '../lessons' is a folder's index.
  if (parts.length === 1) return { layer: /\.[cm]?[jt]s$/.test(parts[0]) ? 'app' : parts[0], route: null };
  const route = parts[0] === 'views' && parts.length > 2 ? parts[1] : null;
  return { layer: parts[0], route };
}

function verdict(from, to) {
  if (SIDE.has(from.layer)) {
    if (to.layer === from.layer) return null;
    const i = LAYERS.indexOf(to.layer);
    return i >= 0 && i < SCENE ? null : `src/${from.layer} imports only the layers below scene, not src/${to.layer}`;
  }
  const a = LAYERS.indexOf(from.layer), b = LAYERS.indexOf(to.layer);
  if (a < 0) return null;
  if (SIDE.has(to.layer)) return `src/${from.layer} must not import src/${to.layer}`;
  if (b < 0) return null;
  if (b > a) {
    return `src/${from.layer} must not import src/${to.layer}: a layer imports only from the ones before it `
      + `(${LAYERS.join(' → ')})`;
  }
  if (from.layer === 'views' && to.route !== null && to.route !== from.route) {
    return `src/views/${from.route ?? '*.ts'} must not import the route src/views/${to.route}: `
      + 'move what both need down to ui or explain';
  }
  return null;
}

const rule = {
  meta: {
    type: 'problem',
    docs: { description: 'Enforce the order of the layers in src/ and keep three.js in src/scene.' },
    schema: [],
  },
  create(context) {
    const file = context.filename;
    const src = join(context.cwd, 'src');
    const from = placeOf(relative(src, file));
    if (!from) return {};
    const check = (node, spec) => {
      if (typeof spec !== 'string') return;
      if (spec === 'three' || spec.startsWith('three/')) {
        if (from.layer !== 'scene') {
          context.report({ node, message: `Only src/scene imports three.js (this is src/${from.layer}).` });
        }
        return;
      }
      if (!spec.startsWith('.')) return;
      const to = placeOf(relative(src, join(dirname(file), spec)));
      if (!to) return;
      const message = verdict(from, to);
      if (message) context.report({ node, message: `${message}.` });
    };
    const fromSource = (node) => node.source && check(node.source, node.source.value);
    return {
      ImportDeclaration: fromSource,
      ExportNamedDeclaration: fromSource,
      ExportAllDeclaration: fromSource,
      ImportExpression: (node) => node.source.type === 'Literal' && check(node.source, node.source.value),
      // import.meta.glob('../views/*/route.ts'): the route table's imports.
      CallExpression(node) {
        const c = node.callee;
        if (c.type === 'MemberExpression' && c.property.name === 'glob' && c.object.type === 'MetaProperty') {
          const arg = node.arguments[0];
          if (arg && arg.type === 'Literal') check(arg, arg.value.replace(/\*.*$/, 'x'));
        }
      },
    };
  },
};

// ---- no-cycle: no module reaches itself through its imports ----------------------

const IMPORT = /(?:^|\n)\s*(?:import|export)\s[^;'"]*?(?:from\s+)?['"](\.{1,2}\/[^'"]+)['"]/g;
const edges = new Map();

function resolveFile(base) {
  return [base, `${base}.ts`, join(base, 'index.ts')].find((p) => existsSync(p) && statSync(p).isFile()) ?? null;
}

/** The files a TypeScript file imports by relative path (read once per lint run). */
function importsOf(file) {
  let out = edges.get(file);
  if (!out) {
    out = [];
    if (file.endsWith('.ts')) {
      for (const m of readFileSync(file, 'utf8').matchAll(IMPORT)) {
        const t = resolveFile(resolve(dirname(file), m[1]));
        if (t) out.push(t);
      }
    }
    edges.set(file, out);
  }
  return out;
}

/** A path from `start` back to `goal`, or null. */
function pathBack(start, goal) {
  const seen = new Set([start]);
  const stack = [[start, [start]]];
  while (stack.length) {
    const [f, path] = stack.pop();
    if (f === goal) return path;
    for (const n of importsOf(f)) {
      if (n === goal) return [...path, n];
      if (!seen.has(n)) { seen.add(n); stack.push([n, [...path, n]]); }
    }
  }
  return null;
}

const noCycle = {
  meta: { type: 'problem', docs: { description: 'No import cycles between the modules of src/.' }, schema: [] },
  create(context) {
    const file = resolve(context.filename);
    const src = join(context.cwd, 'src');
    if (relative(src, file).startsWith('..')) return {};
    const check = (node) => {
      const spec = node.source?.value;
      if (typeof spec !== 'string' || !spec.startsWith('.')) return;
      const target = resolveFile(resolve(dirname(file), spec));
      if (!target || target === file) return;
      const back = pathBack(target, file);
      if (back) {
        const names = [file, ...back].map((f) => relative(src, f).split(sep).join('/'));
        const message = `Import cycle: ${names.join(' → ')}. Move what both need into a module of its own.`;
        context.report({ node: node.source, message });
      }
    };
    return { ImportDeclaration: check, ExportNamedDeclaration: check, ExportAllDeclaration: check };
  },
};

export default { rules: { order: rule, 'no-cycle': noCycle } };
