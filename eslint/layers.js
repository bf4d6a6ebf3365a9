// The layering of src/ (docs/ARCHITECTURE.md), as an ESLint rule. Each import is resolved
// to the folder it lands in, so the check reads paths rather than the words in a specifier.
import { dirname, join, relative, sep } from 'node:path';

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
  if (b > a) return `src/${from.layer} must not import src/${to.layer}: a layer imports only from the ones before it (${LAYERS.join(' → ')})`;
  if (from.layer === 'views' && to.route !== null && to.route !== from.route) {
    return `src/views/${from.route ?? '*.ts'} must not import the route src/views/${to.route}: move what both need down to ui or explain`;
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
        if (from.layer !== 'scene') context.report({ node, message: `Only src/scene imports three.js (this is src/${from.layer}).` });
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

export default { rules: { order: rule } };
